/** Experiment type `wear_map`: the multi-order wear FRF of METHOD §5 at every speed of a
list, and for every traction setting of a list, giving the evolution tendency over
(order, speed): which orders grow at each speed, where the boundaries lie and which mode
of the running system is nearest to each (METHOD §12). Each point (one speed under one
traction setting) is one run of wear_frf's multi-order method, with the same probe and
the same random phases, so the map at one speed is the single-speed FRF; the points run
in parallel (threads, MPI ranks), and each also linearises the running state once, for
its stability and its modes. **/
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/text.h"
#include "results/figure.h"
#include "workflows/frf_analysis.h"
#include "workflows/registry.h"
#include "workflows/running_modes.h"
#include "workflows/stability.h"
#include "workflows/sweep.h"
#include "workflows/wear_inputs.h"

namespace polywear {
namespace {

Json defaultSpeeds() {
  Json v = Json::array();
  for (int s = 40; s <= 200; s += 5) v.push_back(s);
  return v;
}

Json schema() {
  Json map = Json::parse(R"json({"type": "object", "properties": {
          "speeds_kmh": {"type": "array", "minItems": 1, "maxItems": 2000,
                         "items": {"type": "number", "exclusiveMinimum": 0, "maximum": 500, "unit": "km/h"},
                         "description": "speeds of the map (the top-level speed_kmh is not used)"},
          "excitation": {"type": "string", "enum": ["oor", "rail"], "default": "oor",
                         "description": "harmonic wheel OOR on both wheels, or vertical irregularity of both rails"},
          "wheels": {"type": "string", "enum": ["in_phase", "anti_phase"], "default": "in_phase",
                     "description": "in_phase: H of the left-right mean; anti_phase: the right side shifted by 180 deg, H of half the left-right difference"},
          "first_order": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 1,
                          "description": "lowest order excited"},
          "last_order": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 40,
                         "description": "highest order excited"},
          "order_amplitude_um": {"type": "number", "exclusiveMinimum": 0, "maximum": 100, "default": 0.2, "unit": "um",
                                 "description": "amplitude of each order (small: the orders must not interact)"},
          "realisations": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 1,
                           "description": "runs with independent random phases per point, averaged (H1 estimate)"},
          "settling_s": {"type": "number", "minimum": 0, "maximum": 100, "default": 0.5, "unit": "s",
                         "description": "simulated and discarded before recording, at every point"},
          "revolutions": {"type": "integer", "minimum": 1, "maximum": 10000, "default": 2,
                          "description": "revolutions recorded and averaged at every point"},
          "points_per_revolution": {"type": "integer", "minimum": 64, "maximum": 65536, "default": 4096,
                                    "description": "uniform angle grid of the wear and the excitation"},
          "label_modes": {"type": "boolean", "default": true,
                          "description": "label every boundary with the nearest mode of the running system at its speed"}}})json");
  map["properties"]["speeds_kmh"]["default"] = defaultSpeeds();
  Json traction = simulationProperties()["traction"];
  map["properties"]["tractions"] = {
      {"type", "array"},
      {"maxItems", 20},
      {"items", traction},
      {"default", Json::array()},
      {"description",
       "traction settings swept as a second axis, each like the top-level traction section; "
       "empty: the top-level traction only"}};
  return experimentSchema({{"wear", wearSectionSchema()}, {"wear_map", map}});
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  const Json& m = config["wear_map"];
  if (!config["excitations"].empty())
    diag.add("/excitations",
             "wear_map makes its own harmonic excitation (wear_map.excitation); leave excitations "
             "empty");
  if (m["first_order"].get<int>() > m["last_order"].get<int>())
    diag.add("/wear_map/first_order", "must not exceed last_order (" + m["last_order"].dump() +
                                          "), got " + m["first_order"].dump());
  if (2 * m["last_order"].get<int>() >= m["points_per_revolution"].get<int>())
    diag.add("/wear_map/last_order", "must be below points_per_revolution / 2 (" +
                                         std::to_string(m["points_per_revolution"].get<int>() / 2) +
                                         ")");
  for (std::size_t i = 0; i < m["tractions"].size(); ++i) {
    const Json& t = m["tractions"][i];
    if (t["mode"] == "torque" && t["torque_Nm"].get<double>() == 0.0)
      diag.add("/wear_map/tractions/" + std::to_string(i) + "/torque_Nm",
               "mode 'torque' needs a non-zero torque_Nm");
  }
}

