/** @file
The parts every simulation-based experiment shares: the schema of the sections
`model`, `speed_kmh`, `contact`, `excitations`, `integrator`, `traction` and
`simulation`, and the objects built from them. **/
#pragma once

#include <memory>

#include "core/json_io.h"
#include "core/parameters.h"
#include "model/excitation_set.h"
#include "model/simulation.h"
#include "model/vehicle_model.h"
#include "model/wheelset_system.h"
#include "plugins/plugin_host.h"

namespace polywear {

struct SimulationCase;

/** The declaration of the shared sections (core/parameters.h): speed_kmh, integrator,
traction, simulation and seed fill a SimulationCase; model, contact and excitations are
read by simulationCaseFrom. **/
const ParameterTable<SimulationCase>& simulationCaseParameters();

/** Top-level schema properties shared by simulation-based experiments. **/
Json simulationProperties();

/** A top-level experiment schema: the shared properties, plus `extra` properties. **/
Json experimentSchema(const Json& extra_properties, bool with_simulation = true);

/** The `wear` section of experiments that evaluate one wear model: {plugin, params},
KTH by default. **/
Json wearSectionSchema();

/** Cross-field checks of the shared sections. **/
void checkSimulationSections(const Json& config, Diagnostics& diag);

/** The shared sections of an experiment; the numbers are filled from
simulationCaseParameters(), which holds the defaults. **/
struct SimulationCase {
  model::VehicleModel model;
  model::RunSettings run;  ///< speed, simulation section, traction
  model::IntegratorSettings integrator;
  Json contact;      ///< resolved {plugin, params}
  Json excitations;  ///< resolved list of {plugin, params}
  double rail_sample_step_m{};
  /** The watchdog's limit; the experiment runner sets the watchdog from the resolved
  section before the type runs. **/
  double plugin_call_timeout_s{};
  std::uint64_t seed{};
  double speed_m_s() const { return run.speed_m_s; }
  double circumference_m() const;
};

SimulationCase simulationCaseFrom(const Json& config);

/** A system with one contact object per wheel made from the case's contact section. **/
std::unique_ptr<model::WheelsetSystem> makeWheelsetSystem(const SimulationCase& c,
                                                          const PluginHost& host);

/** How far behind the wheelset the dynamics reads the track: the suspension frame heads
along the chord to the bogie's other wheelset (VehicleModel frame_wheelbase_m). **/
double trackNeededBehind_m(const SimulationCase& c);

/** The setup handed to the excitations for one realisation covering [x0, x1], extended
backwards by trackNeededBehind_m(c). **/
ExcitationSetup excitationSetup(const SimulationCase& c, std::uint32_t iteration,
                                std::uint32_t segment, double x0_m, double x1_m);

}  // namespace polywear
