/** Experiment type `wear_frf`: the instantaneous-wear FRF and the evolution tendency
curve of METHOD §5, by the published speed sweep (one harmonic of wavelength C/n, the
speed swept so that f = nV/C covers the band) or by many orders at once at one speed.
The transfer of order n is c_n(averaged instantaneous wear) / c_n(excitation at the
contact) (frf_analysis.h): amplitude in metres of wear per passage per metre of
excitation (dimensionless), phase of the wear against the excitation; the order grows
where the tendency −cos(ϕ)·|H| is positive. **/
#include <cmath>
#include <limits>
#include <optional>

#include "core/text.h"
#include "results/figure.h"
#include "workflows/frf_analysis.h"
#include "workflows/registry.h"
#include "workflows/running_modes.h"
#include "workflows/stability.h"
#include "workflows/wear_inputs.h"
#include "workflows/wheelset_probe.h"

namespace polywear {
namespace {

Json schema() {
  return experimentSchema({{"wear", wearSectionSchema()},
                           {"wear_frf", Json::parse(R"json({"type": "object", "properties": {
          "method": {"type": "string", "enum": ["speed_sweep", "multi_order"], "default": "speed_sweep",
                     "description": "speed_sweep: one order, speed swept (published); multi_order: many orders at speed_kmh"},
          "excitation": {"type": "string", "enum": ["oor", "rail"], "default": "oor",
                         "description": "harmonic wheel OOR on both wheels, or vertical irregularity of both rails"},
          "wheels": {"type": "string", "enum": ["in_phase", "anti_phase"], "default": "in_phase",
                     "description": "in_phase: the same harmonic on both sides (H of the left-right mean); anti_phase: the right side shifted by 180 deg (H of half the left-right difference: roll, cross level)"},
          "order": {"type": "integer", "minimum": 1, "maximum": 500, "default": 5,
                    "description": "speed_sweep: the excitation has wavelength C / order"},
          "amplitude_um": {"type": "number", "exclusiveMinimum": 0, "maximum": 1000, "default": 10, "unit": "um",
                           "description": "speed_sweep: amplitude of the harmonic"},
          "frequency_min_Hz": {"type": "number", "exclusiveMinimum": 0, "default": 5, "unit": "Hz",
                               "description": "speed_sweep: first excitation frequency"},
          "frequency_max_Hz": {"type": "number", "exclusiveMinimum": 0, "maximum": 5000, "default": 500, "unit": "Hz",
                               "description": "speed_sweep: last excitation frequency"},
          "frequency_step_Hz": {"type": "number", "exclusiveMinimum": 0, "default": 5, "unit": "Hz",
                                "description": "speed_sweep: spacing of the frequencies"},
          "first_order": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 1,
                          "description": "multi_order: lowest order excited"},
          "last_order": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 60,
                         "description": "multi_order: highest order excited"},
          "order_amplitude_um": {"type": "number", "exclusiveMinimum": 0, "maximum": 100, "default": 0.2, "unit": "um",
                                 "description": "multi_order: amplitude of each order (small: the orders must not interact)"},
          "realisations": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 1,
                           "description": "multi_order: runs with independent random phases, averaged (H1 estimate)"},
          "settling_s": {"type": "number", "minimum": 0, "maximum": 100, "default": 0.5, "unit": "s",
                         "description": "simulated and discarded before recording, at every point"},
          "revolutions": {"type": "integer", "minimum": 1, "maximum": 10000, "default": 2,
                          "description": "revolutions recorded and averaged at every point"},
          "points_per_revolution": {"type": "integer", "minimum": 64, "maximum": 65536, "default": 4096,
                                    "description": "uniform angle grid of the wear and the excitation"},
          "report_max_order": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 40,
                               "description": "highest order reported at each speed (polygons of interest: up to ~40)"},
          "report_speeds_kmh": {"type": "array", "items": {"type": "number", "exclusiveMinimum": 0, "unit": "km/h"},
                                "default": [70, 120],
                                "description": "speeds at which boundary, growing and dominant orders are reported"}}})json")}});
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  const Json& f = config["wear_frf"];
  if (!config["excitations"].empty())
    diag.add("/excitations",
             "wear_frf makes its own harmonic excitation (wear_frf.excitation); leave excitations "
             "empty");
  const int M = f["points_per_revolution"];
  if (f["method"] == "speed_sweep") {
    if (f["frequency_min_Hz"].get<double>() > f["frequency_max_Hz"].get<double>())
      diag.add("/wear_frf/frequency_min_Hz", "must not exceed frequency_max_Hz (" +
                                                 f["frequency_max_Hz"].dump() + "), got " +
                                                 f["frequency_min_Hz"].dump());
    if (2 * f["order"].get<int>() >= M)
      diag.add("/wear_frf/order",
               "must be below points_per_revolution / 2 (" + std::to_string(M / 2) + ")");
  } else {
    if (f["first_order"].get<int>() > f["last_order"].get<int>())
      diag.add("/wear_frf/first_order", "must not exceed last_order (" + f["last_order"].dump() +
                                            "), got " + f["first_order"].dump());
    if (2 * f["last_order"].get<int>() >= M)
      diag.add("/wear_frf/last_order",
               "must be below points_per_revolution / 2 (" + std::to_string(M / 2) + ")");
  }
}