model::TractionSettings tractionFrom(const Json& t) {
  model::TractionSettings s;
  if (t["mode"] == "torque") {
    s.mode = model::TractionSettings::Mode::Torque;
    s.torque_Nm = t["torque_Nm"];
  } else if (t["mode"] == "creepage") {
    s.mode = model::TractionSettings::Mode::Creepage;
    s.creepage = t["creepage"];
  }
  return s;
}

std::string tractionLabel(const Json& t) {
  if (t["mode"] == "torque") return "torque " + formatNumber(t["torque_Nm"].get<double>()) + " N m";
  if (t["mode"] == "creepage") return "creepage " + formatNumber(t["creepage"].get<double>());
  return "no traction";
}

/** One point of the map as computed (serialisable for the sweep). **/
struct MapPoint {
  double speed_m_s = 0.0;
  std::vector<frf::FrfPoint> frf;
  double growth_rate_1_per_s = 0.0;
  std::vector<RunningMode> modes;
};

Json toJson(const MapPoint& p) {
  Json frf = Json::array();
  for (const frf::FrfPoint& f : p.frf) {
    Json h = Json::array();
    for (const frf::Complex& c : f.transfer) h.push_back({c.real(), c.imag()});
    frf.push_back({{"f", f.frequency_Hz}, {"n", f.order}, {"h", h}});
  }
  Json modes = Json::array();
  for (const RunningMode& m : p.modes)
    modes.push_back({{"f0", m.mode.undamped_frequency_Hz},
                     {"f", m.mode.frequency_Hz},
                     {"zeta", m.mode.damping_ratio},
                     {"anti", m.antisymmetric},
                     {"osc", m.oscillatory},
                     {"name", m.name},
                     {"label", m.label}});
  return {{"v", p.speed_m_s}, {"frf", frf}, {"growth", p.growth_rate_1_per_s}, {"modes", modes}};
}

MapPoint fromJson(const Json& j) {
  MapPoint p;
  p.speed_m_s = j["v"];
  for (const Json& f : j["frf"]) {
    frf::FrfPoint q;
    q.frequency_Hz = f["f"];
    q.speed_m_s = p.speed_m_s;
    q.order = f["n"];
    for (const Json& h : f["h"]) q.transfer.push_back({h[0].get<double>(), h[1].get<double>()});
    p.frf.push_back(q);
  }
  p.growth_rate_1_per_s = j["growth"];
  for (const Json& m : j["modes"]) {
    RunningMode r;
    r.mode.undamped_frequency_Hz = m["f0"];
    r.mode.frequency_Hz = m["f"];
    r.mode.damping_ratio = m["zeta"];
    r.antisymmetric = m["anti"];
    r.oscillatory = m["osc"];
    r.name = m["name"];
    r.label = m["label"];
    p.modes.push_back(r);
  }
  return p;
}

/** What one point says, as wear_frf reports it (frf_analysis.h). **/
struct PointReport {
  double speed_kmh = 0.0;
  bool stable = true;
  std::vector<double> f, amp, phase, et, et_raw, re, im, cross_ratio;
  std::vector<double> boundaries_Hz;
  std::vector<std::string> boundary_modes;
  std::vector<double> boundary_mode_Hz;
  frf::SpeedReport report;
};

