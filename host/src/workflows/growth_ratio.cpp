/** Experiment type `growth_ratio`: the amplitude ratio of one OOR order after one
update by a wear of relative amplitude B/A and phase ϕ (METHOD §4):

    A sin(nθ) − B sin(nθ + ϕ) = √(A² − 2AB cos ϕ + B²) · sin(nθ + ψ)
    growth ratio G = √((B/A)² − 2 (B/A) cos ϕ + 1)

G > 1 exactly when cos ϕ < B/(2A), i.e. for the tiny B/A of one revolution when the
wear is in anti-phase (90° < ϕ < 270°). **/
#include <cmath>

#include "core/text.h"
#include "results/figure.h"
#include "workflows/experiment.h"
#include "workflows/registry.h"

namespace polywear {
namespace {

constexpr double kPi = 3.14159265358979323846;

double growthRatio(double ratio, double phase_rad) {
  return std::sqrt(ratio * ratio - 2.0 * ratio * std::cos(phase_rad) + 1.0);
}

Json schema() {
  return Json::parse(R"json({
    "type": "object",
    "required": ["type"],
    "properties": {
      "type": {"type": "string"},
      "title": {"type": "string", "description": "free text"},
      "description": {"type": "string", "description": "free text"},
      "growth_ratio": {
        "type": "object",
        "properties": {
          "ratio_min": {"type": "number", "exclusiveMinimum": 0, "default": 1e-7,
                        "description": "smallest wear/OOR amplitude ratio B/A of the map"},
          "ratio_max": {"type": "number", "exclusiveMinimum": 0, "maximum": 10, "default": 1.0,
                        "description": "largest B/A of the map"},
          "ratio_points": {"type": "integer", "minimum": 2, "maximum": 2000, "default": 61,
                           "description": "B/A values, logarithmically spaced"},
          "phase_points": {"type": "integer", "minimum": 3, "maximum": 3601, "default": 181,
                           "description": "phase values over [0, 360] deg"},
          "curve_ratio": {"type": "number", "exclusiveMinimum": 0, "maximum": 10, "default": 1e-5,
                          "description": "B/A of the single curve (one revolution is ~1e-5)"}
        }
      }
    }
  })json");
}

void check(const Json& config, Diagnostics& diag) {
  const Json& g = config["growth_ratio"];
  if (g["ratio_min"].get<double>() >= g["ratio_max"].get<double>())
    diag.add("/growth_ratio/ratio_min",
             "must be < ratio_max (" + g["ratio_max"].dump() + "), got " + g["ratio_min"].dump());
}

void run(RunContext& ctx) {
  const Json& g = ctx.config["growth_ratio"];
  const double r0 = g["ratio_min"], r1 = g["ratio_max"], rc = g["curve_ratio"];
  const int nr = g["ratio_points"], np = g["phase_points"];

  std::vector<double> map_ratio, map_phase, map_growth, map_log;
  for (int i = 0; i < nr; ++i) {
    const double r = r0 * std::pow(r1 / r0, static_cast<double>(i) / (nr - 1));
    for (int j = 0; j < np; ++j) {
      const double ph = 360.0 * j / (np - 1);
      const double G = growthRatio(r, ph * kPi / 180.0);
      map_ratio.push_back(r);
      map_phase.push_back(ph);
      map_growth.push_back(G);
      map_log.push_back(std::log10(r));
    }
  }
  CsvTable map;
  map.add("wear_to_oor_ratio", map_ratio)
      .add("phase_deg", map_phase)
      .add("growth_ratio", map_growth);
  ctx.results.writeCsv("growth_ratio_map.csv", map);

  std::vector<double> phase, growth, change_ppm;
  std::vector<double> growing_from, growing_to;
  double max_growth = 0.0, max_phase = 0.0;
  for (int j = 0; j < np; ++j) {
    const double ph = 360.0 * j / (np - 1);
    const double G = growthRatio(rc, ph * kPi / 180.0);
    phase.push_back(ph);
    growth.push_back(G);
    change_ppm.push_back((G - 1.0) * 1e6);
    if (G > max_growth) {
      max_growth = G;
      max_phase = ph;
    }
  }
  CsvTable curve;
  curve.add("phase_deg", phase).add("growth_ratio", growth).add("growth_change_ppm", change_ppm);
  ctx.results.writeCsv("growth_ratio_curve.csv", curve);

  // Growth band: G > 1 ⇔ cos ϕ < (B/A)/2, exact.
  const double c = rc / 2.0;
  Json band = nullptr;
  if (c < 1.0) {
    const double edge = std::acos(c) * 180.0 / kPi;
    band = {edge, 360.0 - edge};
  }

  Figure fmap("growth_ratio_map");
  {
    // pm3d needs blank lines between scan lines; write one block per ratio.
    std::string dat = "# log10_ratio phase_deg relative_growth_per_ratio\n";
    char line[128];
    for (int i = 0; i < nr; ++i) {
      for (int j = 0; j < np; ++j) {
        const std::size_t k = static_cast<std::size_t>(i) * np + j;
        std::snprintf(line, sizeof line, "%.8g %.8g %.8g\n", map_log[k], map_phase[k],
                      (map_growth[k] - 1.0) / map_ratio[k]);
        dat += line;
      }
      dat += "\n";
    }
    ctx.results.writeText("figures/growth_ratio_map_grid.dat", dat);
  }
  fmap.setScript(
      R"gp(set title "Growth of one order after one update: (G − 1) / (B/A)  (→ −cos ϕ for small B/A)"
set xlabel "log10(B/A), wear amplitude / OOR amplitude"
set ylabel "phase of wear against OOR, ϕ [deg]"
set ytics 45
set view map
set pm3d map
set palette defined (-1 "blue", 0 "white", 1 "red")
set cbrange [-1:1]
set cblabel "(G − 1)/(B/A)   > 0: the order grows"
splot "growth_ratio_map_grid.dat" using 1:2:3 with pm3d
)gp");
  fmap.render(ctx.results);

  Figure fcurve("growth_ratio_curve");
  const std::string file = fcurve.addData("curve", curve);
  fcurve.setScript(R"gp(set title "Growth ratio at B/A = )gp" + formatNumber(rc) + R"gp("
set xlabel "phase of wear against OOR, ϕ [deg]"
set ylabel "G − 1 [ppm]"
set xtics 45
set xrange [0:360]
set object 1 rect from 90, graph 0 to 270, graph 1 fc rgb "#ffe0e0" behind
set label 1 "growing (cos ϕ < 0)" at 180, graph 0.9 center
plot ")gp" + file + R"gp(" using 1:3 with lines lw 2 lc rgb "black"
)gp");
  fcurve.render(ctx.results);

  Json summary = {{"type", "growth_ratio"},
                  {"curve_ratio", rc},
                  {"max_growth_ratio", max_growth},
                  {"max_growth_phase_deg", max_phase},
                  {"growing_phase_band_deg", band},
                  {"files",
                   {"growth_ratio_map.csv", "growth_ratio_curve.csv",
                    "figures/growth_ratio_map.png", "figures/growth_ratio_curve.png"}}};
  ctx.results.writeJson("summary.json", summary);
}

}  // namespace

ExperimentType growthRatioExperiment() {
  return {"growth_ratio",
          "growth ratio of an order over wear/OOR amplitude ratio and phase (METHOD §4)", &schema,
          &check, &run};
}

}  // namespace polywear
