#include "workflows/simulation_case.h"

#include <cmath>

namespace polywear {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

Json simulationProperties() {
  Json model = model::vehicleModelSchema();
  model["x-file-or-object"] = true;
  model["default"] = "vehicles/reference_wheelset.json";
  model["description"] =
      "vehicle/track model: a file name (relative to the experiment or to models/) or the object";
  Json props = {
      {"model", model},
      {"speed_kmh",
       Json::parse(R"json({"type": "number", "exclusiveMinimum": 0, "maximum": 500, "default": 70,
                                    "unit": "km/h", "description": "running speed"})json")},
      {"contact",
       Json::parse(
           R"json({"type": "object", "x-plugin": "contact", "default": {"plugin": "hertz_fastsim"},
                                  "description": "contact model {plugin, params}"})json")},
      {"excitations", Json::parse(R"json({"type": "array", "default": [],
                                      "items": {"type": "object", "x-plugin": "excitation"},
                                      "description": "excitation plug-ins {plugin, params}; their effects add up"})json")},
      {"integrator", model::integratorSchema()},
      {"traction", Json::parse(R"json({"type": "object", "properties": {
          "mode": {"type": "string", "enum": ["none", "torque", "creepage"], "default": "none",
                   "description": "none; a constant axle torque; or the torque that holds a mean creepage"},
          "torque_Nm": {"type": "number", "default": 0, "unit": "N m", "description": "with mode torque; > 0 drives"},
          "creepage": {"type": "number", "minimum": -0.05, "maximum": 0.05, "default": 0,
                       "description": "with mode creepage: mean longitudinal creepage (Kalker's sign: < 0 under traction)"}}})json")},
      {"simulation", Json::parse(R"json({"type": "object", "properties": {
          "rail_sample_step_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.1, "default": 0.005, "unit": "m",
                                 "description": "grid step on which rail excitation is sampled and interpolated"},
          "track_start_m": {"type": "number", "default": 0, "unit": "m", "description": "track position at t = 0"},
          "allow_flight": {"type": "boolean", "default": false,
                           "description": "let a wheel lift off; otherwise contact loss stops the run (exit 3)"},
          "contact_shape_from_waviness": {"type": "boolean", "default": true,
                           "description": "the contact's longitudinal curvatures include the wheel's polar curvature with its OOR and the rail's own curvature -z''; false: the wheel's radius only and a straight rail (the radius-only treatment)"},
          "plugin_call_timeout_s": {"type": "number", "minimum": 0, "maximum": 86400, "default": 60, "unit": "s",
                                    "description": "a plug-in call or an integrator step running longer stops the run (exit 3, finished work kept); 0: no limit"}}})json")},
      {"seed", Json::parse(R"json({"type": "integer", "minimum": 0, "default": 1,
                               "description": "base seed of every random excitation"})json")}};
  return props;
}

Json experimentSchema(const Json& extra, bool with_simulation) {
  Json s = {{"type", "object"},
            {"required", {"type"}},
            {"properties",
             {{"type", {{"type", "string"}}},
              {"title", {{"type", "string"}, {"description", "free text"}}},
              {"description", {{"type", "string"}, {"description", "free text"}}}}}};
  if (with_simulation) {
    const Json shared = simulationProperties();
    for (const auto& [k, v] : shared.items()) s["properties"][k] = v;
  }
  for (const auto& [k, v] : extra.items()) s["properties"][k] = v;
  return s;
}

Json wearSectionSchema() {
  return {{"type", "object"},
          {"x-plugin", "wear"},
          {"default", {{"plugin", "kth"}}},
          {"description", "wear model {plugin, params}"}};
}

void checkSimulationSections(const Json& config, Diagnostics& diag) {
  if (config.contains("model")) model::checkVehicleModel(config["model"], "/model", diag);
  const Json& tr = config["traction"];
  if (tr["mode"] == "torque" && tr["torque_Nm"].get<double>() == 0.0)
    diag.add("/traction/torque_Nm", "mode 'torque' needs a non-zero torque_Nm");
}

double SimulationCase::circumference_m() const {
  return 2.0 * kPi * model.geometry->centredRollingRadius();
}

SimulationCase simulationCaseFrom(const Json& config) {
  SimulationCase c;
  c.model = model::buildVehicleModel(config["model"]);
  c.run.speed_m_s = config["speed_kmh"].get<double>() / 3.6;
  c.run.track_start_m = config["simulation"]["track_start_m"];
  c.run.allow_flight = config["simulation"]["allow_flight"];
  c.run.contact_shape_from_waviness = config["simulation"]["contact_shape_from_waviness"];
  const Json& tr = config["traction"];
  if (tr["mode"] == "torque") {
    c.run.traction.mode = model::TractionSettings::Mode::Torque;
    c.run.traction.torque_Nm = tr["torque_Nm"];
  } else if (tr["mode"] == "creepage") {
    c.run.traction.mode = model::TractionSettings::Mode::Creepage;
    c.run.traction.creepage = tr["creepage"];
  }
  c.integrator = model::integratorSettingsFrom(config["integrator"]);
  c.contact = config["contact"];
  c.excitations = config["excitations"];
  c.rail_sample_step_m = config["simulation"]["rail_sample_step_m"];
  c.seed = config["seed"];
  return c;
}

std::unique_ptr<model::WheelsetSystem> makeWheelsetSystem(const SimulationCase& c,
                                                          const PluginHost& host) {
  return std::make_unique<model::WheelsetSystem>(c.model, c.run, host.createContact(c.contact),
                                                 host.createContact(c.contact));
}

double trackNeededBehind_m(const SimulationCase& c) {
  const model::SuspensionParams& p = c.model.suspension;
  return p.frame_follows_track ? p.frame_wheelbase_m : 0.0;
}

ExcitationSetup excitationSetup(const SimulationCase& c, std::uint32_t iteration,
                                std::uint32_t segment, double x0, double x1) {
  ExcitationSetup s;
  s.seed = c.seed;
  s.iteration = iteration;
  s.segment = segment;
  s.nominal_wheel_radius_m = c.model.geometry->centredRollingRadius();
  s.rail_spacing_m = c.model.geometry->contactSpacing();
  s.speed_m_s = c.run.speed_m_s;
  s.track_start_m = x0 - trackNeededBehind_m(c);
  s.track_end_m = x1;
  return s;
}

}  // namespace polywear
