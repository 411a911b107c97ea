/** Experiment type `convergence` (METHOD §6): the standard deviation around the
circumference of the instantaneous wear averaged over the first N revolutions, for
N = 1..revolutions. A harmonic rail excitation of wavelength L = (n/m)·C (n, m coprime)
repeats its pattern on the wheel after n revolutions, so the curve has its minima at
multiples of n; random irregularity needs many revolutions before it settles. **/
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/parallel.h"
#include "core/text.h"
#include "results/figure.h"
#include "workflows/frf_analysis.h"
#include "workflows/registry.h"
#include "workflows/sweep.h"
#include "workflows/wheelset_probe.h"

namespace polywear {
namespace {

Json schema() {
  return experimentSchema({{"wear", wearSectionSchema()},
                           {"convergence", Json::parse(R"json({"type": "object", "properties": {
          "revolutions": {"type": "integer", "minimum": 1, "maximum": 100000, "default": 40,
                          "description": "largest number of revolutions averaged"},
          "settling_s": {"type": "number", "minimum": 0, "maximum": 100, "default": 0.5, "unit": "s",
                         "description": "simulated and discarded before recording (in each segment)"},
          "points_per_revolution": {"type": "integer", "minimum": 64, "maximum": 65536, "default": 1024,
                                    "description": "uniform angle grid of the wear"},
          "segments": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 1,
                       "description": "consecutive stretches of the track run in parallel, each with its own settling"},
          "rail_harmonic": {"type": "object", "x-optional": true,
                            "description": "adds a vertical harmonic of both rails with wavelength C / cycles_per_revolution",
                            "properties": {
              "cycles_per_revolution": {"type": "number", "exclusiveMinimum": 0, "maximum": 1000,
                                        "description": "C / L, e.g. 5.3"},
              "amplitude_um": {"type": "number", "minimum": 0, "maximum": 1000, "default": 10, "unit": "um",
                               "description": "amplitude of the harmonic"}},
                            "required": ["cycles_per_revolution"]}}})json")}});
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  const Json& s = config["convergence"];
  if (s["segments"].get<int>() > s["revolutions"].get<int>())
    diag.add("/convergence/segments", "got " + s["segments"].dump() +
                                          ", must not exceed revolutions (" +
                                          s["revolutions"].dump() + ")");
  if (config["excitations"].empty() && !s.contains("rail_harmonic"))
    diag.add("/excitations",
             "convergence needs an excitation: give excitations or convergence.rail_harmonic");
}

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const Json& s = ctx.config["convergence"];
  const double C = c.circumference_m();
  const int revolutions = s["revolutions"], segments = s["segments"];
  const std::size_t M = s["points_per_revolution"].get<std::size_t>();

  Json excitations = c.excitations;
  std::optional<double> ratio;  // L / C of the one harmonic rail excitation
  int harmonics = 0;
  for (const Json& e : excitations)
    if (e["plugin"] == "rail_harmonic") {
      ++harmonics;
      ratio = e["params"]["wavelength_m"].get<double>() / C;
    }
  if (s.contains("rail_harmonic")) {
    const double cycles = s["rail_harmonic"]["cycles_per_revolution"];
    excitations.push_back(resolvedExcitationSection(
        ctx.plugins, {{"plugin", "rail_harmonic"},
                      {"params",
                       {{"wavelength_m", C / cycles},
                        {"amplitude_um", s["rail_harmonic"]["amplitude_um"]},
                        {"component", "vertical"},
                        {"rail", "both"}}}}));
    ++harmonics;
    ratio = 1.0 / cycles;
  }
  std::optional<long long> repeat;
  if (harmonics == 1 && ratio) repeat = frf::calcRepeatRevolutions(*ratio, 1e-6);

  std::vector<int> before(static_cast<std::size_t>(segments) + 1, 0);
  for (int k = 0; k < segments; ++k)
    before[static_cast<std::size_t>(k) + 1] = before[static_cast<std::size_t>(k)] +
                                              revolutions / segments +
                                              (k < revolutions % segments ? 1 : 0);
  const double length =
      (revolutions + 2.0) * C + c.speed_m_s() * s["settling_s"].get<double>() + 5.0;

