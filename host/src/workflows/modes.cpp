/** Experiment type `modes`: the wheelset–track system linearised about its running state
at each speed of a list (model/linearisation.h), with the contact linearised as it runs,
and every mode's frequency, damping ratio and shape described (running_modes.h). These
are the modes that the boundaries of the wear FRF are labelled with (METHOD §12). **/
#include <algorithm>
#include <cmath>

#include "core/text.h"
#include "results/figure.h"
#include "workflows/registry.h"
#include "workflows/running_modes.h"

namespace polywear {
namespace {

constexpr double kPi = 3.14159265358979323846;

Json schema() {
  return experimentSchema({{"modes", Json::parse(R"json({"type": "object", "properties": {
          "speeds_kmh": {"type": "array", "minItems": 1, "maxItems": 1000,
                         "items": {"type": "number", "exclusiveMinimum": 0, "maximum": 500, "unit": "km/h"},
                         "default": [70],
                         "description": "speeds at which the running state is linearised"},
          "max_frequency_Hz": {"type": "number", "exclusiveMinimum": 0, "default": 2000, "unit": "Hz",
                               "description": "modes with a higher undamped frequency are left out of the tables and figures"}}})json")}});
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  if (!config["excitations"].empty())
    diag.add("/excitations",
             "modes linearises the running state on a perfect track with round wheels; leave "
             "excitations empty");
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void writeFigures(RunContext& ctx, const std::vector<RunningModes>& all, double f_max) {
  // Energy shares of the modes at the first speed, one stacked bar per mode.
  const RunningModes& first = all.front();
  std::vector<std::string> coordinates;
  for (const RunningMode& m : first.modes)
    if (m.mode.undamped_frequency_Hz <= f_max)
      for (const auto& [k, e] : m.energy_shares)
        if (std::find(coordinates.begin(), coordinates.end(), k) == coordinates.end())
          coordinates.push_back(k);
  if (!coordinates.empty()) {
    std::vector<std::string> labels;
    std::vector<std::vector<double>> shares(coordinates.size());
    for (const RunningMode& m : first.modes) {
      if (m.mode.undamped_frequency_Hz > f_max) continue;
      labels.push_back(fixed(m.mode.undamped_frequency_Hz, 1) + " Hz, ζ " +
                       fixed(m.mode.damping_ratio, 2));
      for (std::size_t c = 0; c < coordinates.size(); ++c) {
        double e = 0.0;
        for (const auto& [k, v] : m.energy_shares)
          if (k == coordinates[c]) e = v;
        shares[c].push_back(e);
      }
    }
    CsvTable t;
    t.addText("mode", labels);
    for (std::size_t c = 0; c < coordinates.size(); ++c) {
      std::string col = coordinates[c];
      std::replace(col.begin(), col.end(), ' ', '_');
      t.add(col, shares[c]);
    }
    Figure fig("mode_shapes", 1200, 700);
    const std::string file = fig.addData("shares", t);
    std::string plot = "plot ";
    for (std::size_t c = 0; c < coordinates.size(); ++c)
      plot += std::string(c ? ", '' " : gnuplotQuote(file) + " ") + "using " +
              std::to_string(c + 2) + (c ? "" : ":xtic(1)") + " title " +
              gnuplotQuote(coordinates[c]);
    fig.setScript("set title " +
                  gnuplotQuote("Modes of the running wheelset at " +
                               formatNumber(std::round(first.speed_m_s * 36.0) / 10.0) +
                               " km/h: share of each body and direction in the kinetic energy") +
                  "\nset style data histograms\nset style histogram rowstacked\n"
                  "set style fill solid 0.9 border -1\nset boxwidth 0.75\nset yrange [0:1]\n"
                  "set ylabel \"share of the kinetic energy\"\nset xtics rotate by -40 font "
                  "\",9\"\nset key outside right top\nset grid y\n" +
                  plot + "\n");
    fig.render(ctx.results);
  }
  if (all.size() >= 2) {
    std::vector<double> v, f, z;
    for (const RunningModes& r : all)
      for (const RunningMode& m : r.modes)
        if (m.oscillatory && m.mode.undamped_frequency_Hz <= f_max) {
          v.push_back(r.speed_m_s * 3.6);
          f.push_back(m.mode.undamped_frequency_Hz);
          z.push_back(std::min(1.0, std::max(0.0, m.mode.damping_ratio)));
        }
    CsvTable t;
    t.add("speed_kmh", v).add("undamped_frequency_Hz", f).add("damping_ratio", z);
    Figure fig("mode_frequencies", 1100, 700);
    const std::string file = fig.addData("modes", t);
    fig.setScript(
        "set title \"Undamped frequency of the oscillatory modes over speed (colour: damping "
        "ratio)\"\nset xlabel \"speed [km/h]\"\nset ylabel \"frequency [Hz]\"\nset logscale y\n"
        "set grid\nset cbrange [0:1]\nset cblabel \"damping ratio\"\nset palette rgb 33,13,10\n"
        "plot " +
        gnuplotQuote(file) + " using 1:2:3 with points pt 7 ps 1 lc palette notitle\n");
    fig.render(ctx.results);
  }
}

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const Json& s = ctx.config["modes"];
  const double f_max = s["max_frequency_Hz"];
  std::vector<RunningModes> all;
  const std::size_t n = s["speeds_kmh"].size();
  ctx.progress.start("modes", static_cast<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    all.push_back(calcRunningModes(c, ctx.plugins, s["speeds_kmh"][i].get<double>() / 3.6));
    ctx.progress.update(static_cast<double>(i + 1), std::to_string(i + 1) + " speeds");
  }
  ctx.progress.finish();

  std::vector<double> t_speed, t_index, t_f, t_f0, t_z, t_re, t_im, t_anti;
  std::vector<std::string> t_name;
  std::vector<double> s_speed, s_index, s_amp, s_phase, s_share;
  std::vector<std::string> s_coord;
  Json speeds = Json::array();
  for (const RunningModes& r : all) {
    Json modes = Json::array();
    int index = 0;
    for (const RunningMode& m : r.modes) {
      if (m.mode.undamped_frequency_Hz > f_max) continue;
      ++index;
      t_speed.push_back(r.speed_m_s * 3.6);
      t_index.push_back(index);
      t_f.push_back(m.mode.frequency_Hz);
      t_f0.push_back(m.mode.undamped_frequency_Hz);
      t_z.push_back(m.mode.damping_ratio);
      t_re.push_back(m.mode.eigenvalue.real());
      t_im.push_back(m.mode.eigenvalue.imag());
      t_anti.push_back(m.antisymmetric ? 1.0 : 0.0);
      t_name.push_back(m.name);
      Json shares = Json::object(), shape = Json::object();
      for (const auto& [k, e] : m.energy_shares) shares[k] = e;
      for (std::size_t i = 0; i < m.mode.shape.size(); ++i) {
        const std::complex<double> x = m.mode.shape[i];
        if (std::abs(x) < 1e-6) continue;
        shape[m.mode.shape_names[i]] = {{"amplitude", std::abs(x)},
                                        {"phase_deg", std::arg(x) * 180.0 / kPi}};
        s_speed.push_back(r.speed_m_s * 3.6);
        s_index.push_back(index);
        s_coord.push_back(m.mode.shape_names[i]);
        s_amp.push_back(std::abs(x));
        s_phase.push_back(std::arg(x) * 180.0 / kPi);
        double e = 0.0;
        for (const auto& [k, v] : m.energy_shares) {
          std::string key = m.mode.shape_names[i];
          std::replace(key.begin(), key.end(), '_', ' ');
          if (k == key) e = v;
        }
        s_share.push_back(e);
      }
      modes.push_back({{"index", index},
                       {"frequency_Hz", m.mode.frequency_Hz},
                       {"undamped_frequency_Hz", m.mode.undamped_frequency_Hz},
                       {"damping_ratio", m.mode.damping_ratio},
                       {"eigenvalue_1_per_s", {m.mode.eigenvalue.real(), m.mode.eigenvalue.imag()}},
                       {"oscillatory", m.oscillatory},
                       {"antisymmetric", m.antisymmetric},
                       {"name", m.name},
                       {"label", m.label},
                       {"energy_shares", shares},
                       {"shape", shape}});
    }
    speeds.push_back({{"speed_kmh", r.speed_m_s * 3.6},
                      {"growth_rate_1_per_s", r.growth_rate_1_per_s},
                      {"modes", modes}});
  }
  CsvTable table;
  table.add("speed_kmh", t_speed)
      .add("mode", t_index)
      .add("frequency_Hz", t_f)
      .add("undamped_frequency_Hz", t_f0)
      .add("damping_ratio", t_z)
      .add("eigenvalue_real_1_per_s", t_re)
      .add("eigenvalue_imag_1_per_s", t_im)
      .add("antisymmetric", t_anti)
      .addText("name", t_name);
  ctx.results.writeCsv("modes.csv", table);
  CsvTable shapes;
  shapes.add("speed_kmh", s_speed)
      .add("mode", s_index)
      .addText("coordinate", s_coord)
      .add("amplitude", s_amp)
      .add("phase_deg", s_phase)
      .add("energy_share", s_share);
  ctx.results.writeCsv("mode_shapes.csv", shapes);
  writeFigures(ctx, all, f_max);

  // The estimates of METHOD §5 beside the modes: rigid contact, wheelset and sleeper on
  // the ballast spring.
  const model::VehicleModel& m = c.model;
  const double f_rigid = std::sqrt(m.sleeper.ballast_stiffness_vertical_N_per_m /
                                   (m.wheelset.mass_kg + m.sleeper.mass_kg)) /
                         (2.0 * kPi);
  ctx.results.writeJson(
      "summary.json",
      {{"type", "modes"},
       {"speeds", speeds},
       {"p2_rigid_contact_estimate_Hz", f_rigid},
       {"shape_note",
        "shape: the coordinate part of the eigenvector scaled so that its largest entry is 1 "
        "with phase 0 (m and rad mixed); energy_shares: each coordinate's share of the kinetic "
        "energy of the mode (mass or inertia times |shape|^2)"}});
}

}  // namespace

ExperimentType modesExperiment() {
  return {"modes",
          "modes of the running wheelset-track system: frequency, damping ratio and shape "
          "(METHOD §12)",
          &schema, &check, &run};
}

}  // namespace polywear
