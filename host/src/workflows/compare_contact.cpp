/** Experiment type `compare_contact`: several contact plug-ins on one case, and whether
the choice changes which polygon orders grow.

1. Creep curves at one contact (creep_curves.h): the forces against longitudinal,
   lateral and spin creepage and along a combined path, from adhesion to full slip, for
   every model; the initial slopes against Kalker's linear coefficients on the same
   ellipse, the saturation levels and the wall time of one solution.
2. The dynamic consequence: the multi-order wear FRF of METHOD §5 at the experiment's
   speed with each model (model, excitation and wear law otherwise the same), with the
   stability flag of wear_frf (stability.h), and per model the boundary, growing and
   dominant orders. The probes of all models and realisations are one sweep (threads and
   MPI ranks).
3. Optionally a short evolution (METHOD §3) per model, each a results folder of its own
   under evolution/, with the levels after the last iteration side by side. **/
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <mutex>

#include "analysis/fourier.h"
#include "core/parallel.h"
#include "core/schema.h"
#include "core/text.h"
#include "results/figure.h"
#include "results/report.h"
#include "workflows/contact_input.h"
#include "workflows/creep_curves.h"
#include "workflows/frf_analysis.h"
#include "workflows/registry.h"
#include "workflows/stability.h"
#include "workflows/sweep.h"
#include "workflows/wheelset_probe.h"

namespace polywear {
namespace {

constexpr double kPi = 3.14159265358979323846;

/** The keys of wear_frf's section that the multi-order method uses, with their names,
defaults and ranges (wear_frf.cpp), so that both types read the same way. **/
Json frfSectionSchema() {
  const Json wf = wearFrfExperiment().schema()["properties"]["wear_frf"]["properties"];
  Json s = {{"type", "object"},
            {"description",
             "the multi-order wear FRF (METHOD §5) at speed_kmh with every model, as wear_frf's "
             "method multi_order"},
            {"properties",
             {{"enabled",
               {{"type", "boolean"},
                {"default", true},
                {"description", "compute the FRF and the tendency with every model"}}}}}};
  for (const char* k :
       {"excitation", "wheels", "first_order", "last_order", "order_amplitude_um", "realisations",
        "settling_s", "revolutions", "points_per_revolution", "report_max_order"}) {
    Json p = wf[k];
    std::string d = p.value("description", std::string());
    const std::string prefix = "multi_order: ";
    if (d.rfind(prefix, 0) == 0) p["description"] = d.substr(prefix.size());
    s["properties"][k] = p;
  }
  return s;
}

/** The section of the evolution type (evolution.cpp), plus whether to run it. **/
Json evolutionSectionSchema() {
  Json s = evolutionExperiment().schema()["properties"]["evolution"];
  s["description"] =
      "a short evolution (METHOD §3) per model from the top-level excitations; each is a results "
      "folder of its own under evolution/";
  s["properties"]["enabled"] = {{"type", "boolean"},
                                {"default", false},
                                {"description", "run the evolution with every model"}};
  s["properties"]["iterations"]["default"] = 5;
  return s;
}

Json creepSectionSchema() {
  Json s = Json::parse(R"json({"type": "object",
    "description": "creep curves at one contact: from the model's profiles at a lateral shift (default), from curvatures or from semi-axes",
    "properties": {
      "enabled": {"type": "boolean", "default": true, "description": "compute the creep curves"},
      "wheel": {"type": "string", "enum": ["left", "right"], "default": "left",
                "description": "with the model's profiles: which wheel's contact"},
      "lateral_shift_m": {"type": "number", "minimum": -0.05, "maximum": 0.05, "default": 0, "unit": "m",
                          "description": "with the model's profiles: lateral shift of the wheelset, positive to the left"},
      "vertical_load_N": {"type": "number", "exclusiveMinimum": 0, "unit": "N",
                          "description": "with the model's profiles: vertical wheel load (N = load / cos(contact angle)); absent: the model's static wheel load"},
      "normal_force_N": {"type": "number", "exclusiveMinimum": 0, "unit": "N",
                         "description": "with curvatures_1_per_m or semi_axes_m: the normal force"},
      "points": {"type": "integer", "minimum": 3, "maximum": 10001, "default": 61,
                 "description": "points per creep curve, evenly spaced from zero creepage"},
      "range_factor": {"type": "number", "exclusiveMinimum": 0, "maximum": 1e4, "default": 6,
                       "description": "each curve runs to this many times the creepage at which Kalker's linear force alone reaches muN (xi* = muN/(G a b C11), eta*, phi*)"},
      "saturation_factor": {"type": "number", "exclusiveMinimum": 0, "maximum": 1e6, "default": 200,
                            "description": "the full-slip level of the table is read at this many times xi*, eta*, phi* (the combined path: saturation_factor / range_factor times its end)"},
      "combined": {
        "type": "object", "x-optional": true,
        "description": "the creepage at the end of the combined path, which runs from zero to it; absent: range_factor (xi*, eta*, 0)/sqrt(2)",
        "properties": {
          "longitudinal": {"type": "number", "default": 0, "description": "xi (dimensionless)"},
          "lateral": {"type": "number", "default": 0, "description": "eta (dimensionless)"},
          "spin_1_per_m": {"type": "number", "default": 0, "unit": "1/m", "description": "phi"}
        }
      }
    }})json");
  Json shape = contactShapeSchemas();
  shape["curvatures_1_per_m"]["description"] =
      "principal curvatures at the contact, convex positive, 0 = flat (instead of the model's "
      "profiles)";
  shape["semi_axes_m"]["description"] =
      "the contact ellipse given directly (instead of the model's profiles)";
  s["properties"].update(shape);
  return s;
}

Json schema() {
  Json cc = {
      {"type", "object"},
      {"required", {"models"}},
      {"properties",
       {{"models",
         {{"type", "array"},
          {"minItems", 1},
          {"items", {{"type", "object"}, {"x-plugin", "contact"}}},
          {"description",
           "contact plug-ins to compare {plugin, params}; one plug-in may appear with different "
           "params"}}},
        {"labels",
         {{"type", "array"},
          {"items", {{"type", "string"}}},
          {"default", Json::array()},
          {"description",
           "a name per model for tables and figures; empty: the plug-in name, with the params "
           "that tell equal plug-ins apart"}}},
        {"creep_curves", creepSectionSchema()},
        {"frf", frfSectionSchema()},
        {"evolution", evolutionSectionSchema()}}}};
  Json s = experimentSchema({{"wear", wearSectionSchema()}, {"compare_contact", cc}});
  // Every model brings its own contact section; a single one would be ignored.
  s["properties"].erase("contact");
  s["properties"]["excitations"]["description"] =
      "excitations of the evolution runs (compare_contact.evolution); the FRF makes its own "
      "harmonic excitation";
  return s;
}

/** The configuration of the evolution of model k: the shared sections of the
experiment with the model's contact section. **/
Json evolutionConfig(const Json& config, std::size_t k, const std::string& label) {
  Json e = config;
  e.erase("compare_contact");
  e.erase("provenance");
  e["type"] = "evolution";
  e["title"] = config.value("title", std::string("compare_contact")) + ": evolution with " + label;
  e["description"] = "The evolution of one model of a compare_contact run (its parent folder).";
  e["contact"] = config["compare_contact"]["models"][k];
  e["evolution"] = config["compare_contact"]["evolution"];
  e["evolution"].erase("enabled");
  return e;
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  const Json& cc = config["compare_contact"];
  const Json& models = cc["models"];
  const Json& labels = cc["labels"];
  if (!labels.empty()) {
    if (labels.size() != models.size())
      diag.add("/compare_contact/labels", "gives " + std::to_string(labels.size()) + " names for " +
                                              std::to_string(models.size()) +
                                              " models; give one per model, or none");
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const std::string l = labels[i];
      if (l.empty()) diag.add("/compare_contact/labels/" + std::to_string(i), "must not be empty");
      for (std::size_t j = 0; j < i; ++j)
        if (labels[j] == labels[i])
          diag.add("/compare_contact/labels/" + std::to_string(i),
                   "'" + l + "' is the name of model " + std::to_string(j) + " already");
    }
  }
  const Json& cr = cc["creep_curves"];
  const Json& fr = cc["frf"];
  const Json& ev = cc["evolution"];
  if (!cr["enabled"].get<bool>() && !fr["enabled"].get<bool>() && !ev["enabled"].get<bool>())
    diag.add("/compare_contact",
             "nothing to compare: creep_curves, frf and evolution are all disabled");
  if (cr["enabled"].get<bool>()) {
    const bool k = cr.contains("curvatures_1_per_m"), s = cr.contains("semi_axes_m");
    if (k && s)
      diag.add("/compare_contact/creep_curves/semi_axes_m",
               "give curvatures_1_per_m or semi_axes_m, not both");
    if ((k || s) && !cr.contains("normal_force_N"))
      diag.add("/compare_contact/creep_curves",
               std::string("missing normal_force_N (N, > 0): needed with ") +
                   (k ? "curvatures_1_per_m" : "semi_axes_m"));
    if ((k || s) && cr.contains("vertical_load_N"))
      diag.add("/compare_contact/creep_curves/vertical_load_N",
               "goes with the model's profiles; with curvatures or semi-axes give normal_force_N");
    if (!k && !s && cr.contains("normal_force_N"))
      diag.add("/compare_contact/creep_curves/normal_force_N",
               "goes with curvatures_1_per_m or semi_axes_m; with the model's profiles give "
               "vertical_load_N (or nothing: the static wheel load)");
    if (!k && !s && config["model"]["wheel_rail_geometry"]["type"] != "profiles")
      diag.add("/compare_contact/creep_curves",
               "the model's wheel_rail_geometry is not 'profiles': give curvatures_1_per_m or "
               "semi_axes_m, and normal_force_N");
    if (k) {
      const Json& c = cr["curvatures_1_per_m"];
      const double A = 0.5 * (c["wheel_rolling"].get<double>() + c["rail_rolling"].get<double>());
      const double B =
          0.5 * (c["wheel_transverse"].get<double>() + c["rail_transverse"].get<double>());
      if (!(A > 0.0) || !(B > 0.0))
        diag.add("/compare_contact/creep_curves/curvatures_1_per_m",
                 "Hertz theory needs relative curvatures > 0 in both directions, got "
                 "(wheel_rolling + rail_rolling)/2 = " +
                     formatNumber(A) + " 1/m and (wheel_transverse + rail_transverse)/2 = " +
                     formatNumber(B) + " 1/m");
    }
    if (cr.contains("combined")) {
      const Json& c = cr["combined"];
      if (c["longitudinal"].get<double>() == 0.0 && c["lateral"].get<double>() == 0.0 &&
          c["spin_1_per_m"].get<double>() == 0.0)
        diag.add("/compare_contact/creep_curves/combined",
                 "the combined path has zero length: give a non-zero longitudinal, lateral or "
                 "spin_1_per_m (its end), or leave combined out for (xi*, eta*, 0)");
    }
  }
  if (fr["enabled"].get<bool>()) {
    const int M = fr["points_per_revolution"];
    if (fr["first_order"].get<int>() > fr["last_order"].get<int>())
      diag.add("/compare_contact/frf/first_order", "must not exceed last_order (" +
                                                       fr["last_order"].dump() + "), got " +
                                                       fr["first_order"].dump());
    if (2 * fr["last_order"].get<int>() >= M)
      diag.add("/compare_contact/frf/last_order",
               "must be below points_per_revolution / 2 (" + std::to_string(M / 2) + ")");
  }
  if (ev["enabled"].get<bool>()) {
    if (config["excitations"].empty())
      diag.add("/excitations",
               "the evolution runs (compare_contact.evolution.enabled) start from these; give an "
               "initial OOR or a track excitation, or disable the evolution");
    // The evolution's own checks, reported at this file's paths.
    Diagnostics e;
    evolutionExperiment().check(evolutionConfig(config, 0, "model 0"), e);
    for (const Diagnostic& d : e.items())
      if (d.where.rfind("/evolution", 0) == 0) diag.add("/compare_contact" + d.where, d.message);
  } else if (!config["excitations"].empty()) {
    diag.add("/excitations",
             "only the evolution runs use excitations (the FRF makes its own); enable "
             "compare_contact.evolution or leave excitations empty");
  }
}

