#include "cli/plugins_command.h"

#include <cmath>
#include <iostream>

#include "core/schema.h"

namespace polywear {

namespace {

Json parameterTable(const Json& schema) {
  Json params = Json::array();
  if (!schema.contains("properties")) return params;
  for (const auto& [name, p] : schema["properties"].items()) {
    Json row = {{"name", name}};
    row["type"] = p.contains("type") ? p["type"] : Json("any");
    row["default"] = p.contains("default") ? p["default"] : Json(nullptr);
    row["range"] = describeRange(p);
    row["unit"] = p.value("unit", "");
    row["description"] = p.value("description", "");
    if (p.contains("enum")) row["allowed"] = p["enum"];
    params.push_back(row);
  }
  return params;
}

Json defaultsOf(const PluginHost& host, const PluginInfo& info) {
  Json section = {{"plugin", info.name}, {"params", Json::object()}};
  Diagnostics diag;
  host.validateSection(info.kind, section, "/params", diag, SchemaContext{});
  diag.throwIfAny("default parameters of '" + info.name + "' do not pass its own schema:");
  return section;
}

}  // namespace

void smokeTestPlugin(const PluginHost& host, const PluginInfo& info) {
  const Json section = defaultsOf(host, info);
  switch (info.kind) {
    case PluginKind::Contact: {
      ContactHandle c = host.createContact(section);
      ContactInput in;
      in.speed_m_s = 20.0;
      in.normal_force_N = 1.0e5;
      in.curvatures.wheel_rolling_1_per_m = 1.0 / 0.46;
      in.curvatures.rail_transverse_1_per_m = 1.0 / 0.3;
      in.creepage.longitudinal = 1e-3;
      ContactOutput out;
      c.check(c->solve(in, out, nullptr), "solve");
      if (!std::isfinite(out.force_longitudinal_N) || !std::isfinite(out.normal_force_N))
        throw PluginError(c.info(), "solve", "returned a non-finite force");
      break;
    }
    case PluginKind::Wear: {
      WearHandle w = host.createWear(section);
      WearInput in;
      in.contact.normal_force_N = 1.0e5;
      in.contact.creepage.longitudinal = 1e-3;
      in.contact.semi_axis_a_m = 6e-3;
      in.contact.semi_axis_b_m = 5e-3;
      in.contact.c11 = 4.2;
      in.contact.c22 = 3.7;
      in.contact.c23 = 1.5;
      in.contact.force_longitudinal_N = -1.0e4;
      in.contact.max_pressure_Pa = 1.6e9;
      in.contact.speed_m_s = 20.0;
      WearOutput out;
      w.check(w->evaluate(in, out), "evaluate");
      if (!std::isfinite(out.depth_m))
        throw PluginError(w.info(), "evaluate", "returned a non-finite depth");
      break;
    }
    case PluginKind::Excitation: {
      ExcitationHandle e = host.createExcitation(section);
      ExcitationSetup setup;
      setup.seed = 1;
      setup.nominal_wheel_radius_m = 0.625;
      setup.rail_spacing_m = 1.5;
      setup.speed_m_s = 20.0;
      setup.track_end_m = 10.0;
      e.check(e->prepare(setup), "prepare");
      std::vector<double> a(16), b(16);
      e.check(e->sampleWheel(kLeft, a.size(), a.data()), "sampleWheel");
      e.check(e->sampleRail(kLeft, 0.0, 0.1, a.size(), a.data(), b.data()), "sampleRail");
      e.check(e->sampleSupport(0.0, 0.1, a.size(), a.data()), "sampleSupport");
      break;
    }
  }
}

int runPluginsCommand(const PluginHost& host, bool json, bool check) {
  int status = kExitOk;
  Json list = Json::array();
  for (const PluginInfo& p : host.plugins()) {
    Json row = {{"name", p.name},       {"kind", kindName(p.kind)},
                {"version", p.version}, {"file", p.file.string()},
                {"summary", p.summary}, {"parameters", parameterTable(p.schema)},
                {"schema", p.schema}};
    if (check) {
      try {
        smokeTestPlugin(host, p);
        row["check"] = "ok";
      } catch (const std::exception& e) {
        row["check"] = e.what();
        status = kExitRun;
      }
    }
    list.push_back(row);
  }
  Json refused = Json::array();
  for (const PluginRefusal& r : host.refusals())
    refused.push_back({{"file", r.file.string()}, {"reason", r.reason}});
  for (const PluginRefusal& r : host.refusals())
    std::cerr << "polywear: warning: refused " << r.file.string() << ": " << r.reason << "\n";

  if (json) {
    Json dirs = Json::array();
    for (const auto& d : host.searchDirs()) dirs.push_back(d.string());
    std::cout << dumpJson({{"plugins", list}, {"refused", refused}, {"search_path", dirs}});
    return status;
  }
  for (const PluginKind kind : {PluginKind::Contact, PluginKind::Wear, PluginKind::Excitation}) {
    std::cout << kindName(kind) << " plug-ins:\n";
    bool any = false;
    for (const Json& row : list) {
      if (row["kind"] != kindName(kind)) continue;
      any = true;
      std::cout << "  " << row["name"].get<std::string>() << " "
                << row["version"].get<std::string>() << "  " << row["summary"].get<std::string>()
                << "\n      " << row["file"].get<std::string>() << "\n";
      for (const Json& prm : row["parameters"]) {
        std::cout << "      - " << prm["name"].get<std::string>() << " ("
                  << (prm["type"].is_string() ? prm["type"].get<std::string>() : prm["type"].dump())
                  << ")";
        if (!prm["default"].is_null()) std::cout << " default " << prm["default"].dump();
        if (!prm["range"].get<std::string>().empty())
          std::cout << ", range " << prm["range"].get<std::string>();
        else if (!prm["unit"].get<std::string>().empty())
          std::cout << ", " << prm["unit"].get<std::string>();
        if (!prm["description"].get<std::string>().empty())
          std::cout << ": " << prm["description"].get<std::string>();
        std::cout << "\n";
      }
      if (row.contains("check"))
        std::cout << "      check: " << row["check"].get<std::string>() << "\n";
    }
    if (!any) std::cout << "  (none)\n";
  }
  return status;
}

}  // namespace polywear
