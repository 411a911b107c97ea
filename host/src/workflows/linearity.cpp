/** Experiment type `linearity` (METHOD §7): the wear fluctuation from the OOR alone, from
the track excitation alone, from both together, and the sum of the first two;
relative_residual = RMS(both − sum) / RMS(both). The three runs see the same track
realisation and the same OOR, and run in parallel. The fluctuation is the averaged
instantaneous wear with its mean removed, truncated at max_order (METHOD §3 step 4). **/
#include <cmath>

#include "analysis/fourier.h"
#include "core/text.h"
#include "results/plots.h"
#include "workflows/registry.h"
#include "workflows/sweep.h"
#include "workflows/wheelset_probe.h"

namespace polywear {
namespace {

Json schema() {
  return experimentSchema({{"wear", wearSectionSchema()},
                           {"linearity", Json::parse(R"json({"type": "object", "properties": {
          "oor": {"type": "array", "minItems": 1, "items": {"type": "object", "x-plugin": "excitation"},
                  "description": "the first excitation (usually the wheel OOR), {plugin, params} sections"},
          "track": {"type": "array", "minItems": 1, "items": {"type": "object", "x-plugin": "excitation"},
                    "description": "the second excitation (rail irregularity or white noise), {plugin, params} sections"},
          "revolutions": {"type": "integer", "minimum": 1, "maximum": 100000, "default": 5,
                          "description": "revolutions recorded and averaged"},
          "settling_s": {"type": "number", "minimum": 0, "maximum": 100, "default": 0.5, "unit": "s",
                         "description": "simulated and discarded before recording"},
          "points_per_revolution": {"type": "integer", "minimum": 64, "maximum": 65536, "default": 4096,
                                    "description": "uniform angle grid of the wear"},
          "max_order": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 40,
                        "description": "highest order of the wear fluctuation kept"}},
          "required": ["oor", "track"]})json")}});
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  if (!config["excitations"].empty())
    diag.add("/excitations",
             "linearity takes its excitations from linearity.oor and linearity.track; leave "
             "excitations empty");
  const Json& l = config["linearity"];
  if (2 * l["max_order"].get<int>() >= l["points_per_revolution"].get<int>())
    diag.add("/linearity/max_order", "must be below points_per_revolution / 2");
}

double rms(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (double x : a) s += x * x;
  for (double x : b) s += x * x;
  return std::sqrt(s / static_cast<double>(a.size() + b.size()));
}

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const Json& l = ctx.config["linearity"];
  const int max_order = l["max_order"];
  Json both = l["oor"];
  for (const Json& e : l["track"]) both.push_back(e);
  const Json cases[3] = {l["oor"], l["track"], both};
  const char* names[3] = {"oor_alone", "track_alone", "both"};

  ctx.progress.start("linearity", 3);
  std::atomic<int> finished{0};
  const std::vector<Json> results = runSweep(
      3, ctx.options.jobs,
      [&](std::size_t k) {
        ProbeOptions o;
        o.settling_s = l["settling_s"];
        o.revolutions = l["revolutions"];
        o.points = l["points_per_revolution"].get<std::size_t>();
        o.quantities = {ProbeQuantity::Wear};
        const ProbeOutput out = runWheelsetProbe(c, ctx.plugins, ctx.config["wear"], cases[k], o);
        Json j;
        for (int w = 0; w < 2; ++w)
          j[w == 0 ? "left" : "right"] =
              analysis::calcTruncatedSeries(out.grids[w][0], max_order, false);
        return j;
      },
      [&](std::size_t) {
        ctx.progress.update(++finished, std::to_string(finished.load()) + "/3 runs");
      });
  ctx.progress.finish();

  std::vector<double> w[3][2], sum[2], diff[2];
  for (int k = 0; k < 3; ++k)
    for (int s = 0; s < 2; ++s)
      w[k][s] = results[static_cast<std::size_t>(k)][s == 0 ? "left" : "right"]
                    .get<std::vector<double>>();
  Json per_wheel;
  for (int s = 0; s < 2; ++s) {
    for (std::size_t j = 0; j < w[0][s].size(); ++j) {
      sum[s].push_back(w[0][s][j] + w[1][s][j]);
      diff[s].push_back(w[2][s][j] - sum[s].back());
    }
    const std::vector<double> none;
    per_wheel[s == 0 ? "left" : "right"] = {
        {"relative_residual", rms(diff[s], none) / rms(w[2][s], none)},
        {"rms_both_m", rms(w[2][s], none)},
        {"rms_oor_alone_m", rms(w[0][s], none)},
        {"rms_track_alone_m", rms(w[1][s], none)}};
  }
  const double residual = rms(diff[0], diff[1]) / rms(w[2][0], w[2][1]);

  const std::size_t M = w[0][0].size();
  std::vector<double> angle;
  for (std::size_t j = 0; j < M; ++j)
    angle.push_back(360.0 * static_cast<double>(j) / static_cast<double>(M));
  CsvTable t;
  t.add("angle_deg", angle);
  for (int s = 0; s < 2; ++s) {
    const std::string p = s == 0 ? "left_" : "right_";
    for (int k = 0; k < 3; ++k) t.add(p + names[k] + "_wear_m", w[k][s]);
    t.add(p + "sum_wear_m", sum[s]).add(p + "both_minus_sum_wear_m", diff[s]);
  }
  ctx.results.writeCsv("linearity.csv", t);
  std::vector<LinePlot> panels;
  for (int s = 0; s < 2; ++s) {
    const std::string p = s == 0 ? "left_" : "right_", wheel = s == 0 ? "left" : "right";
    panels.push_back({"",
                      "Wear fluctuation, " + wheel + " wheel",
                      "angle_deg",
                      "wheel angle [deg]",
                      "wear [m per passage]",
                      {{p + "oor_alone_wear_m", "OOR alone"},
                       {p + "track_alone_wear_m", "track alone"},
                       {p + "both_wear_m", "both"},
                       {p + "sum_wear_m", "sum of the two alone"}},
                      "set xrange [0:360]\nset xtics 30"});
    panels.push_back({"",
                      "Both minus sum, " + wheel + " wheel (relative residual " +
                          formatNumber(per_wheel[wheel]["relative_residual"].get<double>()) + ")",
                      "angle_deg",
                      "wheel angle [deg]",
                      "wear [m per passage]",
                      {{p + "both_minus_sum_wear_m", "both − sum"}},
                      "set xrange [0:360]\nset xtics 30"});
  }
  renderLinePlots(ctx.results, "linearity", t, panels, 1100, 280);

  Json summary = {{"type", "linearity"},
                  {"relative_residual", residual},
                  {"left", per_wheel["left"]},
                  {"right", per_wheel["right"]},
                  {"max_order", max_order}};
  ctx.results.writeJson("summary.json", summary);
}

}  // namespace

ExperimentType linearityExperiment() {
  return {"linearity",
          "wear from OOR and track excitation together versus the sum of each alone (METHOD §7)",
          &schema, &check, &run};
}

}  // namespace polywear
