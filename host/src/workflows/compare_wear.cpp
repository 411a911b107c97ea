/** Experiment type `compare_wear`: one simulated contact history evaluated by several
wear plug-ins. All models see the same contact states at the same steps; each one's
instantaneous wear is mapped onto the wheel angle and averaged over the revolutions.
The fluctuation (mean removed) is written raw and normalised by its RMS, with the
correlation between models: METHOD §9 expects the fluctuations to look alike and the
models to differ mainly in the coefficient. **/
#include <cmath>

#include "analysis/fourier.h"
#include "core/parameters.h"
#include "core/text.h"
#include "results/plots.h"
#include "workflows/experiment.h"
#include "workflows/registry.h"
#include "workflows/revolutions.h"
#include "workflows/simulation_case.h"
#include "workflows/wear_evaluator.h"

namespace polywear {
namespace {

/** The `compare_wear` section (its wear models are read as they are). **/
struct CompareWearSettings {
  int revolutions{};
  double settling_revolutions{};
  std::size_t points_per_revolution{};
  int max_order{};
};

const ParameterTable<CompareWearSettings>& compareWearParameters() {
  static const ParameterTable<CompareWearSettings> table = [] {
    using P = CompareWearSettings;
    ParameterTable<P> t;
    t.other("models", Json::parse(R"json({"type": "array", "minItems": 1,
        "items": {"type": "object", "x-plugin": "wear"},
        "default": [{"plugin": "kth"}, {"plugin": "usfd"}, {"plugin": "brr"}, {"plugin": "zobory"}],
        "description": "wear plug-ins to compare {plugin, params}"})json"));
    t.add("revolutions", &P::revolutions)
        .min(1)
        .max(100000)
        .def(2)
        .describe("wheel revolutions simulated and averaged");
    t.add("settling_revolutions", &P::settling_revolutions)
        .min(0)
        .max(1000)
        .def(0.5)
        .describe("revolutions run and discarded first");
    t.add("points_per_revolution", &P::points_per_revolution)
        .min(64)
        .max(65536)
        .def(4096)
        .describe("uniform angle grid of the wear");
    t.add("max_order", &P::max_order)
        .min(1)
        .max(1000)
        .def(40)
        .describe("orders kept in the filtered fluctuation");
    return t;
  }();
  return table;
}

Json schema() {
  Json s = experimentSchema({{"compare_wear", compareWearParameters().schema()}});
  s["properties"]["excitations"]["default"] = Json::parse(
      R"json([{"plugin": "oor", "params": {"wheel": "both", "source": "file", "file": "oor/measured_like.csv"}}])json");
  return s;
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  const CompareWearSettings c = compareWearParameters().fill(config["compare_wear"]);
  if (c.max_order >= static_cast<int>(c.points_per_revolution) / 2)
    diag.add("/compare_wear/max_order", "must be below points_per_revolution / 2");
}

double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0.0;
}

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const CompareWearSettings cw = compareWearParameters().fill(ctx.config["compare_wear"]);
  const Json& models = ctx.config["compare_wear"]["models"];
  const int revolutions = cw.revolutions, max_order = cw.max_order;
  const double settle = cw.settling_revolutions;
  const std::size_t M = cw.points_per_revolution;
  const std::size_t K = models.size();