/** Names of the models: given, or the plug-in name with the params in which it differs
from other entries of the same plug-in ("hertz_fastsim nx=10 ny=10"). **/
std::vector<std::string> modelLabels(const Json& cc) {
  const Json& models = cc["models"];
  std::vector<std::string> labels;
  if (!cc["labels"].empty()) {
    for (const Json& l : cc["labels"]) labels.push_back(l.get<std::string>());
    return labels;
  }
  for (std::size_t k = 0; k < models.size(); ++k) {
    const std::string name = models[k]["plugin"];
    std::vector<std::string> differing;
    for (const auto& [key, value] : models[k]["params"].items()) {
      bool differs = false;
      for (std::size_t j = 0; j < models.size(); ++j)
        if (j != k && models[j]["plugin"] == name &&
            models[j]["params"].value(key, Json()) != value)
          differs = true;
      if (differs)
        differing.push_back(key + "=" +
                            (value.is_string() ? value.get<std::string>() : value.dump()));
    }
    labels.push_back(differing.empty() ? name : name + " " + join(differing, " "));
  }
  // Entries alike in everything are numbered.
  for (std::size_t k = 0; k < labels.size(); ++k) {
    int same = 0, before = 0;
    for (std::size_t j = 0; j < labels.size(); ++j)
      if (models[j] == models[k]) {
        ++same;
        if (j < k) ++before;
      }
    if (same > 1) labels[k] += " #" + std::to_string(before + 1);
  }
  return labels;
}

/** A label as a file name and a column stem: letters, digits and '_' only. **/
std::string slugOf(const std::string& label) {
  std::string s;
  for (const char ch : label) {
    if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-')
      s += ch == '.' ? 'p' : ch;
    else if (ch == ' ' || ch == '_' || ch == '#')
      s += (s.empty() || s.back() == '_') ? "" : "_";
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s.empty() ? "model" : s;
}

/** Plug-in names hold underscores, which gnuplot's enhanced text reads as subscripts. **/
std::string escapeEnhanced(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    if (ch == '_' || ch == '^' || ch == '{' || ch == '}' || ch == '@' || ch == '&' || ch == '~')
      out += "\\";
    out += ch;
  }
  return out;
}

/** A number with `digits` significant digits, for figure titles. **/
std::string significant(double v, int digits = 4) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
std::string colourOf(std::size_t k) {
  return kColours[k % (sizeof kColours / sizeof kColours[0])];
}

// --- creep curves ---------------------------------------------------------------------

/** The contact case of the creep curves in the keys of `polywear contact`, for
contactInputOf. **/
Json creepContactCase(const Json& cr, const SimulationCase& c) {
  const Material& m = c.model.material;
  Json k = {{"material",
             {{"shear_modulus_Pa", m.shear_modulus_Pa},
              {"poisson_ratio", m.poisson_ratio},
              {"friction_coefficient", m.friction_coefficient}}},
            {"speed_m_s", c.speed_m_s()},
            {"creepage", {{"longitudinal", 0.0}, {"lateral", 0.0}, {"spin_1_per_m", 0.0}}}};
  if (cr.contains("curvatures_1_per_m")) {
    k["curvatures_1_per_m"] = cr["curvatures_1_per_m"];
    k["normal_force_N"] = cr["normal_force_N"];
  } else if (cr.contains("semi_axes_m")) {
    k["semi_axes_m"] = cr["semi_axes_m"];
    k["normal_force_N"] = cr["normal_force_N"];
  } else {
    k["profiles"] = c.model.geometry_config["profiles"];
    k["vertical_load_N"] = cr.contains("vertical_load_N")
                               ? cr["vertical_load_N"].get<double>()
                               : c.model.suspension.preload_N +
                                     0.5 * c.model.wheelset.mass_kg * c.model.gravity_m_per_s2;
    k["lateral_shift_m"] = cr["lateral_shift_m"];
    k["wheel"] = cr["wheel"];
  }
  return k;
}

