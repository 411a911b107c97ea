/** Experiment type `simulate`: one run of the wheelset at a speed over the configured
excitations, writing the time histories of the contact and body responses at every
integrator step, and figures of them. **/
#include <chrono>
#include <cmath>

#include "core/text.h"
#include "model/simulation.h"
#include "results/plots.h"
#include "workflows/experiment.h"
#include "workflows/registry.h"
#include "workflows/simulation_case.h"

namespace polywear {
namespace {

constexpr double kPi = 3.14159265358979323846;

Json schema() {
  return experimentSchema({{"simulate", Json::parse(R"json({"type": "object", "properties": {
      "duration_s": {"type": "number", "exclusiveMinimum": 0, "maximum": 3600, "default": 1.0, "unit": "s",
                     "description": "simulated time after settling"},
      "settling_distance_m": {"type": "number", "minimum": 0, "default": 0, "unit": "m",
                              "description": "distance run first and discarded (the run starts in static equilibrium)"},
      "initial_wheel_angle_deg": {"type": "number", "default": 0, "unit": "deg",
                                  "description": "material angle of the wheels at the contact at t = 0"}}})json")}});
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
}

/** Time histories, one column per quantity. **/
struct History {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  void add(std::size_t i, const std::string& name, double v) {
    if (columns.size() <= i) {
      columns.resize(i + 1);
      names.resize(i + 1);
      names[i] = name;
    }
    columns[i].push_back(v);
  }
  void append(const model::StepRecord& r, double t0) {
    std::size_t i = 0;
    add(i++, "time_s", r.time_s - t0);
    add(i++, "track_position_m", r.track_position_m);
    add(i++, "wheel_angle_deg", std::fmod(r.contact[0].wheel_angle_rad, 2 * kPi) * 180.0 / kPi);
    for (int side = 0; side < 2; ++side) {
      const std::string w = side == 0 ? "left_" : "right_";
      const model::ContactRecord& c = r.contact[side];
      add(i++, w + "normal_force_N", c.output.normal_force_N);
      add(i++, w + "longitudinal_force_N", c.output.force_longitudinal_N);
      add(i++, w + "lateral_force_N", c.output.force_lateral_N);
      add(i++, w + "spin_moment_Nm", c.output.spin_moment_Nm);
      add(i++, w + "creepage_longitudinal", c.input.creepage.longitudinal);
      add(i++, w + "creepage_lateral", c.input.creepage.lateral);
      add(i++, w + "creepage_spin_1_per_m", c.input.creepage.spin_1_per_m);
      add(i++, w + "semi_axis_a_m", c.output.semi_axis_a_m);
      add(i++, w + "semi_axis_b_m", c.output.semi_axis_b_m);
      add(i++, w + "max_pressure_Pa", c.output.max_pressure_Pa);
      add(i++, w + "penetration_m", c.output.penetration_m);
      add(i++, w + "oor_um", c.oor_m * 1e6);
      add(i++, w + "rail_vertical_um", c.rail_vertical_m * 1e6);
      add(i++, w + "rolling_radius_m", c.rolling_radius_m);
      add(i++, w + "contact_angle_rad", c.geometry.contact_angle_rad);
    }
    add(i++, "wheelset_vertical_m", r.wheelset_z_m);
    add(i++, "wheelset_lateral_m", r.wheelset_y_m);
    add(i++, "wheelset_longitudinal_m", r.wheelset_x_m);
    add(i++, "wheelset_roll_rad", r.wheelset_roll_rad);
    add(i++, "wheelset_yaw_rad", r.wheelset_yaw_rad);
    add(i++, "spin_rate_rad_per_s", r.spin_rate_rad_s);
    add(i++, "sleeper_vertical_m", r.sleeper_z_m);
    add(i++, "sleeper_lateral_m", r.sleeper_y_m);
    add(i++, "sleeper_roll_rad", r.sleeper_roll_rad);
  }
  CsvTable table() const {
    CsvTable t;
    for (std::size_t i = 0; i < names.size(); ++i) t.add(names[i], columns[i]);
    return t;
  }
};

Json stats(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  double mean = 0, lo = v[0], hi = v[0];
  for (double x : v) {
    mean += x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  mean /= static_cast<double>(v.size());
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean);
  return {{"mean", mean},
          {"std", std::sqrt(var / static_cast<double>(v.size()))},
          {"min", lo},
          {"max", hi}};
}

void writeResults(RunContext& ctx, const History& h, const Json& extra) {
  const CsvTable table = h.table();
  ctx.results.writeCsv("time_histories.csv", table);
  Json summary = {{"type", "simulate"}, {"samples", table.rows()}};
  for (const char* q :
       {"left_normal_force_N", "right_normal_force_N", "left_longitudinal_force_N",
        "right_longitudinal_force_N", "left_lateral_force_N", "right_lateral_force_N"})
    if (table.rows() > 0) summary["statistics"][q] = stats(table.column(q));
  for (const auto& [k, v] : extra.items()) summary[k] = v;
  ctx.results.writeJson("summary.json", summary);
  if (table.rows() < 2) return;
  renderLinePlots(ctx.results, "contact_forces", table,
                  {{"normal",
                    "Normal contact force",
                    "time_s",
                    "time [s]",
                    "N [N]",
                    {{"left_normal_force_N", "left"}, {"right_normal_force_N", "right"}},
                    ""},
                   {"creep",
                    "Creep forces",
                    "time_s",
                    "time [s]",
                    "force [N]",
                    {{"left_longitudinal_force_N", "left Fx"},
                     {"right_longitudinal_force_N", "right Fx"},
                     {"left_lateral_force_N", "left Fy"},
                     {"right_lateral_force_N", "right Fy"}},
                    ""}});
  renderLinePlots(
      ctx.results, "creepages", table,
      {{"long",
        "Longitudinal and lateral creepage",
        "time_s",
        "time [s]",
        "creepage [-]",
        {{"left_creepage_longitudinal", "left ξ"},
         {"right_creepage_longitudinal", "right ξ"},
         {"left_creepage_lateral", "left η"},
         {"right_creepage_lateral", "right η"}},
        ""},
       {"spin",
        "Spin creepage",
        "time_s",
        "time [s]",
        "φ [1/m]",
        {{"left_creepage_spin_1_per_m", "left"}, {"right_creepage_spin_1_per_m", "right"}},
        ""}});
  renderLinePlots(ctx.results, "contact_patch", table,
                  {{"axes",
                    "Contact semi-axes",
                    "time_s",
                    "time [s]",
                    "semi-axis [m]",
                    {{"left_semi_axis_a_m", "left a"},
                     {"left_semi_axis_b_m", "left b"},
                     {"right_semi_axis_a_m", "right a"},
                     {"right_semi_axis_b_m", "right b"}},
                    ""}});
  renderLinePlots(ctx.results, "body_motion", table,
                  {{"vertical",
                    "Vertical motion",
                    "time_s",
                    "time [s]",
                    "displacement [m]",
                    {{"wheelset_vertical_m", "wheelset"}, {"sleeper_vertical_m", "sleeper"}},
                    ""},
                   {"lateral",
                    "Wheelset lateral motion and roll",
                    "time_s",
                    "time [s]",
                    "",
                    {{"wheelset_lateral_m", "lateral [m]"}, {"wheelset_roll_rad", "roll [rad]"}},
                    ""},
                   {"excitation",
                    "Excitation at the contact",
                    "time_s",
                    "time [s]",
                    "[µm]",
                    {{"left_oor_um", "left OOR"},
                     {"right_oor_um", "right OOR"},
                     {"left_rail_vertical_um", "left rail"},
                     {"right_rail_vertical_um", "right rail"}},
                    ""}});
}

void run(RunContext& ctx) {
  const auto wall0 = std::chrono::steady_clock::now();
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const Json& sim = ctx.config["simulate"];
  const double duration = sim["duration_s"], settle = sim["settling_distance_m"];
  const double V = c.speed_m_s();
  const double t_settle = settle / V, t_end = t_settle + duration;

  auto system = makeWheelsetSystem(c, ctx.plugins);
  model::ExcitationSet excitations(ctx.plugins, c.excitations);
  const double x0 = c.run.track_start_m - 1.0, x1 = c.run.track_start_m + V * t_end + 1.0;
  const ExcitationSetup setup = excitationSetup(c, 0, 0, x0, x1);
  excitations.prepare(setup);
  system->setTrackInputs(excitations.sampleTrack(setup, c.rail_sample_step_m));
  const std::size_t oor_points = 4096;
  auto wheels = excitations.sampleWheels(oor_points);
  for (std::uint32_t side = 0; side < 2; ++side)
    system->setWheelOor(side, model::PeriodicGrid(wheels[side]));

  model::Simulation simulation(*system, c.integrator);
  simulation.initialize(
      system->initialState(0.0, sim["initial_wheel_angle_deg"].get<double>() * kPi / 180.0));
  History history;
  ctx.progress.start("simulate", t_end);
  Json extra = {{"duration_s", duration}, {"speed_m_s", V}, {"contact_loss", nullptr}};
  try {
    simulation.advanceTo(t_end, [&](const model::StepRecord& r, const SimTK::State&) {
      if (r.time_s >= t_settle) history.append(r, t_settle);
      ctx.progress.update(r.time_s, "t = " + formatNumber(std::round(r.time_s * 1e4) / 1e4) + " s");
    });
  } catch (const model::ContactLossError& e) {
    extra["contact_loss"] = {{"time_s", e.time_s},
                             {"track_position_m", e.track_position_m},
                             {"wheel", e.side == 0 ? "left" : "right"}};
    writeResults(ctx, history, extra);
    throw;
  } catch (const RunError&) {
    writeResults(ctx, history, extra);
    throw;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  extra["steps"] = simulation.stepsTaken();
  extra["force_evaluations"] = system->forceEvaluations();
  extra["wall_time_s"] = wall;
  extra["wall_s_per_simulated_s"] = wall / t_end;
  ctx.progress.finish();
  writeResults(ctx, history, extra);
}

}  // namespace

ExperimentType simulateExperiment() {
  return {"simulate",
          "one run at a speed over the excitations: time histories of contact and body responses",
          &schema, &check, &run};
}

}  // namespace polywear