  ctx.progress.start("convergence", revolutions);
  std::vector<std::atomic<double>> progress(static_cast<std::size_t>(segments));
  for (auto& p : progress) p = 0.0;
  PeriodicTask reporter(std::chrono::milliseconds(200), [&] {
    double d = 0;
    for (const auto& p : progress) d += std::max(0.0, p.load());
    ctx.progress.update(d, "revolution " + formatNumber(std::floor(d * 10) / 10) + "/" +
                               std::to_string(revolutions));
  });
  const std::vector<Json> parts =
      runSweep(static_cast<std::size_t>(segments), ctx.options.jobs, [&](std::size_t k) {
        ProbeOptions o;
        o.settling_s = s["settling_s"];
        o.revolutions = before[k + 1] - before[k];
        o.points = M;
        o.track_offset_m = before[k] * C;
        o.prepared_length_m = length;
        o.per_revolution = true;
        o.quantities = {ProbeQuantity::Wear};
        const ProbeOutput out =
            runWheelsetProbe(c, ctx.plugins, ctx.config["wear"], excitations, o, &progress[k]);
        return Json{{"left", out.wear_per_revolution[0]}, {"right", out.wear_per_revolution[1]}};
      });
  reporter.stop();
  ctx.progress.finish();

  std::vector<std::vector<double>> per_rev[2];
  for (const Json& p : parts)
    for (int w = 0; w < 2; ++w)
      for (const Json& g : p[w == 0 ? "left" : "right"])
        per_rev[w].push_back(g.get<std::vector<double>>());
  const std::vector<double> left = frf::calcConvergence(per_rev[0]),
                            right = frf::calcConvergence(per_rev[1]);
  std::vector<double> n, both;
  for (std::size_t i = 0; i < left.size(); ++i) {
    n.push_back(static_cast<double>(i + 1));
    both.push_back(std::sqrt(0.5 * (left[i] * left[i] + right[i] * right[i])));
  }
  std::vector<int> minima;
  for (std::size_t i = 1; i + 1 < both.size(); ++i)
    if (both[i] < both[i - 1] && both[i] < both[i + 1]) minima.push_back(static_cast<int>(i + 1));

  CsvTable t;
  t.add("revolutions", n).add("std_m", both).add("left_std_m", left).add("right_std_m", right);
  ctx.results.writeCsv("convergence.csv", t);

  Figure fig("convergence", 1100, 600);
  const std::string file = fig.addData("curve", t);
  std::string marks;
  if (repeat)
    for (long long k = *repeat; k <= revolutions; k += *repeat)
      marks += "set arrow from " + std::to_string(k) + ", graph 0 to " + std::to_string(k) +
               ", graph 1 nohead lt 0 lc rgb \"#d62728\"\n";
  fig.setScript(
      marks + "set title " +
      gnuplotQuote("Std of the averaged instantaneous wear around the circumference" +
                   (repeat ? "; dotted: multiples of " + std::to_string(*repeat) + " revolutions"
                           : std::string())) +
      "\nset xlabel \"revolutions averaged\"\nset ylabel \"std [m per passage]\"\nset logscale y\n"
      "set grid\nset key top right\nplot " +
      gnuplotQuote(file) + " using 1:3 with linespoints pt 7 ps 0.5 title \"left\", " +
      gnuplotQuote(file) + " using 1:4 with linespoints pt 6 ps 0.5 title \"right\"\n");
  fig.render(ctx.results);

  Json summary = {{"type", "convergence"},
                  {"revolutions", n},
                  {"std_m", both},
                  {"left_std_m", left},
                  {"right_std_m", right},
                  {"local_minima_revolutions", minima},
                  {"wavelength_over_circumference", ratio ? Json(*ratio) : Json(nullptr)},
                  {"repeat_revolutions", repeat ? Json(*repeat) : Json(nullptr)}};
  ctx.results.writeJson("summary.json", summary);
}

}  // namespace

ExperimentType convergenceExperiment() {
  return {"convergence",
          "std of the averaged instantaneous wear versus revolutions averaged (METHOD §6)", &schema,
          &check, &run};
}

}  // namespace polywear