PointReport reportOf(const MapPoint& p, double C, int max_order, bool antisymmetric,
                     bool label_modes) {
  PointReport r;
  r.speed_kmh = p.speed_m_s * 3.6;
  r.stable = p.growth_rate_1_per_s <= kUnstableGrowthRate_1_per_s;
  std::vector<frf::Complex> h;
  for (const frf::FrfPoint& q : p.frf) {
    r.f.push_back(q.frequency_Hz);
    r.amp.push_back(frf::amplitudeOf(q.transfer[0]));
    r.phase.push_back(frf::phaseDegOf(q.transfer[0]));
    r.re.push_back(q.transfer[0].real());
    r.im.push_back(q.transfer[0].imag());
    r.et_raw.push_back(-q.transfer[0].real());
    r.cross_ratio.push_back(q.transfer.size() > 1 && std::abs(q.transfer[0]) > 0.0
                                ? std::abs(q.transfer[1]) / std::abs(q.transfer[0])
                                : std::numeric_limits<double>::quiet_NaN());
    h.push_back(q.transfer[0]);
  }
  if (!r.stable) {
    // Above the critical speed there is no steady running state to measure about.
    r.et.assign(h.size(), std::numeric_limits<double>::quiet_NaN());
    r.report.speed_m_s = p.speed_m_s;
    return r;
  }
  r.et = frf::calcTendency(h);
  r.boundaries_Hz = frf::findBoundaryFrequencies(r.f, r.et);
  r.report = frf::calcSpeedReport(r.f, r.et, p.speed_m_s, C, max_order);
  if (label_modes)
    for (double fb : r.boundaries_Hz) {
      const std::optional<RunningMode> m = findModeNear(p.modes, fb, antisymmetric);
      const std::string d = describeBoundary(p.modes, fb, antisymmetric);
      r.boundary_modes.push_back(d.empty() ? std::string("(no oscillatory mode)") : d);
      r.boundary_mode_Hz.push_back(m ? m->mode.undamped_frequency_Hz
                                     : std::numeric_limits<double>::quiet_NaN());
    }
  return r;
}

Json rounded(const std::vector<double>& v, double per) {
  Json j = Json::array();
  for (double x : v)
    j.push_back(std::isfinite(x) ? Json(std::round(x * per) / per) : Json(nullptr));
  return j;
}

/** Half-widths of the cells around sorted distinct values (for a map drawn as boxes). **/
std::map<double, double> halfWidths(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::map<double, double> w;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double lo = i > 0 ? v[i] - v[i - 1] : (v.size() > 1 ? v[1] - v[0] : 1.0);
    const double hi = i + 1 < v.size() ? v[i + 1] - v[i] : lo;
    w[v[i]] = 0.5 * std::min(lo, hi);
  }
  return w;
}