struct CreepResults {
  ContactInput input;
  creep::LinearReference reference;
  Creepage scale, combined_end;
  std::vector<std::string> curve_names = {"longitudinal", "lateral", "spin", "combined"};
  /** [model][curve] **/
  std::vector<std::vector<std::vector<creep::CreepPoint>>> curves;
  std::vector<creep::InitialSlopes> slopes;
  /** [model][curve]: |F|/μN at the end of the curve and at saturation_factor. **/
  std::vector<std::vector<double>> end_level, full_slip_level;
  std::vector<double> spin_peak, spin_peak_at;  ///< largest |Fy|/μN under pure spin, and where
  std::vector<double> solve_time_s;
  Json geometry;
};

CreepResults calcCreep(RunContext& ctx, const SimulationCase& c,
                       const std::vector<std::string>& labels) {
  const Json& cr = ctx.config["compare_contact"]["creep_curves"];
  const Json& models = ctx.config["compare_contact"]["models"];
  CreepResults r;
  geometry::WheelRailContact where;
  const Json contact_case = creepContactCase(cr, c);
  r.input = contactInputOf(contact_case, &where);
  if (contact_case.contains("profiles"))
    r.geometry = {{"wheel", cr["wheel"]},
                  {"lateral_shift_m", cr["lateral_shift_m"]},
                  {"vertical_load_N", contact_case["vertical_load_N"]},
                  {"rolling_radius_m", where.rolling_radius_m},
                  {"contact_angle_deg", where.contact_angle_rad * 180.0 / kPi},
                  {"contact_lateral_position_m", where.y_rail_m},
                  {"two_point", where.two_point}};
  try {
    r.reference = creep::calcLinearReference(r.input);
  } catch (const std::invalid_argument& e) {
    throw InputError("", {{"/compare_contact/creep_curves",
                           std::string("Hertz theory refuses the contact: ") + e.what()}});
  }
  r.scale = r.reference.saturationScale();
  const double range = cr["range_factor"], full = cr["saturation_factor"];
  if (cr.contains("combined")) {
    const Json& e = cr["combined"];
    r.combined_end = {e["longitudinal"].get<double>(), e["lateral"].get<double>(),
                      e["spin_1_per_m"].get<double>()};
  } else {
    r.combined_end = {range * r.scale.longitudinal / std::sqrt(2.0),
                      range * r.scale.lateral / std::sqrt(2.0), 0.0};
  }
  const std::vector<Creepage> ends = {{range * r.scale.longitudinal, 0.0, 0.0},
                                      {0.0, range * r.scale.lateral, 0.0},
                                      {0.0, 0.0, range * r.scale.spin_1_per_m},
                                      r.combined_end};
  const int points = cr["points"];
  const double mu = r.input.material.friction_coefficient;
  ctx.progress.start("creep curves", static_cast<double>(models.size()));
  for (std::size_t k = 0; k < models.size(); ++k) {
    const ContactHandle model = ctx.plugins.createContact(models[k]);
    std::vector<std::vector<creep::CreepPoint>> curves;
    std::vector<double> end_level, full_level;
    for (std::size_t i = 0; i < ends.size(); ++i) {
      curves.push_back(creep::calcCreepCurve(model, r.input, ends[i], points));
      end_level.push_back(creep::resultantOverMuN(curves.back().back().out, mu));
      // Far into full slip: saturation_factor times the scale (the combined path
      // stretched by the same ratio).
      ContactInput at = r.input;
      const double f = full / range;
      at.creepage = {f * ends[i].longitudinal, f * ends[i].lateral, f * ends[i].spin_1_per_m};
      ContactOutput out;
      model.check(model->solve(at, out, nullptr), "solve");
      full_level.push_back(creep::resultantOverMuN(out, mu));
    }
    double peak = 0.0, peak_at = 0.0;
    for (const creep::CreepPoint& p : curves[2]) {
      const double v = std::abs(p.out.force_lateral_N) / (mu * p.out.normal_force_N);
      if (v > peak) {
        peak = v;
        peak_at = p.creepage.spin_1_per_m;
      }
    }
    r.curves.push_back(std::move(curves));
    r.end_level.push_back(end_level);
    r.full_slip_level.push_back(full_level);
    r.spin_peak.push_back(peak);
    r.spin_peak_at.push_back(peak_at);
    r.slopes.push_back(creep::calcInitialSlopes(model, r.input));
    // The cost where a patch has adhesion and slip: half way along the combined path.
    ContactInput half = r.input;
    half.creepage = {0.5 * r.combined_end.longitudinal, 0.5 * r.combined_end.lateral,
                     0.5 * r.combined_end.spin_1_per_m};
    r.solve_time_s.push_back(creep::calcSolveTime_s(model, half));
    ctx.progress.update(static_cast<double>(k + 1), labels[k]);
  }
  ctx.progress.finish();
  return r;
}

