/** @file
The vehicle/track model file (models/vehicles/NAME.json): the wheelset, its primary
suspension, the co-running sleeper on ballast, optional rail pads, the wheel–rail
geometry and the material (METHOD §8). Values are SI with the unit in every key. **/
#pragma once

#include <memory>

#include "core/errors.h"
#include "core/json_io.h"
#include "core/parameters.h"
#include "geometry/contact_geometry.h"
#include "model/cone_geometry.h"
#include "polywear/values.h"

namespace polywear::model {

// Every member below is filled from the declaration of its section in vehicle_model.cpp
// (vehicleModelParameters()), which holds the keys, defaults, ranges and units: none is
// initialised to a value of its own.

struct WheelsetParams {
  double mass_kg{};
  double roll_inertia_kg_m2{};
  double yaw_inertia_kg_m2{};
  double spin_inertia_kg_m2{};
};

/** Linear spring-dampers in three axes at each axle end, tied to a frame that moves at
the running speed (the bogie frame), plus the vertical preload carried by each. **/
struct SuspensionParams {
  double lateral_half_spacing_m{};
  double preload_N{};
  double stiffness_longitudinal_N_per_m{};
  double stiffness_lateral_N_per_m{};
  double stiffness_vertical_N_per_m{};
  double damping_longitudinal_N_s_per_m{};
  double damping_lateral_N_s_per_m{};
  double damping_vertical_N_s_per_m{};
  /** The frame runs along the track's mean line (average of both rails' irregularity,
  with the cross level as roll) instead of a straight line, as a bogie guided by the
  track does at the wavelengths of track geometry. **/
  bool frame_follows_track{};
  /** With frame_follows_track: the frame heads along the chord of the mean line from the
  bogie's other wheelset, this far behind, to this one (a two-axle bogie frame cannot
  turn with alignment waves shorter than its wheelbase); 0: along the slope at this
  wheelset. **/
  double frame_wheelbase_m{};
};

/** The sleeper under the wheelset, running with it, on the ballast. **/
struct SleeperParams {
  double mass_kg{};
  double ballast_stiffness_vertical_N_per_m{};
  double ballast_damping_vertical_N_s_per_m{};
  bool lateral_dof{};
  double ballast_stiffness_lateral_N_per_m{};
  double ballast_damping_lateral_N_s_per_m{};
  bool roll_dof{};
  double roll_inertia_kg_m2{};
  double ballast_stiffness_roll_N_m_per_rad{};
  double ballast_damping_roll_N_m_s_per_rad{};
};

/** Rails as bodies on pads on the sleeper (off: rails rigid on the sleeper). **/
struct RailPadParams {
  bool enabled{};
  double rail_mass_kg{};  ///< co-running mass of one rail
  double stiffness_N_per_m{};
  double damping_N_s_per_m{};
};

struct VehicleModel {
  WheelsetParams wheelset;
  SuspensionParams suspension;
  SleeperParams sleeper;
  RailPadParams rail_pads;
  Material material;  ///< G from E and ν
  double youngs_modulus_Pa{};
  double gravity_m_per_s2{};
  std::shared_ptr<const geometry::ContactGeometry> geometry;
  Json geometry_config;  ///< the resolved "wheel_rail_geometry" section
  /** Static load carried by each wheel: the preload plus half the wheelset's weight. **/
  double staticWheelLoad() const;
};

/** The declaration of a model file: every key with its member, default, range, unit
and description (core/parameters.h). The "wheel_rail_geometry" section is built by
buildVehicleModel: the cone_on_crown set by coneOnCrownParameters(), the profiles by
the geometry's own declaration (geometry/geometry_config.h). **/
const ParameterTable<VehicleModel>& vehicleModelParameters();
const ParameterTable<ConeOnCrownParams>& coneOnCrownParameters();

/** Schema of a model file. **/
Json vehicleModelSchema();

/** Cross-field checks of a resolved model section at JSON pointer `path`. **/
void checkVehicleModel(const Json& model, const std::string& path, Diagnostics& diag);

/** Builds the model (including the contact geometry tables) from a resolved section.
The contact table of profiles is built at the model's static wheel load. **/
VehicleModel buildVehicleModel(const Json& model);

}  // namespace polywear::model
