#include "workflows/simulation_case.h"

#include <cmath>

namespace polywear {

namespace {

constexpr double kPi = 3.14159265358979323846;

const ParameterTable<model::TractionSettings>& tractionParameters() {
  static const ParameterTable<model::TractionSettings> table = [] {
    using P = model::TractionSettings;
    ParameterTable<P> t;
    t.choice("mode", &P::mode,
             {{"none", P::Mode::None}, {"torque", P::Mode::Torque}, {"creepage", P::Mode::Creepage}})
        .def("none")
        .describe(
            "none; a constant axle torque; or the torque that holds a mean creepage");
    t.add("torque_Nm", &P::torque_Nm)
        .def(0)
        .unit("N m")
        .describe("with mode torque; > 0 drives");
    t.add("creepage", &P::creepage)
        .min(-0.05)
        .max(0.05)
        .def(0)
        .describe(
            "with mode creepage: mean longitudinal creepage (Kalker's sign: < 0 under traction)");
    return t;
  }();
  return table;
}

const ParameterTable<SimulationCase>& simulationSectionParameters() {
  static const ParameterTable<SimulationCase> table = [] {
    using P = SimulationCase;
    ParameterTable<P> t;
    t.add("rail_sample_step_m", &P::rail_sample_step_m)
        .above(0)
        .max(0.1)
        .def(0.005)
        .unit("m")
        .describe("grid step on which rail excitation is sampled and interpolated");
    t.add("track_start_m", [](P& c) -> double& { return c.run.track_start_m; })
        .def(0)
        .unit("m")
        .describe("track position at t = 0");
    t.add("allow_flight", [](P& c) -> bool& { return c.run.allow_flight; })
        .def(false)
        .describe("let a wheel lift off; otherwise contact loss stops the run (exit 3)");
    t.add("contact_shape_from_waviness",
          [](P& c) -> bool& { return c.run.contact_shape_from_waviness; })
        .def(true)
        .describe(
            "the contact's longitudinal curvatures include the wheel's polar curvature with its "
            "OOR and the rail's own curvature -z''; false: the wheel's radius only and a "
            "straight rail (the radius-only treatment)");
    t.add("plugin_call_timeout_s", &P::plugin_call_timeout_s)
        .min(0)
        .max(86400)
        .def(60)
        .unit("s")
        .describe(
            "a plug-in call or an integrator step running longer stops the run (exit 3, "
            "finished work kept); 0: no limit");
    return t;
  }();
  return table;
}

}  // namespace

const ParameterTable<SimulationCase>& simulationCaseParameters() {
  static const ParameterTable<SimulationCase> table = [] {
    using P = SimulationCase;
    ParameterTable<P> t;
    Json model = model::vehicleModelSchema();
    model["x-file-or-object"] = true;
    model["default"] = "vehicles/reference_wheelset.json";
    model["description"] =
        "vehicle/track model: a file name (relative to the experiment or to models/) or the "
        "object";
    t.other("model", model);
    t.convert<double>("speed_kmh", [](P& c) -> double& { return c.run.speed_m_s; },
                      [](double kmh) { return kmh / 3.6; })
        .above(0)
        .max(500)
        .def(70)
        .unit("km/h")
        .describe("running speed");
    t.other("contact", {{"type", "object"},
                        {"x-plugin", "contact"},
                        {"default", {{"plugin", "hertz_fastsim"}}},
                        {"description", "contact model {plugin, params}"}});
    t.other("excitations",
            {{"type", "array"},
             {"default", Json::array()},
             {"items", {{"type", "object"}, {"x-plugin", "excitation"}}},
             {"description", "excitation plug-ins {plugin, params}; their effects add up"}});
    t.section("integrator", &P::integrator, model::integratorParameters());
    t.section("traction", [](P& c) -> model::TractionSettings& { return c.run.traction; },
              tractionParameters());
    t.section("simulation", [](P& c) -> P& { return c; }, simulationSectionParameters());
    t.add("seed", &P::seed).min(0).def(1).describe("base seed of every random excitation");
    return t;
  }();
  return table;
}

Json simulationProperties() {
  return simulationCaseParameters().schema()["properties"];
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
  SimulationCase c = simulationCaseParameters().fill(config);
  c.model = model::buildVehicleModel(config["model"]);
  c.contact = config["contact"];
  c.excitations = config["excitations"];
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