void writeCreep(RunContext& ctx, const CreepResults& r, const std::vector<std::string>& labels) {
  const double mu = r.input.material.friction_coefficient;
  std::vector<std::string> t_label, t_curve;
  std::vector<double> t_s, t_xi, t_eta, t_phi, t_fx, t_fy, t_mz, t_fxn, t_fyn, t_fn, t_slip, t_pow;
  for (std::size_t k = 0; k < r.curves.size(); ++k)
    for (std::size_t i = 0; i < r.curves[k].size(); ++i)
      for (const creep::CreepPoint& p : r.curves[k][i]) {
        const double muN = mu * p.out.normal_force_N;
        t_label.push_back(labels[k]);
        t_curve.push_back(r.curve_names[i]);
        t_s.push_back(p.s);
        t_xi.push_back(p.creepage.longitudinal);
        t_eta.push_back(p.creepage.lateral);
        t_phi.push_back(p.creepage.spin_1_per_m);
        t_fx.push_back(p.out.force_longitudinal_N);
        t_fy.push_back(p.out.force_lateral_N);
        t_mz.push_back(p.out.spin_moment_Nm);
        t_fxn.push_back(p.out.force_longitudinal_N / muN);
        t_fyn.push_back(p.out.force_lateral_N / muN);
        t_fn.push_back(creep::resultantOverMuN(p.out, mu));
        t_slip.push_back(p.out.slip_area_fraction);
        t_pow.push_back(p.out.frictional_power_W);
      }
  CsvTable curves;
  curves.addText("model", t_label)
      .addText("curve", t_curve)
      .add("path_position", t_s)
      .add("creepage_longitudinal", t_xi)
      .add("creepage_lateral", t_eta)
      .add("creepage_spin_1_per_m", t_phi)
      .add("force_longitudinal_N", t_fx)
      .add("force_lateral_N", t_fy)
      .add("spin_moment_Nm", t_mz)
      .add("force_longitudinal_over_muN", t_fxn)
      .add("force_lateral_over_muN", t_fyn)
      .add("resultant_over_muN", t_fn)
      .add("slip_area_fraction", t_slip)
      .add("frictional_power_W", t_pow);
  ctx.results.writeCsv("creep_curves.csv", curves);

  // One row per model: slopes against Kalker, saturation, cost.
  std::vector<double> cols[20];
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const creep::InitialSlopes& s = r.slopes[k];
    const mechanics::KalkerCoefficients& kc = s.reference.kalker;
    const double v[20] = {s.c11,
                          kc.c11,
                          s.c11 / kc.c11,
                          s.c22,
                          kc.c22,
                          s.c22 / kc.c22,
                          s.c23_lateral_force,
                          kc.c23,
                          s.c23_lateral_force / kc.c23,
                          s.c23_spin_moment,
                          s.c23_spin_moment / kc.c23,
                          s.c33,
                          kc.c33,
                          s.c33 / kc.c33,
                          r.end_level[k][0],
                          r.full_slip_level[k][0],
                          r.full_slip_level[k][1],
                          r.full_slip_level[k][3],
                          r.spin_peak[k],
                          r.solve_time_s[k] * 1e6};
    for (int j = 0; j < 20; ++j) cols[j].push_back(v[j]);
  }
  const char* names[20] = {"c11_model",
                           "c11_kalker",
                           "c11_ratio",
                           "c22_model",
                           "c22_kalker",
                           "c22_ratio",
                           "c23_lateral_force_model",
                           "c23_kalker",
                           "c23_lateral_force_ratio",
                           "c23_spin_moment_model",
                           "c23_spin_moment_ratio",
                           "c33_model",
                           "c33_kalker",
                           "c33_ratio",
                           "longitudinal_end_of_curve_over_muN",
                           "longitudinal_full_slip_over_muN",
                           "lateral_full_slip_over_muN",
                           "combined_full_slip_over_muN",
                           "spin_peak_lateral_force_over_muN",
                           "solve_time_us"};
  CsvTable table;
  table.addText("model", labels);
  for (int j = 0; j < 20; ++j) table.add(names[j], cols[j]);
  ctx.results.writeCsv("creep_table.csv", table);

  // Figure: one panel per curve, every model overlaid. Forces are drawn opposing the
  // creepage (Kalker's sign convention makes them negative), so the curves rise.
  {
    Figure fig("creep_curves", 1500, 900);
    std::vector<std::string> files;
    for (std::size_t k = 0; k < labels.size(); ++k) {
      CsvTable t;
      for (std::size_t i = 0; i < r.curves[k].size(); ++i) {
        std::vector<double> x, fx, fy, mz, fn;
        for (const creep::CreepPoint& p : r.curves[k][i]) {
          const double muN = mu * p.out.normal_force_N;
          x.push_back(i == 0   ? p.creepage.longitudinal * 1e3
                      : i == 1 ? p.creepage.lateral * 1e3
                      : i == 2 ? p.creepage.spin_1_per_m
                               : p.s);
          fx.push_back(-p.out.force_longitudinal_N / muN);
          fy.push_back(-p.out.force_lateral_N / muN);
          mz.push_back(p.out.spin_moment_Nm);
          fn.push_back(creep::resultantOverMuN(p.out, mu));
        }
        const std::string n = r.curve_names[i];
        t.add(n + "_x", x)
            .add(n + "_minus_fx_over_muN", fx)
            .add(n + "_minus_fy_over_muN", fy)
            .add(n + "_mz_Nm", mz)
            .add(n + "_resultant_over_muN", fn);
      }
      files.push_back(fig.addData(slugOf(labels[k]), t));
    }
    // Columns per curve i: x at 5i+1, −Fx/μN 5i+2, −Fy/μN 5i+3, Mz 5i+4, |F|/μN 5i+5.
    auto plot = [&](int curve, int column, const std::string& transform) {
      std::string p = "plot ";
      for (std::size_t k = 0; k < files.size(); ++k) {
        if (k) p += ", ";
        const int x = 5 * curve + 1, y = 5 * curve + column;
        p += gnuplotQuote(files[k]) + " using " + std::to_string(x) + ":(" + transform + "$" +
             std::to_string(y) + ") with lines lw 2 lc rgb \"" + colourOf(k) + "\" title " +
             gnuplotQuote(escapeEnhanced(labels[k]));
      }
      return p + "\n";
    };
    fig.setScript(
        "set multiplot layout 2,3 title " +
        gnuplotQuote("Creep curves at N = " + significant(r.reference.normal_force_N) +
                     " N, μ = " + significant(mu) + ", a = " + significant(r.reference.a_m * 1e3) +
                     " mm, b = " + significant(r.reference.b_m * 1e3) +
                     " mm (Kalker's sign convention: the forces oppose the creepage)") +
        "\nset key bottom right font \",9\"\nset grid\n"
        "set title \"longitudinal creepage alone\"\nset xlabel \"ξ [‰]\"\n"
        "set ylabel \"−Fx / μN\"\n" +
        plot(0, 2, "") +
        "set title \"lateral creepage alone\"\nset xlabel \"η [‰]\"\nset ylabel \"−Fy / μN\"\n" +
        plot(1, 3, "") +
        "set title \"lateral creepage alone: spin moment\"\nset xlabel \"η [‰]\"\n"
        "set ylabel \"Mz [N m]\"\n" +
        plot(1, 4, "") +
        "set title \"spin alone: lateral force\"\nset xlabel \"φ [1/m]\"\n"
        "set ylabel \"−Fy / μN\"\n" +
        plot(2, 3, "") +
        "set title \"spin alone: spin moment\"\nset xlabel \"φ [1/m]\"\nset ylabel \"−Mz [N "
        "m]\"\n" +
        plot(2, 4, "-") + "set title " +
        gnuplotQuote("combined path to ξ = " + significant(r.combined_end.longitudinal) +
                     ", η = " + significant(r.combined_end.lateral) +
                     ", φ = " + significant(r.combined_end.spin_1_per_m) + " 1/m") +
        "\nset xlabel \"position on the path s (creepage = s × end)\"\n"
        "set ylabel \"|F| / μN\"\n" +
        plot(3, 5, "") + "unset multiplot\n");
    fig.render(ctx.results);
  }
  // Bar chart: wall time of one solution per model.
  {
    Figure fig("solve_cost", 1000, 120 + 40 * static_cast<int>(labels.size()));
    CsvTable t;
    std::vector<double> idx, us;
    for (std::size_t k = 0; k < labels.size(); ++k) {
      idx.push_back(static_cast<double>(k));
      us.push_back(r.solve_time_s[k] * 1e6);
    }
    t.add("index", idx).add("solve_time_us", us);
    const std::string file = fig.addData("bars", t);
    std::string tics;
    for (std::size_t k = 0; k < labels.size(); ++k)
      tics += (k ? ", " : "") + gnuplotQuote(escapeEnhanced(labels[k])) + " " + std::to_string(k);
    std::string labels_cmd;
    double smallest = 1e300, largest = 0.0;
    for (std::size_t k = 0; k < labels.size(); ++k) {
      smallest = std::min(smallest, us[k]);
      largest = std::max(largest, us[k]);
      labels_cmd += "set label " + std::to_string(k + 1) + " " +
                    gnuplotQuote(formatNumber(std::round(us[k] * 100.0) / 100.0) + " µs") + " at " +
                    formatNumber(us[k]) + "," + std::to_string(k) + " offset 1,0\n";
    }
    // Bars from a power of ten below the fastest model on a logarithmic axis: the costs
    // span orders of magnitude.
    const std::string lo = formatNumber(std::pow(10.0, std::floor(std::log10(smallest))));
    const std::string hi = formatNumber(std::pow(10.0, std::ceil(std::log10(largest) + 0.3)));
    fig.setScript(
        "set title \"Wall time of one contact solution (median of 5 batches, no patch buffer)\"\n"
        "set ytics (" +
        tics + ")\nset yrange [-0.6:" + std::to_string(labels.size()) +
        "-0.4] reverse\nset xrange [" + lo + ":" + hi +
        "]\nset logscale x\nset xlabel \"µs per solve()\"\nset grid xtics noytics\n" + labels_cmd +
        "set style fill solid 0.7\nplot " + gnuplotQuote(file) + " using (sqrt(" + lo +
        "*$2)):1:(" + lo + "):2:($1-0.35):($1+0.35) with boxxyerror lc rgb \"#1f77b4\" notitle\n");
    fig.render(ctx.results);
  }
}

Json creepSummary(const CreepResults& r, std::size_t k) {
  const creep::InitialSlopes& s = r.slopes[k];
  const mechanics::KalkerCoefficients& kc = s.reference.kalker;
  auto slope = [](double model, double kalker) {
    return Json{
        {"model", number(model)}, {"kalker", number(kalker)}, {"ratio", number(model / kalker)}};
  };
  Json sat = Json::object();
  for (std::size_t i = 0; i < r.curve_names.size(); ++i)
    sat[r.curve_names[i]] = {{"end_of_curve_over_muN", number(r.end_level[k][i])},
                             {"full_slip_over_muN", number(r.full_slip_level[k][i])}};
  return {{"initial_slope",
           {{"C11", slope(s.c11, kc.c11)},
            {"C22", slope(s.c22, kc.c22)},
            {"C23_lateral_force", slope(s.c23_lateral_force, kc.c23)},
            {"C23_spin_moment", slope(s.c23_spin_moment, kc.c23)},
            {"C33", slope(s.c33, kc.c33)}}},
          {"saturation", sat},
          {"spin_peak_lateral_force_over_muN", number(r.spin_peak[k])},
          {"spin_peak_at_1_per_m", number(r.spin_peak_at[k])},
          {"solve_time_us", r.solve_time_s[k] * 1e6}};
}