/** Values rounded to 1/per (e.g. per = 100: two decimals), as the nearest double. **/
Json rounded(const std::vector<double>& v, double per) {
  Json j = Json::array();
  for (double x : v) j.push_back(std::round(x * per) / per);
  return j;
}

void writeFigures(RunContext& ctx, const std::vector<double>& f, const std::vector<double>& amp,
                  const std::vector<double>& phase, const std::vector<double>& et,
                  const std::vector<double>& stable, const std::vector<double>& boundaries,
                  const std::vector<std::string>& boundary_modes,
                  const std::vector<frf::SpeedReport>& reports, const std::string& what, double C) {
  // Stable points make the curves; unstable ones (above the critical speed) are drawn
  // as crosses of their own and have no tendency.
  std::vector<double> fs, as, ps, es, fu, au, pu;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (stable[i] > 0.0) {
      fs.push_back(f[i]);
      as.push_back(amp[i]);
      ps.push_back(phase[i]);
      es.push_back(et[i]);
    } else {
      fu.push_back(f[i]);
      au.push_back(amp[i]);
      pu.push_back(phase[i]);
    }
  }
  CsvTable t;
  t.add("frequency_Hz", fs).add("amplitude", as).add("phase_deg", ps).add("tendency", es);
  CsvTable tu;
  tu.add("frequency_Hz", fu).add("amplitude", au).add("phase_deg", pu);
  const std::string unstable_title = gnuplotQuote("unstable running state (left out)");
  // Growing bands: intervals between boundaries where the tendency is positive.
  std::string bands;
  if (!fs.empty()) {
    std::vector<double> edges = {fs.front()};
    for (double b : boundaries) edges.push_back(b);
    edges.push_back(fs.back());
    int obj = 1;
    for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
      const auto mid = frf::interpolateTendency(fs, es, 0.5 * (edges[i] + edges[i + 1]));
      if (mid && *mid > 0.0)
        bands += "set object " + std::to_string(obj++) + " rect from " + formatNumber(edges[i]) +
                 ", graph 0 to " + formatNumber(edges[i + 1]) +
                 ", graph 1 fc rgb \"#ffd8d8\" fs solid noborder behind\n";
    }
  }
  {
    Figure fig("wear_frf", 1100, 800);
    const std::string file = fig.addData("curve", t);
    const std::string ufile = fu.empty() ? std::string() : fig.addData("unstable", tu);
    auto unstablePlot = [&](int col) {
      return ufile.empty()
                 ? std::string()
                 : ", " + gnuplotQuote(ufile) + " using 1:" + std::to_string(col) +
                       " with points pt 2 ps 1.2 lc rgb \"#d62728\" title " + unstable_title;
    };
    fig.setScript(
        "set multiplot layout 2,1\n" + bands + "set title " +
        gnuplotQuote("Instantaneous-wear FRF, " + what + " (shaded: growing)") +
        "\nset xlabel \"frequency [Hz]\"\nset ylabel \"|H| [m wear per passage / m excitation]\"\n"
        "set logscale y\nset grid\nplot " +
        gnuplotQuote(file) + " using 1:2 with linespoints pt 7 ps 0.4 lw 1.5 notitle" +
        unstablePlot(2) +
        "\nunset logscale y\n"
        "set ylabel \"phase of wear against excitation [deg]\"\nset yrange [-180:180]\nset ytics "
        "90\n"
        "set title \"Phase (growing where 90 < |phase| <= 180)\"\nplot " +
        gnuplotQuote(file) + " using 1:3 with linespoints pt 7 ps 0.4 lw 1.5 notitle" +
        unstablePlot(3) + "\nunset multiplot\n");
    fig.render(ctx.results);
  }
  {
    Figure fig("tendency", 1100, 650);
    const std::string file = fig.addData("curve", t);
    std::string plot = "plot " + gnuplotQuote(file) +
                       " using 1:4 with lines lw 2 lc rgb \"black\" title \"tendency\"";
    if (!fu.empty()) {
      CsvTable marks;
      marks.add("frequency_Hz", fu).add("zero", std::vector<double>(fu.size(), 0.0));
      plot += ", " + gnuplotQuote(fig.addData("unstable", marks)) +
              " using 1:2 with points pt 2 ps 1.2 lc rgb \"#d62728\" title " + unstable_title;
    }
    std::string labels;
    int label = 1;
    // Each boundary with the mode nearest to it.
    for (std::size_t b = 0; b < boundaries.size() && b < boundary_modes.size(); ++b) {
      if (boundary_modes[b].empty()) continue;
      labels += "set arrow from " + formatNumber(boundaries[b]) + ", graph 0 to " +
                formatNumber(boundaries[b]) + ", graph 1 nohead lt 0 lc rgb \"#555555\"\n";
      labels += "set label " + std::to_string(label++) + " " +
                gnuplotQuote(formatNumber(std::round(boundaries[b] * 10.0) / 10.0) + " Hz ≈ " +
                             boundary_modes[b]) +
                " at " + formatNumber(boundaries[b]) + ", graph " +
                formatNumber(0.97 - 0.06 * static_cast<double>(b % 4)) +
                " left offset 0.5,0 font \",8\" tc rgb \"#333333\"\n";
    }
    const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
    for (std::size_t k = 0; k < reports.size(); ++k) {
      const frf::SpeedReport& r = reports[k];
      CsvTable o;
      std::vector<double> fo, no, eo;
      for (std::size_t i = 0; i < r.orders.size(); ++i) {
        fo.push_back(r.orders[i] * r.speed_m_s / C);
        no.push_back(r.orders[i]);
        eo.push_back(r.tendency[i]);
        if (r.tendency[i] > 0.0 || (r.dominant_order && *r.dominant_order == r.orders[i]))
          labels += "set label " + std::to_string(label++) + " \"" + std::to_string(r.orders[i]) +
                    "\" at " + formatNumber(fo.back()) + "," + formatNumber(eo.back()) +
                    " offset 0," + std::to_string(k % 2 ? -1 : 1) +
                    " center font \",8\" tc rgb \"" + colours[k % 5] + "\"\n";
      }
      o.add("frequency_Hz", fo).add("order", no).add("tendency", eo);
      const std::string of =
          fig.addData("orders_" + formatNumber(std::round(r.speed_m_s * 36.0) / 10.0) + "kmh", o);
      plot += ", " + gnuplotQuote(of) + " using 1:3 with points pt 7 ps 0.8 lc rgb \"" +
              colours[k % 5] + "\" title " +
              gnuplotQuote("orders at " + formatNumber(std::round(r.speed_m_s * 36.0) / 10.0) +
                           " km/h (labelled: growing)");
    }
    fig.setScript(bands + labels + "set title " +
                  gnuplotQuote("Evolution tendency −cos(ϕ)|H|, normalised, " + what) +
                  "\nset xlabel \"frequency [Hz]\"\nset ylabel \"tendency (> 0: grows)\"\nset "
                  "yrange [-1.1:1.1]\n"
                  "set grid\nset key bottom right\nset arrow from graph 0, first 0 to graph 1, "
                  "first 0 nohead lt 0\n" +
                  plot + "\n");
    fig.render(ctx.results);
  }
}

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const Json& s = ctx.config["wear_frf"];
  const double C = c.circumference_m();
  const std::string method = s["method"], channel = s["excitation"];
  const bool anti_phase = s["wheels"] == "anti_phase";
  const int revolutions = s["revolutions"];
  const std::size_t M = s["points_per_revolution"].get<std::size_t>();
  const double settle = s["settling_s"];

  WearProbeSettings ps;
  ps.settling_s = settle;
  ps.revolutions = revolutions;
  ps.points = M;
  const frf::Probe probe =
      makeWearProbe(c, ctx.plugins, ctx.config["wear"], wearFrfKindName(channel, anti_phase), ps);
  const frf::ProbeRunner runner =
      makeSweepRunner(ctx.options.jobs, ctx.progress, "wear_frf " + method);

  std::vector<frf::FrfPoint> points;
  if (method == "speed_sweep") {
    frf::SpeedSweepSettings ss;
    ss.order = s["order"];
    ss.amplitude_m = s["amplitude_um"].get<double>() * 1e-6;
    ss.circumference_m = C;
    const double f0 = s["frequency_min_Hz"], f1 = s["frequency_max_Hz"],
                 df = s["frequency_step_Hz"];
    for (long long i = 0;; ++i) {
      const double f = f0 + static_cast<double>(i) * df;
      if (f > f1 * (1.0 + 1e-12)) break;
      ss.frequencies_Hz.push_back(f);
    }
    points = frf::calcSpeedSweepFrf(ss, probe, runner);
  } else {
    frf::MultiOrderSettings ms;
    ms.speed_m_s = c.speed_m_s();
    ms.first_order = s["first_order"];
    ms.last_order = s["last_order"];
    ms.amplitude_m = s["order_amplitude_um"].get<double>() * 1e-6;
    ms.realisations = s["realisations"];
    ms.seed = c.seed;
    ms.circumference_m = C;
    points = frf::calcMultiOrderFrf(ms, probe, runner);
  }

  // Stability of the running state at each point's speed (stability.h): above the
  // critical speed there is no steady running state to measure a transfer about. Such a
  // point is reported and drawn apart, and left out of the tendency and its boundaries.
  std::vector<double> growth;
  {
    std::vector<std::pair<double, double>> seen;  // speed, growth rate
    for (const frf::FrfPoint& p : points) {
      double g = 0.0;
      bool found = false;
      for (const auto& [v, gv] : seen)
        if (v == p.speed_m_s) {
          g = gv;
          found = true;
        }
      if (!found) {
        g = calcRunningGrowthRate(c, ctx.plugins, p.speed_m_s);
        seen.push_back({p.speed_m_s, g});
      }
      growth.push_back(g);
    }
  }
  std::vector<double> f, amp, phase, speed_kmh, order, re, im, stable_flag;
  std::vector<double> f_stable;
  std::vector<frf::Complex> h_stable;
  Json unstable_points = Json::array();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const frf::FrfPoint& p = points[i];
    f.push_back(p.frequency_Hz);
    amp.push_back(frf::amplitudeOf(p.transfer[0]));
    phase.push_back(frf::phaseDegOf(p.transfer[0]));
    speed_kmh.push_back(p.speed_m_s * 3.6);
    order.push_back(p.order);
    re.push_back(p.transfer[0].real());
    im.push_back(p.transfer[0].imag());
    const bool stable = growth[i] <= kUnstableGrowthRate_1_per_s;
    stable_flag.push_back(stable ? 1.0 : 0.0);
    if (stable) {
      f_stable.push_back(p.frequency_Hz);
      h_stable.push_back(p.transfer[0]);
    } else {
      unstable_points.push_back({{"frequency_Hz", p.frequency_Hz},
                                 {"speed_kmh", p.speed_m_s * 3.6},
                                 {"order", p.order},
                                 {"growth_rate_1_per_s", growth[i]}});
    }
  }
  // The tendency over the stable points, NaN at the others.
  const std::vector<double> et_stable = frf::calcTendency(h_stable);
  std::vector<double> et(points.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0, k = 0; i < points.size(); ++i)
    if (stable_flag[i] > 0.0) et[i] = et_stable[k++];
  const std::vector<double> boundaries = frf::findBoundaryFrequencies(f_stable, et_stable);
  // The mode of the running system nearest to each boundary (METHOD §12), linearised at
  // the speed the boundary was measured at.
  std::vector<std::string> boundary_modes;
  Json boundary_modes_json = Json::array();
  for (double fb : boundaries) {
    const double V = method == "speed_sweep" ? fb * C / s["order"].get<double>() : c.speed_m_s();
    const std::vector<RunningMode> modes = calcRunningModes(c, ctx.plugins, V).modes;
    const std::optional<RunningMode> m = findModeNear(modes, fb, anti_phase);
    const std::string label = describeBoundary(modes, fb, anti_phase);
    boundary_modes.push_back(label);
    boundary_modes_json.push_back(
        {{"frequency_Hz", std::round(fb * 100.0) / 100.0},
         {"mode", m ? Json(label) : Json(nullptr)},
         {"mode_frequency_Hz",
          m ? Json(std::round(m->mode.undamped_frequency_Hz * 100.0) / 100.0) : Json(nullptr)},
         {"damping_ratio", m ? Json(m->mode.damping_ratio) : Json(nullptr)}});
  }
  // The wheelset's linear critical speed, scanned up to twice the fastest point.
  double v_top = 0.0;
  for (const frf::FrfPoint& p : points) v_top = std::max(v_top, p.speed_m_s);
  const std::optional<double> v_critical =
      calcCriticalSpeed(c, ctx.plugins, 5.0 / 3.6, 2.0 * v_top);

  CsvTable table;
  table.add("frequency_Hz", f)
      .add("order", order)
      .add("speed_kmh", speed_kmh)
      .add("amplitude", amp)
      .add("phase_deg", phase)
      .add("tendency", et)
      .add("transfer_real", re)
      .add("transfer_imag", im)
      .add("stable", stable_flag)
      .add("running_growth_rate_1_per_s", growth);
  ctx.results.writeCsv("wear_frf.csv", table);

  Json speeds = Json::array();
  std::vector<frf::SpeedReport> reports;
  std::vector<double> r_speed, r_order, r_freq, r_et, r_grow;
  for (const Json& v : s["report_speeds_kmh"]) {
    const double V = v.get<double>() / 3.6;
    const frf::SpeedReport r =
        frf::calcSpeedReport(f_stable, et_stable, V, C, s["report_max_order"].get<int>());
    reports.push_back(r);
    speeds.push_back(
        {{"speed_kmh", v},
         {"boundary_orders", rounded(r.boundary_orders, 100.0)},
         {"growing_orders", r.growing_orders},
         {"dominant_order", r.dominant_order ? Json(*r.dominant_order) : Json(nullptr)},
         {"orders_on_curve",
          r.orders.empty() ? Json(nullptr) : Json::array({r.orders.front(), r.orders.back()})}});
    for (std::size_t i = 0; i < r.orders.size(); ++i) {
      r_speed.push_back(v.get<double>());
      r_order.push_back(r.orders[i]);
      r_freq.push_back(r.orders[i] * V / C);
      r_et.push_back(r.tendency[i]);
      r_grow.push_back(r.tendency[i] > 0.0 ? 1 : 0);
    }
  }
  CsvTable orders_table;
  orders_table.add("speed_kmh", r_speed)
      .add("order", r_order)
      .add("frequency_Hz", r_freq)
      .add("tendency", r_et)
      .add("growing", r_grow);
  ctx.results.writeCsv("orders_at_speeds.csv", orders_table);

  const std::string what =
      (channel == "oor" ? std::string("wheel OOR") : std::string("vertical rail irregularity")) +
      (anti_phase ? std::string(" in anti-phase left/right") : std::string()) +
      (method == "speed_sweep"
           ? ", order " + s["order"].dump() + " swept in speed"
           : ", orders " + s["first_order"].dump() + "–" + s["last_order"].dump() + " at " +
                 formatNumber(c.speed_m_s() * 3.6) + " km/h");
  if (f.size() >= 2)
    writeFigures(ctx, f, amp, phase, et, stable_flag, boundaries, boundary_modes, reports, what, C);

  Json summary = {
      {"type", "wear_frf"},
      {"method", method},
      {"excitation", channel},
      {"wheels", s["wheels"]},
      {"circumference_m", C},
      {"amplitude_unit", "m of wear depth per passage per m of excitation (dimensionless)"},
      {"frequency_Hz", f},
      {"order", order},
      {"speed_kmh", speed_kmh},
      {"amplitude", amp},
      {"phase_deg", phase},
      {"tendency", et},
      {"boundary_frequencies_Hz", rounded(boundaries, 100.0)},
      {"boundary_modes", boundary_modes_json},
      {"speeds", speeds},
      {"stable",
       [&] {
         Json j = Json::array();
         for (double v : stable_flag) j.push_back(v > 0.0);
         return j;
       }()},
      {"running_growth_rate_1_per_s", growth},
      {"unstable_points", unstable_points},
      {"critical_speed_kmh", v_critical ? Json(*v_critical * 3.6) : Json(nullptr)},
      {"critical_speed_scanned_to_kmh", 2.0 * v_top * 3.6},
      {"stability_note",
       "growth rate of the running state linearised at each point's speed on a perfect track; a "
       "point with a growth rate above 1e-3 1/s is unstable and left out of tendency and "
       "boundaries"}};
  ctx.results.writeJson("summary.json", summary);
}

}  // namespace

ExperimentType wearFrfExperiment() {
  return {"wear_frf",
          "instantaneous-wear FRF and evolution tendency: boundary, growing and dominant orders "
          "(METHOD §5)",
          &schema, &check, &run};
}

}  // namespace polywear