  // Labels: the plug-in name, numbered where a plug-in appears more than once.
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < K; ++k) {
    const std::string name = models[k]["plugin"];
    int same = 0, before = 0;
    for (std::size_t j = 0; j < K; ++j)
      if (models[j]["plugin"] == name) {
        ++same;
        if (j < k) ++before;
      }
    labels.push_back(same > 1 ? name + "_" + std::to_string(before + 1) : name);
  }

  auto system = makeWheelsetSystem(c, ctx.plugins);
  model::ExcitationSet excitations(ctx.plugins, c.excitations);
  const double C = c.circumference_m();
  const double x0 = c.run.track_start_m, x1 = x0 + (settle + revolutions + 1.0) * C + 1.0;
  const ExcitationSetup setup = excitationSetup(c, 0, 0, x0 - 1.0, x1);
  excitations.prepare(setup);
  system->setTrackInputs(excitations.sampleTrack(setup, c.rail_sample_step_m));
  auto wheels = excitations.sampleWheels(M);
  for (std::uint32_t w = 0; w < 2; ++w) system->setWheelOor(w, model::PeriodicGrid(wheels[w]));

  std::vector<std::unique_ptr<WearEvaluator>> eval[2];
  std::vector<double> index_sum(K, 0.0);
  long long samples = 0;
  for (int w = 0; w < 2; ++w)
    for (std::size_t k = 0; k < K; ++k)
      eval[w].push_back(std::make_unique<WearEvaluator>(ctx.plugins, models[k], c.contact));

  // One channel per wear model.
  RevolutionWindow window;
  window.settling_revolutions = settle;
  window.revolutions = revolutions;
  window.points_per_revolution = M;
  window.channels = K;
  ctx.progress.start("compare_wear", settle + revolutions);
  const RevolutionGrids grids = runRevolutions(
      *system, c.integrator, window,
      [&](std::uint32_t w, const model::ContactRecord& rec, double* v) {
        for (std::size_t k = 0; k < K; ++k) {
          const WearOutput out = eval[w][k]->evaluate(rec);
          v[k] = out.depth_m;
          if (w == 0) index_sum[k] += out.index_N_per_m2;
        }
        if (w == 0) ++samples;
      },
      [&](double done) {
        ctx.progress.update(done, "revolution " + formatNumber(std::floor(done * 10) / 10));
      });
  ctx.progress.finish();

  const char* wheel_names[2] = {"left", "right"};
  std::vector<double> angle(M);
  for (std::size_t j = 0; j < M; ++j)
    angle[j] = 360.0 * static_cast<double>(j) / static_cast<double>(M);
  Json per_model = Json::array();
  Json corr[2];
  CsvTable table;
  table.add("angle_deg", angle);
  std::vector<std::vector<double>> normalised[2];
  for (int w = 0; w < 2; ++w) {
    std::vector<std::vector<double>> fluct(K);
    for (std::size_t k = 0; k < K; ++k) {
      const std::vector<double> avg = grids.average(static_cast<std::uint32_t>(w), k);
      fluct[k] = analysis::calcTruncatedSeries(avg, max_order, false);
      const double r = rms(fluct[k]);
      std::vector<double> norm(M, 0.0);
      for (std::size_t j = 0; j < M; ++j) norm[j] = r > 0 ? fluct[k][j] / r : 0.0;
      normalised[w].push_back(norm);
      const std::string p = std::string(wheel_names[w]) + "_" + labels[k];
      table.add(p + "_wear_depth_m", avg)
          .add(p + "_fluctuation_m", fluct[k])
          .add(p + "_normalised", norm);
      double mean = 0;
      for (double v : avg) mean += v;
      mean /= static_cast<double>(M);
      if (w == 0)
        per_model.push_back({{"label", labels[k]},
                             {"plugin", models[k]["plugin"]},
                             {"params", models[k]["params"]},
                             {"mean_depth_m", mean},
                             {"fluctuation_rms_m", r},
                             {"fluctuation_to_mean", mean != 0 ? r / mean : 0.0},
                             {"mean_index_N_per_m2",
                              samples > 0 ? index_sum[k] / static_cast<double>(samples) : 0.0}});
    }
    corr[w] = Json::array();
    for (std::size_t a = 0; a < K; ++a) {
      Json row = Json::array();
      for (std::size_t b = 0; b < K; ++b) row.push_back(correlation(fluct[a], fluct[b]));
      corr[w].push_back(row);
    }
  }
  ctx.results.writeCsv("wear_compare.csv", table);
  double min_corr = 1.0;
  for (int w = 0; w < 2; ++w)
    for (const Json& row : corr[w])
      for (const Json& v : row) min_corr = std::min(min_corr, v.get<double>());
  ctx.results.writeJson("summary.json",
                        {{"type", "compare_wear"},
                         {"models", per_model},
                         {"labels", labels},
                         {"correlation", {{"left", corr[0]}, {"right", corr[1]}}},
                         {"min_correlation", min_corr},
                         {"revolutions", revolutions},
                         {"files", {"wear_compare.csv", "figures/wear_compare.png"}}});

  std::vector<Series> raw, norm;
  for (const std::string& l : labels) {
    raw.push_back({"left_" + l + "_fluctuation_m", l});
    norm.push_back({"left_" + l + "_normalised", l});
  }
  renderLinePlots(
      ctx.results, "wear_compare", table,
      {{"raw", "Wear fluctuation per model (left wheel, mean removed)", "angle_deg",
        "wheel angle [deg]", "wear depth per passage [m]", raw, "set xrange [0:360]\nset xtics 30"},
       {"norm", "Normalised by each model's RMS: the shapes to compare", "angle_deg",
        "wheel angle [deg]", "fluctuation / RMS [-]", norm, "set xrange [0:360]\nset xtics 30"}},
      1100, 380);
}

}  // namespace

ExperimentType compareWearExperiment() {
  return {"compare_wear",
          "one contact history evaluated by several wear models: fluctuations and correlation",
          &schema, &check, &run};
}

}  // namespace polywear