// --- the wear FRF per model -------------------------------------------------------------

/** frf::calcMultiOrderFrf asks every model for the same requests (same seed and
settings), so the first model's call runs the probes of all models in one sweep (threads
and MPI ranks) and the other models are answered from it. **/
class AllModelProbes {
 public:
  AllModelProbes(std::vector<frf::Probe> probes, int jobs, Progress& progress)
      : probes_(std::move(probes)), jobs_(jobs), progress_(progress) {}

  frf::ProbeRunner runnerFor(std::size_t model) {
    return [this, model](const std::vector<frf::HarmonicExcitation>& requests, const frf::Probe&) {
      if (grids_.empty()) runAll(requests);
      if (!sameRequests(requests))
        throw RunError("compare_contact: the FRF requests differ between models");
      return grids_[model];
    };
  }
  double wallTime_s(std::size_t model) const { return wall_s_[model]; }
  double meanWear_m(std::size_t model) const { return mean_wear_[model]; }

 private:
  void runAll(const std::vector<frf::HarmonicExcitation>& requests) {
    requests_ = requests;
    const std::size_t K = probes_.size(), R = requests.size();
    std::atomic<std::size_t> finished{0};
    progress_.start("wear FRF per model", static_cast<double>(K * R));
    const std::vector<Json> results = runSweep(
        K * R, jobs_,
        [&](std::size_t i) {
          const auto t0 = std::chrono::steady_clock::now();
          const frf::ProbeGrids g = probes_[i / R](requests[i % R]);
          const double wall =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          return Json{{"excitation", g.excitation}, {"responses", g.responses}, {"wall_s", wall}};
        },
        [&](std::size_t) {
          const std::size_t n = ++finished;
          progress_.update(static_cast<double>(n), std::to_string(n) + "/" + std::to_string(K * R) +
                                                       " model runs on this process");
        });
    progress_.finish();
    grids_.assign(K, {});
    wall_s_.assign(K, 0.0);
    mean_wear_.assign(K, 0.0);
    for (std::size_t i = 0; i < results.size(); ++i) {
      const Json& j = results[i];
      frf::ProbeGrids g{j["excitation"].get<std::vector<double>>(),
                        j["responses"].get<std::vector<std::vector<double>>>()};
      double mean = 0.0;
      for (double v : g.responses[0]) mean += v;
      mean_wear_[i / R] +=
          mean / static_cast<double>(g.responses[0].size()) / static_cast<double>(R);
      wall_s_[i / R] += j["wall_s"].get<double>();
      grids_[i / R].push_back(std::move(g));
    }
  }
  bool sameRequests(const std::vector<frf::HarmonicExcitation>& r) const {
    if (r.size() != requests_.size()) return false;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (r[i].speed_m_s != requests_[i].speed_m_s || r[i].orders != requests_[i].orders ||
          r[i].amplitudes_m != requests_[i].amplitudes_m ||
          r[i].phases_rad != requests_[i].phases_rad)
        return false;
    return true;
  }

  std::vector<frf::Probe> probes_;
  int jobs_;
  Progress& progress_;
  std::vector<frf::HarmonicExcitation> requests_;
  std::vector<std::vector<frf::ProbeGrids>> grids_;
  std::vector<double> wall_s_, mean_wear_;
};

struct ModelFrf {
  std::vector<frf::FrfPoint> points;
  std::vector<double> frequency_Hz, amplitude, phase_deg, tendency;  ///< per order
  double growth_rate_1_per_s = 0.0;
  bool stable = true;
  std::optional<double> critical_speed_m_s;
  std::vector<double> boundaries_Hz;
  frf::SpeedReport report;
  double mean_wear_m = 0.0, wall_s = 0.0;
};

std::vector<ModelFrf> calcFrfs(RunContext& ctx, const std::vector<SimulationCase>& cases) {
  const Json& s = ctx.config["compare_contact"]["frf"];
  const SimulationCase& c0 = cases.front();
  const double C = c0.circumference_m(), V = c0.speed_m_s();
  const std::string channel = s["excitation"];
  const bool anti_phase = s["wheels"] == "anti_phase";
  const std::size_t K = cases.size();
  std::vector<frf::Probe> probes;
  for (std::size_t k = 0; k < K; ++k)
    probes.push_back([&, k](const frf::HarmonicExcitation& e) {
      SimulationCase ce = cases[k];
      ce.run.speed_m_s = e.speed_m_s;
      ProbeOptions o;
      o.settling_s = s["settling_s"];
      o.revolutions = s["revolutions"];
      o.points = s["points_per_revolution"].get<std::size_t>();
      o.quantities = {ProbeQuantity::Wear,
                      channel == "oor" ? ProbeQuantity::Oor : ProbeQuantity::RailVertical};
      const ProbeOutput out =
          runWheelsetProbe(ce, ctx.plugins, ctx.config["wear"],
                           harmonicExcitationSections(ctx.plugins, channel, e, C, anti_phase), o);
      // As wear_frf: in anti-phase the transfer is that of half the left-right difference.
      const double sign = anti_phase ? -1.0 : 1.0;
      return frf::ProbeGrids{wheelAverage(out, 1, sign), {wheelAverage(out, 0, sign)}};
    });
  AllModelProbes all(probes, ctx.options.jobs, ctx.progress);
  frf::MultiOrderSettings ms;
  ms.speed_m_s = V;
  ms.first_order = s["first_order"];
  ms.last_order = s["last_order"];
  ms.amplitude_m = s["order_amplitude_um"].get<double>() * 1e-6;
  ms.realisations = s["realisations"];
  ms.seed = c0.seed;
  ms.circumference_m = C;

  // The running state of each model (stability.h): its growth rate at the speed and its
  // linear critical speed, scanned to twice the speed; one sweep point per model.
  std::atomic<std::size_t> checked{0};
  ctx.progress.start("running state per model", static_cast<double>(K));
  const std::vector<Json> stability = runSweep(
      K, ctx.options.jobs,
      [&](std::size_t k) {
        const double g = calcRunningGrowthRate(cases[k], ctx.plugins, V);
        const std::optional<double> vc =
            calcCriticalSpeed(cases[k], ctx.plugins, 5.0 / 3.6, 2.0 * V);
        return Json{{"growth", g}, {"critical", vc ? Json(*vc) : Json(nullptr)}};
      },
      [&](std::size_t) {
        const std::size_t n = ++checked;
        ctx.progress.update(static_cast<double>(n), std::to_string(n) + "/" + std::to_string(K));
      });
  ctx.progress.finish();

  std::vector<ModelFrf> out(K);
  for (std::size_t k = 0; k < K; ++k) {
    ModelFrf& m = out[k];
    m.points = frf::calcMultiOrderFrf(ms, probes[k], all.runnerFor(k));
    m.growth_rate_1_per_s = stability[k]["growth"];
    if (!stability[k]["critical"].is_null())
      m.critical_speed_m_s = stability[k]["critical"].get<double>();
    // All points run at one speed: either all of them have a steady running state about
    // which to measure the transfer, or none (wear_frf leaves unstable points out).
    m.stable = m.growth_rate_1_per_s <= kUnstableGrowthRate_1_per_s;
    std::vector<frf::Complex> h;
    for (const frf::FrfPoint& p : m.points) {
      m.frequency_Hz.push_back(p.frequency_Hz);
      m.amplitude.push_back(frf::amplitudeOf(p.transfer[0]));
      m.phase_deg.push_back(frf::phaseDegOf(p.transfer[0]));
      h.push_back(p.transfer[0]);
    }
    if (m.stable) {
      m.tendency = frf::calcTendency(h);
      m.boundaries_Hz = frf::findBoundaryFrequencies(m.frequency_Hz, m.tendency);
      m.report =
          frf::calcSpeedReport(m.frequency_Hz, m.tendency, V, C, s["report_max_order"].get<int>());
    } else {
      m.tendency.assign(m.points.size(), std::numeric_limits<double>::quiet_NaN());
      m.report.speed_m_s = V;
    }
    m.mean_wear_m = all.meanWear_m(k);
    m.wall_s = all.wallTime_s(k);
  }
  return out;
}

