#include "workflows/contact_case.h"

#include <cmath>
#include <vector>

#include "core/paths.h"
#include "core/schema.h"
#include "core/text.h"
#include "geometry/geometry_config.h"
#include "results/figure.h"
#include "results/results_dir.h"
#include "workflows/contact_input.h"
#include "workflows/wear_evaluator.h"

namespace polywear {
namespace fs = std::filesystem;

namespace {

/** Sections of which a case gives exactly one: how the normal problem is loaded and how
the shape of the contact is known. With `profiles` the contact geometry finds the contact
point at `lateral_shift_m` and the load is the wheel's `vertical_load_N`. **/
const std::vector<std::string> kNormalInputs = {"normal_force_N", "penetration_m",
                                                "vertical_load_N"};
const std::vector<std::string> kShapeInputs = {"curvatures_1_per_m", "semi_axes_m", "profiles"};

}  // namespace

Json contactCaseSchema() {
  Json schema = Json::parse(R"json({
    "type": "object",
    "required": ["contact", "speed_m_s", "creepage"],
    "properties": {
      "title": {"type": "string", "description": "free text"},
      "description": {"type": "string", "description": "free text"},
      "contact": {"type": "object", "x-plugin": "contact",
                  "description": "contact model: {\"plugin\": NAME, \"params\": {...}}"},
      "wear": {"type": "object", "x-plugin": "wear", "x-optional": true,
               "description": "optional wear model evaluated on the solved contact: {\"plugin\": NAME, \"params\": {...}}"},
      "material": {
        "type": "object",
        "properties": {
          "shear_modulus_Pa": {"type": "number", "exclusiveMinimum": 0, "default": 8.2e10, "unit": "Pa",
                               "description": "shear modulus G of wheel and rail (identical materials)"},
          "poisson_ratio": {"type": "number", "minimum": 0, "exclusiveMaximum": 0.5, "default": 0.28,
                            "description": "Poisson's ratio (dimensionless)"},
          "friction_coefficient": {"type": "number", "exclusiveMinimum": 0, "default": 0.3,
                                   "description": "coefficient of friction (dimensionless)"}
        }
      },
      "speed_m_s": {"type": "number", "exclusiveMinimum": 0, "unit": "m/s",
                    "description": "rolling speed the creepages refer to"},
      "normal_force_N": {"type": "number", "exclusiveMinimum": 0, "unit": "N",
                         "description": "normal force; give this or penetration_m"},
      "penetration_m": {"type": "number", "exclusiveMinimum": 0, "unit": "m",
                        "description": "normal approach of the bodies; give this or normal_force_N (needs curvatures)"},
      "creepage": {
        "type": "object",
        "description": "creepages of the wheel relative to the rail (Kalker's convention)",
        "properties": {
          "longitudinal": {"type": "number", "default": 0, "description": "xi (dimensionless)"},
          "lateral": {"type": "number", "default": 0, "description": "eta (dimensionless)"},
          "spin_1_per_m": {"type": "number", "default": 0, "unit": "1/m", "description": "phi"}
        }
      },
      "vertical_load_N": {"type": "number", "exclusiveMinimum": 0, "unit": "N",
                          "description": "vertical wheel load, with profiles: N = load / cos(contact angle)"},
      "lateral_shift_m": {"type": "number", "minimum": -0.05, "maximum": 0.05, "default": 0, "unit": "m",
                          "description": "with profiles: lateral shift of the wheelset, positive to the left"},
      "wheel": {"type": "string", "enum": ["left", "right"], "default": "left",
                "description": "with profiles: which wheel's contact is solved"}
    }
  })json");
  Json profiles = geometry::wheelsetGeometrySchema("the case's vertical_load_N");
  profiles["x-optional"] = true;
  profiles["description"] =
      "wheel and rail profiles on the track; the geometry gives the contact point and curvatures "
      "(with "
      "vertical_load_N and lateral_shift_m)";
  schema["properties"]["profiles"] = profiles;
  Json shape = contactShapeSchemas();
  shape["curvatures_1_per_m"]["description"] =
      "principal curvatures at the contact, convex positive, 0 = flat; give this or "
      "semi_axes_m";
  shape["semi_axes_m"]["description"] =
      "contact ellipse given directly; give this or curvatures_1_per_m (needs normal_force_N)";
  schema["properties"].update(shape);
  return schema;
}

