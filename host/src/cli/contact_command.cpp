#include "cli/contact_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/commands.h"
#include "core/paths.h"
#include "workflows/contact_case.h"

namespace polywear {
namespace fs = std::filesystem;

namespace {

std::string text(double v) {
  if (std::isnan(v)) return "n/a (not computed by this model)";
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void printWearText(const PluginInfo& info, const WearOutput& w) {
  std::cout << "wear, plug-in " << info.name << " " << info.version << "\n";
  const std::pair<const char*, double> rows[] = {{"depth_m", w.depth_m},
                                                 {"index_N_per_m2", w.index_N_per_m2},
                                                 {"mass_rate_kg_per_m", w.mass_rate_kg_per_m}};
  for (const auto& [name, value] : rows) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "  %-22s", name);
    std::cout << buf << text(value) << "\n";
  }
}

void printText(const fs::path& file, const PluginInfo& info, const ContactOutput& out) {
  std::cout << "contact case " << file.string() << ", plug-in " << info.name << " " << info.version
            << "\n";
  const std::pair<const char*, double> rows[] = {{"normal_force_N", out.normal_force_N},
                                                 {"penetration_m", out.penetration_m},
                                                 {"semi_axis_a_m", out.semi_axis_a_m},
                                                 {"semi_axis_b_m", out.semi_axis_b_m},
                                                 {"max_pressure_Pa", out.max_pressure_Pa},
                                                 {"force_longitudinal_N", out.force_longitudinal_N},
                                                 {"force_lateral_N", out.force_lateral_N},
                                                 {"spin_moment_Nm", out.spin_moment_Nm},
                                                 {"kalker_C11", out.c11},
                                                 {"kalker_C22", out.c22},
                                                 {"kalker_C23", out.c23},
                                                 {"slip_area_fraction", out.slip_area_fraction},
                                                 {"frictional_power_W", out.frictional_power_W}};
  for (const auto& [name, value] : rows) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "  %-22s", name);
    std::cout << buf << text(value) << "\n";
  }
}

}  // namespace

int runContactCommand(const PluginHost& plugins, const fs::path& file, bool json,
                      const std::optional<fs::path>& fields_dir) {
  const Json c = loadContactCase(file, plugins);
  const ContactCaseSolution s = solveContactCase(plugins, c, fields_dir.has_value());
  if (json) {
    std::cout << dumpJson(s.report);
  } else {
    printText(file, s.contact_info, s.output);
    if (s.where) {
      const geometry::WheelRailContact& where = *s.where;
      std::cout << "geometry: contact at " << text(where.y_rail_m * 1e3)
                << " mm from the track centre, rolling radius " << text(where.rolling_radius_m)
                << " m, contact angle "
                << text(where.contact_angle_rad * 180.0 / 3.14159265358979323846) << " deg"
                << (where.two_point ? ", two-point contact" : "") << "\n";
    }
    if (s.wear_info) printWearText(*s.wear_info, s.wear);
  }
  if (fields_dir) {
    const ContactFieldFiles files = writeContactFields(*fields_dir, s);
    std::cout << "fields: " << files.fields.string() << "\n";
    if (files.figure) std::cout << "figure: " << files.figure->string() << "\n";
  }
  return kExitOk;
}

void addContactCommand(CLI::App& app, GlobalOptions& global, std::vector<Command>& commands) {
  struct State {
    std::string file;
    bool json = false;
    std::string fields;
  };
  auto s = std::make_shared<State>();
  CLI::App* c =
      app.add_subcommand("contact", "solve one wheel-rail contact case with a contact plug-in");
  c->add_option("case", s->file, "contact case JSON file")->required()->type_name("CASE.json");
  c->add_flag("--json", s->json, "machine-readable output");
  c->add_option("--fields", s->fields, "write the patch fields (CSV) and their figure into DIR")
      ->type_name("DIR");
  c->footer(
      "Case keys (SI, unit in the name): contact {plugin, params}; material {shear_modulus_Pa, "
      "poisson_ratio,\n"
      "friction_coefficient}; speed_m_s; normal_force_N or penetration_m; curvatures_1_per_m "
      "{wheel_rolling,\n"
      "wheel_transverse, rail_rolling, rail_transverse} or semi_axes_m {a, b}; creepage "
      "{longitudinal,\n"
      "lateral, spin_1_per_m}; optionally wear {plugin, params}, evaluated on the solved "
      "contact.\nInstead of the shape and the load: profiles {wheel_profile, rail_profile, "
      "gauge_m, ...} with\n"
      "vertical_load_N, lateral_shift_m and wheel, solving geometry and contact together.\n"
      "Examples: models/contact/.");
  commands.push_back({c, [s, &global] {
                        const PluginHost host(pluginSearchPath(global.plugin_path));
                        for (const PluginRefusal& r : host.refusals())
                          std::cerr << "polywear: warning: refused " << r.file.string() << ": "
                                    << r.reason << "\n";
                        std::optional<fs::path> fields;
                        if (!s->fields.empty()) fields = fs::path(s->fields);
                        return runContactCommand(host, fs::path(s->file), s->json, fields);
                      }});
}

}  // namespace polywear