Json rounded(const std::vector<double>& v, double per) {
  Json j = Json::array();
  for (double x : v) j.push_back(std::round(x * per) / per);
  return j;
}

/** "1, 3–11" **/
std::string orderRanges(const std::vector<int>& orders) {
  std::string s;
  for (std::size_t i = 0; i < orders.size();) {
    std::size_t j = i;
    while (j + 1 < orders.size() && orders[j + 1] == orders[j] + 1) ++j;
    if (!s.empty()) s += ", ";
    s += std::to_string(orders[i]);
    if (j > i) s += "–" + std::to_string(orders[j]);
    i = j + 1;
  }
  return s.empty() ? "none" : s;
}

std::string numberList(const std::vector<double>& v, double per) {
  std::vector<std::string> parts;
  for (double x : v) parts.push_back(formatNumber(std::round(x * per) / per));
  return parts.empty() ? "none" : join(parts, "; ");
}

Json frfSummary(const ModelFrf& m) {
  double peak = 0.0, at_dominant = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    peak = std::max(peak, m.amplitude[i]);
    if (m.report.dominant_order && m.points[i].order == *m.report.dominant_order)
      at_dominant = m.amplitude[i];
  }
  return {
      {"stable", m.stable},
      {"running_growth_rate_1_per_s", m.growth_rate_1_per_s},
      {"critical_speed_kmh",
       m.critical_speed_m_s ? Json(*m.critical_speed_m_s * 3.6) : Json(nullptr)},
      {"boundary_frequencies_Hz", rounded(m.boundaries_Hz, 100.0)},
      {"boundary_orders", rounded(m.report.boundary_orders, 100.0)},
      {"growing_orders", m.report.growing_orders},
      {"dominant_order", m.report.dominant_order ? Json(*m.report.dominant_order) : Json(nullptr)},
      {"max_amplitude", peak},
      {"amplitude_at_dominant_order", number(at_dominant)},
      {"mean_wear_depth_m", m.mean_wear_m},
      {"wall_time_s", m.wall_s}};
}

void writeFrf(RunContext& ctx, const std::vector<ModelFrf>& frfs,
              const std::vector<std::string>& labels) {
  std::vector<std::string> t_label;
  std::vector<double> t_order, t_f, t_amp, t_phase, t_et, t_re, t_im, t_stable;
  for (std::size_t k = 0; k < frfs.size(); ++k)
    for (std::size_t i = 0; i < frfs[k].points.size(); ++i) {
      const frf::FrfPoint& p = frfs[k].points[i];
      t_label.push_back(labels[k]);
      t_order.push_back(p.order);
      t_f.push_back(p.frequency_Hz);
      t_amp.push_back(frfs[k].amplitude[i]);
      t_phase.push_back(frfs[k].phase_deg[i]);
      t_et.push_back(frfs[k].tendency[i]);
      t_re.push_back(p.transfer[0].real());
      t_im.push_back(p.transfer[0].imag());
      t_stable.push_back(frfs[k].stable ? 1.0 : 0.0);
    }
  CsvTable t;
  t.addText("model", t_label)
      .add("order", t_order)
      .add("frequency_Hz", t_f)
      .add("amplitude", t_amp)
      .add("phase_deg", t_phase)
      .add("tendency", t_et)
      .add("transfer_real", t_re)
      .add("transfer_imag", t_im)
      .add("stable", t_stable);
  ctx.results.writeCsv("frf_per_model.csv", t);

  std::vector<std::string> b_f, b_o, g_o;
  std::vector<double> dom, peak, mean, growth, vcrit, wall, stable;
  for (const ModelFrf& m : frfs) {
    const Json j = frfSummary(m);
    b_f.push_back(numberList(m.boundaries_Hz, 100.0));
    b_o.push_back(numberList(m.report.boundary_orders, 100.0));
    g_o.push_back(orderRanges(m.report.growing_orders));
    dom.push_back(m.report.dominant_order ? *m.report.dominant_order
                                          : std::numeric_limits<double>::quiet_NaN());
    peak.push_back(j["max_amplitude"]);
    mean.push_back(m.mean_wear_m);
    growth.push_back(m.growth_rate_1_per_s);
    vcrit.push_back(m.critical_speed_m_s ? *m.critical_speed_m_s * 3.6
                                         : std::numeric_limits<double>::quiet_NaN());
    wall.push_back(m.wall_s);
    stable.push_back(m.stable ? 1.0 : 0.0);
  }
  CsvTable table;
  table.addText("model", labels)
      .addText("boundary_frequencies_Hz", b_f)
      .addText("boundary_orders", b_o)
      .addText("growing_orders", g_o)
      .add("dominant_order", dom)
      .add("max_amplitude", peak)
      .add("mean_wear_depth_m", mean)
      .add("running_growth_rate_1_per_s", growth)
      .add("critical_speed_kmh", vcrit)
      .add("stable", stable)
      .add("frf_wall_time_s", wall);
  ctx.results.writeCsv("frf_table.csv", table);

  if (frfs.front().points.size() < 2) return;
  std::vector<std::string> files;
  Figure tend("tendency_overlay", 1100, 650), frf_fig("frf_overlay", 1100, 800);
  for (std::size_t k = 0; k < frfs.size(); ++k) {
    CsvTable d;
    std::vector<double> order;
    for (const frf::FrfPoint& p : frfs[k].points) order.push_back(p.order);
    d.add("frequency_Hz", frfs[k].frequency_Hz)
        .add("order", order)
        .add("amplitude", frfs[k].amplitude)
        .add("phase_deg", frfs[k].phase_deg)
        .add("tendency", frfs[k].tendency);
    files.push_back(slugOf(labels[k]));
    tend.addData(files.back(), d);
    frf_fig.addData(files.back(), d);
  }
  auto dataFile = [&](const std::string& fig, std::size_t k) {
    return gnuplotQuote(fig + "_" + files[k] + ".dat");
  };
  std::string plot = "plot ", labels_cmd;
  int label = 1;
  for (std::size_t k = 0; k < frfs.size(); ++k) {
    if (k) plot += ", ";
    const ModelFrf& m = frfs[k];
    std::string title = labels[k];
    if (!m.stable)
      title += " (unstable running state: no tendency)";
    else if (m.report.dominant_order)
      title += ": dominant " + std::to_string(*m.report.dominant_order) + ", boundary " +
               numberList(m.boundaries_Hz, 10.0) + " Hz";
    plot += dataFile("tendency_overlay", k) +
            " using 1:5 with linespoints pt 7 ps 0.5 lw 1.5 lc rgb \"" + colourOf(k) + "\" title " +
            gnuplotQuote(escapeEnhanced(title));
    if (m.report.dominant_order)
      for (std::size_t i = 0; i < m.points.size(); ++i)
        if (m.points[i].order == *m.report.dominant_order)
          labels_cmd += "set label " + std::to_string(label++) + " \"" +
                        std::to_string(*m.report.dominant_order) + "\" at " +
                        formatNumber(m.frequency_Hz[i]) + "," + formatNumber(m.tendency[i]) +
                        " offset 0," + std::to_string(1 + static_cast<int>(k % 3)) +
                        " center font \",9\" tc rgb \"" + colourOf(k) + "\"\n";
  }
  const double V = frfs.front().report.speed_m_s;
  tend.setScript(labels_cmd + "set title " +
                 gnuplotQuote("Evolution tendency −cos(ϕ)|H| per contact model, each normalised, "
                              "at " +
                              formatNumber(std::round(V * 36.0) / 10.0) +
                              " km/h (labelled: dominant order)") +
                 "\nset xlabel \"frequency [Hz] (order n at n·V/C)\"\nset ylabel \"tendency (> 0: "
                 "grows)\"\n"
                 "set yrange [-1.15:1.25]\nset grid\nset key bottom right font \",9\"\n"
                 "set arrow from graph 0, first 0 to graph 1, first 0 nohead lt 0\n" +
                 plot + "\n");
  tend.render(ctx.results);

  std::string amp = "plot ", ph = "plot ";
  for (std::size_t k = 0; k < frfs.size(); ++k) {
    if (k) {
      amp += ", ";
      ph += ", ";
    }
    const std::string style = " with linespoints pt 7 ps 0.4 lw 1.5 lc rgb \"" + colourOf(k) +
                              "\" title " + gnuplotQuote(escapeEnhanced(labels[k]));
    amp += dataFile("frf_overlay", k) + " using 1:3" + style;
    ph += dataFile("frf_overlay", k) + " using 1:4" + style;
  }
  frf_fig.setScript(
      "set multiplot layout 2,1\nset key top left font \",9\"\nset grid\n"
      "set title \"Instantaneous-wear FRF per contact model\"\nset xlabel \"frequency [Hz]\"\n"
      "set ylabel \"|H| [m wear per passage / m excitation]\"\nset logscale y\n" +
      amp +
      "\nunset logscale y\nset title \"Phase of the wear against the excitation (growing where "
      "90 < |phase| <= 180)\"\n"
      "set ylabel \"phase [deg]\"\nset yrange [-180:180]\nset ytics 90\nset key bottom left\n" +
      ph + "\nunset multiplot\n");
  frf_fig.render(ctx.results);
}