namespace {

/** "normal_force_N in N, range (0, inf) N" for a key of the case schema. **/
std::string describeKey(const Json& schema, const std::string& key) {
  const Json& p = schema["properties"][key];
  std::string s = key;
  const std::string range = describeRange(p);
  if (!range.empty()) s += " in range " + range;
  return s;
}

/** Exactly one of `keys` must be present; reported at the second one given, or at the
case when none is. **/
void requireExactlyOne(const Json& c, const Json& schema, const std::vector<std::string>& keys,
                       Diagnostics& diag) {
  std::vector<std::string> given;
  for (const std::string& k : keys)
    if (c.contains(k)) given.push_back(k);
  if (given.size() == 1) return;
  if (given.empty()) {
    std::vector<std::string> options;
    for (const std::string& k : keys) options.push_back(describeKey(schema, k));
    diag.add("/", "missing " + join(keys, " or ") + ": give exactly one (" +
                      join(options, "; or ") + ")");
    return;
  }
  diag.add("/" + given[1],
           "give exactly one of " + join(keys, ", ") + ", got " + join(given, " and "));
}

/** What the schema cannot express: one normal input, one shape, a load the shape can
take, curvatures Hertz can use. **/
void checkContactCase(const Json& c, const Json& schema, Diagnostics& diag) {
  requireExactlyOne(c, schema, kNormalInputs, diag);
  requireExactlyOne(c, schema, kShapeInputs, diag);
  if (c.contains("profiles") != c.contains("vertical_load_N"))
    diag.add(c.contains("profiles") ? "/profiles" : "/vertical_load_N",
             "profiles and vertical_load_N go together: the geometry gives the contact, the load "
             "its force");
  if (c.contains("profiles")) geometry::checkWheelsetGeometry(c["profiles"], "/profiles", diag);
  if (c.contains("penetration_m") && c.contains("semi_axes_m"))
    diag.add("/penetration_m",
             "cannot be combined with semi_axes_m: the approach of a contact of given size depends "
             "on the "
             "load; give normal_force_N, or curvatures_1_per_m instead of semi_axes_m");
  if (c.contains("curvatures_1_per_m")) {
    const Json& k = c["curvatures_1_per_m"];
    const double A = 0.5 * (k["wheel_rolling"].get<double>() + k["rail_rolling"].get<double>());
    const double B =
        0.5 * (k["wheel_transverse"].get<double>() + k["rail_transverse"].get<double>());
    if (!(A > 0.0) || !(B > 0.0))
      diag.add(
          "/curvatures_1_per_m",
          "Hertz theory needs relative curvatures > 0 in both directions, got (wheel_rolling + "
          "rail_rolling)/2 = " +
              formatNumber(A) +
              " 1/m and (wheel_transverse + rail_transverse)/2 = " + formatNumber(B) + " 1/m");
  }
}

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json wearReportOf(const PluginInfo& info, const WearOutput& w) {
  return {{"plugin", info.name},
          {"plugin_version", info.version},
          {"depth_m", number(w.depth_m)},
          {"index", number(w.index_N_per_m2)},  // N/m², the name the contact-case contract uses
          {"index_N_per_m2", number(w.index_N_per_m2)},
          {"mass_rate_kg_per_m", number(w.mass_rate_kg_per_m)}};
}

Json reportOf(const Json& c, const PluginInfo& info, const ContactOutput& out) {
  Json r;
  r["case_title"] = c.value("title", "");
  r["plugin"] = info.name;
  r["plugin_version"] = info.version;
  r["semi_axes_m"] = {{"a", number(out.semi_axis_a_m)}, {"b", number(out.semi_axis_b_m)}};
  r["max_pressure_Pa"] = number(out.max_pressure_Pa);
  r["normal_force_N"] = number(out.normal_force_N);
  r["penetration_m"] = number(out.penetration_m);
  r["force_N"] = {{"longitudinal", number(out.force_longitudinal_N)},
                  {"lateral", number(out.force_lateral_N)}};
  r["spin_moment_Nm"] = number(out.spin_moment_Nm);
  r["kalker"] = {{"C11", number(out.c11)}, {"C22", number(out.c22)}, {"C23", number(out.c23)}};
  r["slip_area_fraction"] = number(out.slip_area_fraction);
  r["frictional_power_W"] = number(out.frictional_power_W);
  return r;
}

/** Patch fields as a tidy table, strip by strip, leading edge first. **/
CsvTable fieldTable(const std::vector<PatchElement>& e, std::size_t count) {
  std::vector<double> x, y, area, p, tx, ty, sx, sy, slip;
  for (std::size_t i = 0; i < count; ++i) {
    x.push_back(e[i].x_m);
    y.push_back(e[i].y_m);
    area.push_back(e[i].area_m2);
    p.push_back(e[i].pressure_Pa);
    tx.push_back(e[i].traction_x_Pa);
    ty.push_back(e[i].traction_y_Pa);
    sx.push_back(e[i].slip_velocity_x_m_s);
    sy.push_back(e[i].slip_velocity_y_m_s);
    slip.push_back(e[i].slipping);
  }
  CsvTable t;
  t.add("x_m", x).add("y_m", y).add("area_m2", area).add("pressure_Pa", p);
  t.add("traction_x_Pa", tx).add("traction_y_Pa", ty);
  t.add("slip_velocity_x_m_s", sx).add("slip_velocity_y_m_s", sy).add("slipping", slip);
  return t;
}

/** The table with each element's half length and half width, for drawing it as a box. **/
CsvTable figureTable(const std::vector<PatchElement>& e, const PatchBuffer& buf,
                     const ContactOutput& out) {
  CsvTable t = fieldTable(e, buf.count);
  std::vector<double> hx, hy;
  const double half_dy = out.semi_axis_b_m / buf.ny;
  for (std::size_t i = 0; i < buf.count; ++i) {
    hx.push_back(0.5 * e[i].area_m2 / (2.0 * half_dy));
    hy.push_back(half_dy);
  }
  t.add("half_dx_m", hx).add("half_dy_m", hy);
  return t;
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

}  // namespace

ContactFieldFiles writeContactFields(const fs::path& dir, const ContactCaseSolution& s) {
  const PluginInfo& info = s.contact_info;
  const std::vector<PatchElement>& elements = s.elements;
  const PatchBuffer& buf = s.patch;
  const ContactOutput& out = s.output;
  if (!out.has_patch)
    throw RunError("plug-in '" + info.name + "' returned no patch fields (no contact?)");
  // A folder of contact fields is written again by the next case: keep what is there.
  ResultsDir results(dir, ResultsDir::Earlier::Continue);
  results.writeCsv("patch_fields.csv", fieldTable(elements, buf.count));
  results.writeJson("contact.json", s.report);
  Figure fig("patch_fields", 1500, 560);
  const std::string data = fig.addData("grid", figureTable(elements, buf, out));
  const std::string q = gnuplotQuote(data);
  const std::string box = "($1*1e3):($2*1e3):($10*1e3):($11*1e3)";
  fig.setScript(
      "set multiplot layout 1,3 title " +
      gnuplotQuote("Patch fields, " + escapeEnhanced(info.name) +
                   " (rolling towards +x, leading edge at x = +a)") +
      "\nset size ratio -1\nset style fill solid noborder\n"
      "set xlabel \"x, rolling direction [mm]\"\nset ylabel \"y, lateral [mm]\"\n"
      "set palette rgb 33,13,10\n"
      "set title \"pressure [MPa]\"\n"
      "plot " +
      q + " using " + box +
      ":($4*1e-6) with boxxyerror lc palette\n"
      "set title \"tangential traction |t| [MPa]\"\n"
      "plot " +
      q + " using " + box +
      ":(sqrt($5**2 + $6**2)*1e-6) with boxxyerror lc palette\n"
      "set title \"adhesion (blue) and slip (red)\"\n"
      "set palette defined (0 \"#3465a4\", 1 \"#cc3311\")\nset cbrange [0:1]\nunset colorbox\n"
      "plot " +
      q + " using " + box +
      ":9 with boxxyerror lc palette\n"
      "unset multiplot\n");
  ContactFieldFiles files;
  files.fields = results.path("patch_fields.csv");
  if (fig.render(results)) files.figure = results.figuresDir() / "patch_fields.png";
  return files;
}

Json loadContactCase(const fs::path& file, const PluginHost& plugins) {
  Json c = readJsonFile(file);
  if (!c.is_object())
    throw InputError("", {{file.string(), "a contact case must hold a JSON object"}});
  SchemaContext ctx;
  std::error_code ec;
  ctx.search_dirs.push_back(fs::weakly_canonical(file, ec).parent_path());
  ctx.search_dirs.push_back(modelsDir());
  ctx.plugin_section = [&plugins](const std::string& kind, Json& section, const std::string& path,
                                  Diagnostics& diag, const SchemaContext& sc) {
    plugins.validateSection(pluginKindFromName(kind), section, path, diag, sc);
  };
  const Json schema = contactCaseSchema();
  Diagnostics diag;
  validateSchema(schema, c, "", diag, ctx);
  if (diag.empty()) checkContactCase(c, schema, diag);
  diag.throwIfAny("invalid contact case " + file.string() + ":");
  return c;
}

ContactCaseSolution solveContactCase(const PluginHost& plugins, const Json& c, bool want_fields) {
  ContactCaseSolution s;
  ContactHandle model = plugins.createContact(c["contact"]);
  s.contact_info = model.info();
  WearHandle wear;
  if (c.contains("wear")) wear = plugins.createWear(c["wear"]);
  const std::size_t capacity = model->patchCapacity();
  if (want_fields && capacity == 0)
    throw InputError("",
                     {{"--fields", "plug-in '" + model.info().name +
                                       "' has no patch solution; choose a model with patch fields "
                                       "(hertz_fastsim)"}});
  const bool with_patch = capacity > 0 && (want_fields || (wear && wear->wantsPatch()));
  s.elements.resize(with_patch ? capacity : 0);
  s.patch = PatchBuffer{s.elements.data(), s.elements.size(), 0, 0, 0};
  geometry::WheelRailContact where;
  s.input = contactInputOf(c, &where);
  model.check(model->solve(s.input, s.output, with_patch ? &s.patch : nullptr), "solve");
  s.report = reportOf(c, model.info(), s.output);
  if (c.contains("profiles")) {
    s.where = where;
    s.report["geometry"] = {
        {"wheel", c["wheel"]},
        {"lateral_shift_m", c["lateral_shift_m"]},
        {"contact_lateral_position_m", where.y_rail_m},
        {"contact_lateral_position_on_wheel_m", where.y_wheel_m},
        {"rolling_radius_m", where.rolling_radius_m},
        {"contact_angle_deg", where.contact_angle_rad * 180.0 / 3.14159265358979323846},
        {"curvatures_1_per_m",
         {{"wheel_rolling", s.input.curvatures.wheel_rolling_1_per_m},
          {"wheel_transverse", s.input.curvatures.wheel_transverse_1_per_m},
          {"rail_transverse", s.input.curvatures.rail_transverse_1_per_m}}},
        {"two_point", where.two_point}};
  }
  if (wear) {
    s.wear_info = wear.info();
    WearInput win;
    win.contact = contactStateOf(s.input, s.output);
    win.patch = with_patch && s.output.has_patch && wear->wantsPatch() ? &s.patch : nullptr;
    wear.check(wear->evaluate(win, s.wear), "evaluate");
    s.report["wear"] = wearReportOf(wear.info(), s.wear);
  }
  return s;
}

}  // namespace polywear