void writeFigures(RunContext& ctx, const std::vector<std::vector<PointReport>>& cases,
                  const std::vector<std::string>& labels, double C, int first_order, int last_order,
                  const std::string& what) {
  const char* colours[] = {"#000000", "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::vector<PointReport>& pts = cases[k];
    std::vector<double> speeds;
    for (const PointReport& p : pts) speeds.push_back(p.speed_kmh);
    const std::map<double, double> dv = halfWidths(speeds);
    std::vector<double> v, n, dvv, et;
    std::vector<double> bv, bn;
    std::map<std::string, std::vector<double>> mode_f;  // label name -> mode frequencies
    for (const PointReport& p : pts) {
      for (std::size_t i = 0; i < p.f.size(); ++i) {
        if (!std::isfinite(p.et[i])) continue;
        v.push_back(p.speed_kmh);
        n.push_back(p.f[i] * C / (p.speed_kmh / 3.6));
        dvv.push_back(dv.at(p.speed_kmh));
        et.push_back(p.et[i]);
      }
      for (std::size_t b = 0; b < p.boundaries_Hz.size(); ++b) {
        bv.push_back(p.speed_kmh);
        bn.push_back(p.boundaries_Hz[b] * C / (p.speed_kmh / 3.6));
        if (b < p.boundary_modes.size()) mode_f[p.boundary_modes[b]].push_back(p.boundaries_Hz[b]);
      }
    }
    if (v.empty()) continue;
    CsvTable cells;
    cells.add("speed_kmh", v).add("order", n).add("half_width_kmh", dvv).add("tendency", et);
    CsvTable bounds;
    bounds.add("speed_kmh", bv).add("boundary_order", bn);
    const std::string stem = cases.size() > 1 ? "wear_map_" + std::to_string(k + 1) : "wear_map";
    Figure fig(stem, 1200, 800);
    const std::string cf = fig.addData("cells", cells);
    std::string plot = "plot " + gnuplotQuote(cf) +
                       " using 1:2:3:(0.5):4 with boxxyerror fs solid 1.0 noborder lc palette "
                       "notitle";
    if (!bv.empty())
      plot += ", " + gnuplotQuote(fig.addData("boundaries", bounds)) +
              " using 1:2 with points pt 7 ps 0.6 lc rgb \"black\" title \"boundary (sign "
              "change) at each speed\"";
    // Each family of boundaries with the same label, drawn as the fixed-frequency curve
    // n = f_b C / V of its median frequency: where the points follow it, the boundary is
    // a fixed frequency. Families seen at fewer than three speeds are left as points.
    const double v_lo = *std::min_element(speeds.begin(), speeds.end());
    const double v_hi = *std::max_element(speeds.begin(), speeds.end());
    int c = 1;
    for (auto& [name, fs] : mode_f) {
      if (fs.size() < 3) continue;
      std::sort(fs.begin(), fs.end());
      const double fm = fs[fs.size() / 2];
      std::vector<double> cv, cn;
      for (int i = 0; i <= 100; ++i) {
        const double s = v_lo + (v_hi - v_lo) * i / 100.0;
        const double order = fm * C / (s / 3.6);
        if (order < first_order - 0.5 || order > last_order + 0.5) continue;
        cv.push_back(s);
        cn.push_back(order);
      }
      if (cv.empty()) continue;
      CsvTable curve;
      curve.add("speed_kmh", cv).add("order", cn);
      plot += ", " + gnuplotQuote(fig.addData("mode_" + std::to_string(c), curve)) +
              " using 1:2 with lines lw 2 dt 2 lc rgb \"" + colours[c % 6] + "\" title " +
              gnuplotQuote("n = f_b C / V, f_b = " + formatNumber(std::round(fm * 10.0) / 10.0) +
                           " Hz (median of " + std::to_string(fs.size()) + " speeds): " + name);
      ++c;
    }
    fig.setScript(
        "set title " +
        gnuplotQuote("Evolution tendency over order and speed, " + what +
                     (cases.size() > 1 ? ", " + labels[k] : std::string()) +
                     " (red: grows, blue: wears away)") +
        "\nset xlabel \"speed [km/h]\"\nset ylabel \"order\"\nset xrange [" +
        formatNumber(v_lo - dv.begin()->second) + ":" + formatNumber(v_hi + dv.rbegin()->second) +
        "]\nset yrange [" + formatNumber(first_order - 0.5) + ":" + formatNumber(last_order + 0.5) +
        "]\nset cbrange [-1:1]\nset cblabel \"tendency −cos(ϕ)|H| / max (per speed)\"\n"
        "set palette defined (-1 \"#2166ac\", -0.5 \"#92c5de\", 0 \"#f7f7f7\", 0.5 \"#f4a582\", "
        "1 \"#b2182b\")\nset key below\n" +
        plot + "\n");
    fig.render(ctx.results);
  }
  // The dominant order against speed, every traction case.
  Figure fig("dominant_order", 1100, 650);
  std::string plot;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    std::vector<double> v, d;
    for (const PointReport& p : cases[k])
      if (p.report.dominant_order) {
        v.push_back(p.speed_kmh);
        d.push_back(*p.report.dominant_order);
      }
    if (v.empty()) continue;
    CsvTable t;
    t.add("speed_kmh", v).add("dominant_order", d);
    plot += std::string(plot.empty() ? "plot " : ", ") +
            gnuplotQuote(fig.addData("case_" + std::to_string(k + 1), t)) +
            " using 1:2 with linespoints pt 7 ps 0.8 lw 1.5 lc rgb \"" + colours[k % 6] +
            "\" title " + gnuplotQuote(labels[k]);
  }
  if (plot.empty()) return;
  fig.setScript("set title " +
                gnuplotQuote("Dominant order (largest tendency) against speed, " + what) +
                "\nset xlabel \"speed [km/h]\"\nset ylabel \"dominant order\"\nset grid\nset "
                "yrange [0:" +
                formatNumber(last_order + 1) + "]\nset key top right\n" + plot + "\n");
  fig.render(ctx.results);
}

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const Json& s = ctx.config["wear_map"];
  const double C = c.circumference_m();
  const std::string channel = s["excitation"];
  const bool anti_phase = s["wheels"] == "anti_phase";
  const std::string kind = wearFrfKindName(channel, anti_phase);
  const bool antisymmetric = findWearInputKind(kind).antisymmetric;
  const bool label_modes = s["label_modes"];
  WearProbeSettings ps;
  ps.settling_s = s["settling_s"];
  ps.revolutions = s["revolutions"];
  ps.points = s["points_per_revolution"].get<std::size_t>();

  Json tractions = s["tractions"];
  if (tractions.empty()) tractions.push_back(ctx.config["traction"]);
  std::vector<double> speeds;
  for (const Json& v : s["speeds_kmh"]) speeds.push_back(v.get<double>() / 3.6);
  const std::size_t nv = speeds.size(), nt = tractions.size();

  std::vector<SimulationCase> cases;
  for (const Json& t : tractions) {
    SimulationCase ct = c;
    ct.run.traction = tractionFrom(t);
    cases.push_back(ct);
  }
  std::vector<frf::Probe> probes;
  for (const SimulationCase& ct : cases)
    probes.push_back(makeWearProbe(ct, ctx.plugins, ctx.config["wear"], kind, ps));

  std::atomic<std::size_t> finished{0};
  ctx.progress.start("wear_map", static_cast<double>(nv * nt));
  const std::vector<Json> results = runSweep(
      nv * nt, ctx.options.jobs,
      [&](std::size_t i) {
        const std::size_t k = i / nv, j = i % nv;
        frf::MultiOrderSettings ms;
        ms.speed_m_s = speeds[j];
        ms.first_order = s["first_order"];
        ms.last_order = s["last_order"];
        ms.amplitude_m = s["order_amplitude_um"].get<double>() * 1e-6;
        ms.realisations = s["realisations"];
        ms.seed = c.seed;
        ms.circumference_m = C;
        MapPoint p;
        p.speed_m_s = speeds[j];
        p.frf = frf::calcMultiOrderFrf(ms, probes[k]);
        // One linearisation per point: its stability and its modes.
        const RunningModes modes = calcRunningModes(cases[k], ctx.plugins, speeds[j]);
        p.growth_rate_1_per_s = modes.growth_rate_1_per_s;
        p.modes = modes.modes;
        return toJson(p);
      },
      [&](std::size_t) {
        const std::size_t k = ++finished;
        ctx.progress.update(
            static_cast<double>(k),
            std::to_string(k) + "/" + std::to_string(nv * nt) + " points on this process");
      });
  ctx.progress.finish();

  const int first_order = s["first_order"], last_order = s["last_order"];
  std::vector<std::vector<PointReport>> reports(nt);
  std::vector<std::string> labels;
  for (const Json& t : tractions) labels.push_back(tractionLabel(t));
  std::vector<double> c_case, c_speed, c_order, c_f, c_amp, c_phase, c_et, c_raw, c_re, c_im,
      c_grow, c_stable, c_cross;
  Json summary_cases = Json::array();
  for (std::size_t k = 0; k < nt; ++k) {
    Json per_speed = Json::array();
    std::vector<double> dominant;
    for (std::size_t j = 0; j < nv; ++j) {
      const MapPoint p = fromJson(results[k * nv + j]);
      PointReport r = reportOf(p, C, last_order, antisymmetric, label_modes);
      for (std::size_t i = 0; i < r.f.size(); ++i) {
        c_case.push_back(static_cast<double>(k + 1));
        c_speed.push_back(r.speed_kmh);
        c_order.push_back(p.frf[i].order);
        c_f.push_back(r.f[i]);
        c_amp.push_back(r.amp[i]);
        c_phase.push_back(r.phase[i]);
        c_et.push_back(r.et[i]);
        c_raw.push_back(r.et_raw[i]);
        c_re.push_back(r.re[i]);
        c_im.push_back(r.im[i]);
        c_grow.push_back(std::isfinite(r.et[i]) && r.et[i] > 0.0 ? 1.0 : 0.0);
        c_stable.push_back(r.stable ? 1.0 : 0.0);
        c_cross.push_back(r.cross_ratio[i]);
      }
      Json boundaries = Json::array();
      for (std::size_t b = 0; b < r.boundaries_Hz.size(); ++b) {
        Json e = {{"frequency_Hz", std::round(r.boundaries_Hz[b] * 100.0) / 100.0},
                  {"order", std::round(r.boundaries_Hz[b] * C / p.speed_m_s * 100.0) / 100.0}};
        if (b < r.boundary_modes.size()) {
          e["mode"] = r.boundary_modes[b];
          e["mode_frequency_Hz"] = std::isfinite(r.boundary_mode_Hz[b])
                                       ? Json(std::round(r.boundary_mode_Hz[b] * 100.0) / 100.0)
                                       : Json(nullptr);
        }
        boundaries.push_back(e);
      }
      per_speed.push_back(
          {{"speed_kmh", r.speed_kmh},
           {"stable", r.stable},
           {"running_growth_rate_1_per_s", p.growth_rate_1_per_s},
           {"boundaries", boundaries},
           {"boundary_orders", rounded(r.report.boundary_orders, 100.0)},
           {"growing_orders", r.report.growing_orders},
           {"dominant_order",
            r.report.dominant_order ? Json(*r.report.dominant_order) : Json(nullptr)}});
      dominant.push_back(r.report.dominant_order ? *r.report.dominant_order
                                                 : std::numeric_limits<double>::quiet_NaN());
      reports[k].push_back(std::move(r));
    }
    summary_cases.push_back({{"traction", tractions[k]},
                             {"label", labels[k]},
                             {"dominant_order", rounded(dominant, 1.0)},
                             {"speeds", per_speed}});
  }
  CsvTable table;
  if (nt > 1) table.add("traction_case", c_case);
  table.add("speed_kmh", c_speed)
      .add("order", c_order)
      .add("frequency_Hz", c_f)
      .add("amplitude", c_amp)
      .add("phase_deg", c_phase)
      .add("tendency", c_et)
      .add("tendency_unnormalised", c_raw)
      .add("transfer_real", c_re)
      .add("transfer_imag", c_im)
      .add("growing", c_grow)
      .add("stable", c_stable)
      .add("cross_part_ratio", c_cross);
  ctx.results.writeCsv("wear_map.csv", table);

  const std::string what = findWearInputKind(kind).label;
  writeFigures(ctx, reports, labels, C, first_order, last_order, what);

  Json speeds_kmh = Json::array();
  for (double v : speeds) speeds_kmh.push_back(v * 3.6);
  ctx.results.writeJson(
      "summary.json",
      {{"type", "wear_map"},
       {"excitation", channel},
       {"wheels", s["wheels"]},
       {"input_kind", kind},
       {"circumference_m", C},
       {"first_order", first_order},
       {"last_order", last_order},
       {"speeds_kmh", speeds_kmh},
       {"cases", summary_cases},
       {"amplitude_unit", "m of wear depth per passage per m of excitation (dimensionless)"},
       {"tendency_note",
        "tendency normalised per speed by the largest |Re H| over the orders of that speed (as "
        "the single-speed wear_frf); tendency_unnormalised = -Re H compares speeds"},
       {"stability_note",
        "a speed whose running state (linearised on a perfect track) grows faster than 1e-3 1/s "
        "is unstable: no tendency there"}});
}

}  // namespace

ExperimentType wearMapExperiment() {
  return {"wear_map",
          "the multi-order wear FRF at every speed (and traction) of a list: evolution tendency "
          "over order and speed, boundaries labelled with the modes (METHOD §5, §12)",
          &schema, &check, &run};
}

}  // namespace polywear