// --- evolution per model ------------------------------------------------------------------

struct ModelEvolution {
  std::string folder;
  std::string status = "not run";
  std::string error;
  Json summary;
};

std::string timestampNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  ::localtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S%z", &tm);
  return buf;
}

/** The provenance of model k's evolution: the parent's, with the plug-in list of the
sections the evolution has. **/
Json evolutionProvenance(const Json& config, std::size_t k) {
  Json p = config["provenance"];
  Json plugins = Json::array();
  const std::string model_path = "/compare_contact/models/" + std::to_string(k);
  for (Json u : config["provenance"].value("plugins", Json::array())) {
    const std::string path = u.value("path", std::string());
    if (path == model_path) {
      u["path"] = "/contact";
      plugins.push_back(u);
    } else if (path.rfind("/compare_contact", 0) != 0) {
      plugins.push_back(u);
    }
  }
  p["plugins"] = plugins;
  p["part_of"] = "compare_contact (the parent folder), model " + std::to_string(k);
  return p;
}

std::vector<ModelEvolution> runEvolutions(RunContext& ctx, const std::vector<std::string>& labels) {
  const std::size_t K = labels.size();
  std::vector<ModelEvolution> out(K);
  std::vector<std::string> slugs;
  for (const std::string& l : labels) {
    std::string s = slugOf(l);
    while (std::find(slugs.begin(), slugs.end(), s) != slugs.end()) s += "_";
    slugs.push_back(s);
  }
  // Models in parallel, each evolution's segments with what is left of the jobs.
  const int jobs = std::max(1, ctx.options.jobs);
  const int per_model = std::max(1, jobs / static_cast<int>(std::min<std::size_t>(K, jobs)));
  std::atomic<std::size_t> finished{0};
  std::mutex mutex;
  ctx.progress.start("evolution per model", static_cast<double>(K));
  parallelFor(K, jobs, [&](std::size_t k) {
    ModelEvolution& e = out[k];
    e.folder = "evolution/" + slugs[k];
    Json config = evolutionConfig(ctx.config, k, labels[k]);
    config["provenance"] = evolutionProvenance(ctx.config, k);
    const ResultsDir sub(ctx.results, e.folder);
    sub.writeJson("resolved.json", config);
    RunOptions options = ctx.options;
    options.jobs = per_model;
    options.resume = false;
    options.quiet = true;
    Progress quiet(true);
    RunContext c{config, ctx.plugins, sub, options, quiet};
    RunStatus status{"running", "", timestampNow(), -1};
    writeRunStatus(sub, status);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      evolutionExperiment().run(c);
      status.status = "done";
    } catch (const RunError& err) {
      status.status = "failed";
      status.error = err.what();
    }
    status.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    writeRunStatus(sub, status);
    writeReportOrWarn(sub);
    e.status = status.status;
    e.error = status.error;
    std::error_code ec;
    if (std::filesystem::exists(sub.path("summary.json"), ec))
      e.summary = readJsonFile(sub.path("summary.json"));
    const std::lock_guard<std::mutex> guard(mutex);
    const std::size_t n = ++finished;
    ctx.progress.update(static_cast<double>(n), labels[k] + " " + e.status);
  });
  ctx.progress.finish();
  return out;
}

/** Levels of the left wheel after the last iteration, per model, and their change. **/
Json writeEvolution(RunContext& ctx, const std::vector<ModelEvolution>& evs,
                    const std::vector<std::string>& labels) {
  std::vector<double> orders;
  for (const ModelEvolution& e : evs)
    if (e.summary.contains("orders")) {
      orders = e.summary["orders"].get<std::vector<double>>();
      break;
    }
  std::vector<std::string> t_label;
  std::vector<double> t_order, t_initial, t_final, t_change, t_initial_r, t_final_r;
  Json per_model = Json::array();
  Figure fig("evolution_levels", 1100, 800);
  std::string script =
      "set multiplot layout 2,1\nset key outside right top font \",9\"\nset grid\n"
      "set xlabel \"order\"\nset ylabel \"roughness level [dB re 1 µm]\"\nset xtics 2\n";
  std::vector<std::string> files;
  for (std::size_t k = 0; k < evs.size(); ++k) {
    const ModelEvolution& e = evs[k];
    Json m = {{"label", labels[k]}, {"folder", e.folder}, {"status", e.status}};
    if (!e.error.empty()) m["error"] = e.error;
    const Json& s = e.summary;
    if (s.contains("left") && s["left"].contains("level_dB") && !s["left"]["level_dB"].empty()) {
      const std::vector<std::vector<double>> lev[2] = {
          s["left"]["level_dB"].get<std::vector<std::vector<double>>>(),
          s["right"]["level_dB"].get<std::vector<std::vector<double>>>()};
      const std::vector<double>& first = lev[0].front();
      const std::vector<double>& last = lev[0].back();
      std::vector<double> change;
      std::vector<int> growing;
      int largest = 0, fastest = 0;
      for (std::size_t i = 0; i < last.size() && i < orders.size(); ++i) {
        change.push_back(last[i] - first[i]);
        if (change.back() > 0.0) growing.push_back(static_cast<int>(orders[i]));
        if (largest == 0 || last[i] > last[static_cast<std::size_t>(largest - 1)])
          largest = static_cast<int>(i + 1);
        if (fastest == 0 || change.back() > change[static_cast<std::size_t>(fastest - 1)])
          fastest = static_cast<int>(i + 1);
        t_label.push_back(labels[k]);
        t_order.push_back(orders[i]);
        t_initial.push_back(first[i]);
        t_final.push_back(last[i]);
        t_change.push_back(last[i] - first[i]);
        t_initial_r.push_back(lev[1].front()[i]);
        t_final_r.push_back(lev[1].back()[i]);
      }
      m["iterations_done"] = s.value("iterations_done", Json(nullptr));
      m["left_final_level_dB"] = last;
      m["left_level_change_dB"] = change;
      m["right_final_level_dB"] = lev[1].back();
      m["growing_orders"] = growing;
      m["largest_order_at_end"] =
          largest > 0 ? Json(orders[static_cast<std::size_t>(largest - 1)]) : Json(nullptr);
      m["fastest_growing_order"] =
          fastest > 0 ? Json(orders[static_cast<std::size_t>(fastest - 1)]) : Json(nullptr);
      CsvTable d;
      d.add("order",
            std::vector<double>(orders.begin(), orders.begin() + static_cast<long>(last.size())))
          .add("initial_level_dB", first)
          .add("final_level_dB", last)
          .add("change_dB", change);
      files.push_back(fig.addData(slugOf(labels[k]), d));
    } else {
      files.push_back("");
    }
    per_model.push_back(m);
  }
  CsvTable t;
  t.addText("model", t_label)
      .add("order", t_order)
      .add("left_initial_level_dB", t_initial)
      .add("left_final_level_dB", t_final)
      .add("left_change_dB", t_change)
      .add("right_initial_level_dB", t_initial_r)
      .add("right_final_level_dB", t_final_r);
  ctx.results.writeCsv("evolution_levels.csv", t);
  std::string levels = "plot ", changes = "plot ";
  bool first_plot = true, initial = false;
  for (std::size_t k = 0; k < files.size(); ++k) {
    if (files[k].empty()) continue;
    if (!first_plot) {
      levels += ", ";
      changes += ", ";
    }
    if (!initial) {
      levels += gnuplotQuote(files[k]) +
                " using 1:2 with lines lw 3 lc rgb \"#bbbbbb\" title \"initial\", ";
      initial = true;
    }
    first_plot = false;
    const std::string style = " with linespoints pt 7 ps 0.5 lw 1.5 lc rgb \"" + colourOf(k) +
                              "\" title " + gnuplotQuote(escapeEnhanced(labels[k]));
    levels += gnuplotQuote(files[k]) + " using 1:3" + style;
    changes += gnuplotQuote(files[k]) + " using 1:4" + style;
  }
  if (!first_plot) {
    int iterations = 0;
    for (const Json& m : per_model)
      if (m.contains("iterations_done") && m["iterations_done"].is_number())
        iterations = std::max(iterations, m["iterations_done"].get<int>());
    fig.setScript(script + "set title " +
                  gnuplotQuote("OOR level per order after iteration " + std::to_string(iterations) +
                               ", left wheel, per contact model") +
                  "\n" + levels +
                  "\nset title \"Change of the level over the run (> 0: the order grew)\"\n"
                  "set ylabel \"level change [dB]\"\nset arrow from graph 0, first 0 to graph 1, "
                  "first 0 nohead lt 0\n" +
                  changes + "\nunset multiplot\n");
    fig.render(ctx.results);
  }
  return {{"orders", orders}, {"models", per_model}};
}

// --- the run ------------------------------------------------------------------------------

void run(RunContext& ctx) {
  const Json& cc = ctx.config["compare_contact"];
  const Json& models = cc["models"];
  const std::vector<std::string> labels = modelLabels(cc);
  const std::size_t K = models.size();
  // One model (its contact table is the costly part), one contact section per case.
  std::vector<SimulationCase> cases;
  {
    Json config = ctx.config;
    config["contact"] = models[0];
    cases.push_back(simulationCaseFrom(config));
  }
  for (std::size_t k = 1; k < K; ++k) {
    cases.push_back(cases.front());
    cases.back().contact = models[k];
  }
  const double C = cases.front().circumference_m();

  Json summary = {{"type", "compare_contact"},
                  {"status", "running"},
                  {"labels", labels},
                  {"speed_kmh", ctx.config["speed_kmh"]},
                  {"circumference_m", C}};
  Json per_model = Json::array();
  for (std::size_t k = 0; k < K; ++k) {
    std::string version;
    for (const PluginInfo& p : ctx.plugins.plugins())
      if (p.kind == PluginKind::Contact && p.name == models[k]["plugin"]) version = p.version;
    per_model.push_back({{"label", labels[k]},
                         {"plugin", models[k]["plugin"]},
                         {"plugin_version", version},
                         {"params", models[k]["params"]}});
  }
  summary["models"] = per_model;
  std::vector<std::string> files;
  Json warnings = Json::array();
  auto writeSummary = [&] {
    summary["files"] = files;
    summary["warnings"] = warnings;
    ctx.results.writeJson("summary.json", summary);
  };
  writeSummary();

  if (cc["creep_curves"]["enabled"].get<bool>()) {
    const CreepResults r = calcCreep(ctx, cases.front(), labels);
    writeCreep(ctx, r, labels);
    const creep::LinearReference& ref = r.reference;
    Json contact = {{"normal_force_N", ref.normal_force_N},
                    {"semi_axes_m", {{"a", ref.a_m}, {"b", ref.b_m}}},
                    {"shear_modulus_Pa", ref.shear_modulus_Pa},
                    {"poisson_ratio", ref.poisson_ratio},
                    {"friction_coefficient", ref.friction_coefficient},
                    {"muN_N", ref.muN()},
                    {"speed_m_s", r.input.speed_m_s},
                    {"kalker",
                     {{"C11", ref.kalker.c11},
                      {"C22", ref.kalker.c22},
                      {"C23", ref.kalker.c23},
                      {"C33", ref.kalker.c33}}},
                    {"saturation_creepage",
                     {{"longitudinal", r.scale.longitudinal},
                      {"lateral", r.scale.lateral},
                      {"spin_1_per_m", r.scale.spin_1_per_m}}},
                    {"combined_path_end",
                     {{"longitudinal", r.combined_end.longitudinal},
                      {"lateral", r.combined_end.lateral},
                      {"spin_1_per_m", r.combined_end.spin_1_per_m}}},
                    {"range_factor", cc["creep_curves"]["range_factor"]},
                    {"saturation_factor", cc["creep_curves"]["saturation_factor"]}};
    if (!r.geometry.is_null()) contact["geometry"] = r.geometry;
    summary["creep_contact"] = contact;
    for (std::size_t k = 0; k < K; ++k) summary["models"][k]["creep"] = creepSummary(r, k);
    for (const char* f : {"creep_curves.csv", "creep_table.csv", "figures/creep_curves.png",
                          "figures/solve_cost.png"})
      files.push_back(f);
    writeSummary();
  }

  if (cc["frf"]["enabled"].get<bool>()) {
    const std::vector<ModelFrf> frfs = calcFrfs(ctx, cases);
    writeFrf(ctx, frfs, labels);
    const Json& s = cc["frf"];
    Json orders = Json::array(), freq = Json::array();
    for (const frf::FrfPoint& p : frfs.front().points) {
      orders.push_back(p.order);
      freq.push_back(p.frequency_Hz);
    }
    Json amp = Json::array(), phase = Json::array(), et = Json::array();
    for (std::size_t k = 0; k < K; ++k) {
      summary["models"][k]["frf"] = frfSummary(frfs[k]);
      if (!frfs[k].stable)
        warnings.push_back(labels[k] + ": the running state at " +
                           formatNumber(ctx.config["speed_kmh"].get<double>()) +
                           " km/h is unstable (growth rate " +
                           formatNumber(frfs[k].growth_rate_1_per_s) +
                           " 1/s): there is no steady state to measure the FRF about, and it has "
                           "no tendency");
      amp.push_back(frfs[k].amplitude);
      phase.push_back(frfs[k].phase_deg);
      Json t = Json::array();
      for (double v : frfs[k].tendency) t.push_back(number(v));
      et.push_back(t);
    }
    summary["frf"] = {
        {"excitation", s["excitation"]},
        {"wheels", s["wheels"]},
        {"order", orders},
        {"frequency_Hz", freq},
        {"amplitude_unit", "m of wear depth per passage per m of excitation (dimensionless)"},
        {"amplitude", amp},
        {"phase_deg", phase},
        {"tendency", et},
        {"stability_note",
         "growth rate of each model's running state linearised at speed_kmh on a perfect track; "
         "above 1e-3 1/s it is unstable and its FRF has no tendency"}};
    for (const char* f : {"frf_per_model.csv", "frf_table.csv", "figures/tendency_overlay.png",
                          "figures/frf_overlay.png"})
      files.push_back(f);
    writeSummary();
  }

  std::vector<std::string> failed;
  if (cc["evolution"]["enabled"].get<bool>()) {
    const std::vector<ModelEvolution> evs = runEvolutions(ctx, labels);
    summary["evolution"] = writeEvolution(ctx, evs, labels);
    for (std::size_t k = 0; k < K; ++k) {
      summary["models"][k]["evolution"] = summary["evolution"]["models"][k];
      if (evs[k].status != "done")
        failed.push_back(labels[k] + " (" + evs[k].folder + "): " + evs[k].error);
    }
    files.push_back("evolution_levels.csv");
    files.push_back("figures/evolution_levels.png");
  }
  if (!failed.empty()) {
    summary["status"] = "failed";
    for (const std::string& f : failed) warnings.push_back("evolution failed: " + f);
    writeSummary();
    throw RunError("the evolution failed with " + std::to_string(failed.size()) + " model(s): " +
                   join(failed, "; ") + ". Everything else is in " + ctx.results.root().string());
  }
  summary["status"] = "done";
  writeSummary();
}

}  // namespace

ExperimentType compareContactExperiment() {
  return {"compare_contact",
          "several contact models on one case: creep curves, the wear FRF and the growing orders "
          "per model, optionally a short evolution each",
          &schema, &check, &run};
}

}  // namespace polywear
