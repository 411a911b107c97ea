/** @file
The vehicle/track model file (models/vehicles/NAME.json): the wheelset, its primary
suspension, the co-running sleeper on ballast, optional rail pads, the wheel–rail
geometry and the material (METHOD §8). Values are SI with the unit in every key. **/
#pragma once

#include <memory>

#include "core/errors.h"
#include "core/json_io.h"
#include "geometry/contact_geometry.h"
#include "polywear/values.h"

namespace polywear::model {

struct WheelsetParams {
  double mass_kg = 3562.0;
  double roll_inertia_kg_m2 = 1900.0;
  double yaw_inertia_kg_m2 = 1900.0;
  double spin_inertia_kg_m2 = 350.0;
};

/** Linear spring-dampers in three axes at each axle end, tied to a frame that moves at
the running speed (the bogie frame), plus the vertical preload carried by each. **/
struct SuspensionParams {
  double lateral_half_spacing_m = 1.0;
  double preload_N = 105000.0;
  double stiffness_longitudinal_N_per_m = 3.6e7;
  double stiffness_lateral_N_per_m = 4.8e6;
  double stiffness_vertical_N_per_m = 2.9e6;
  double damping_longitudinal_N_s_per_m = 0.0;
  double damping_lateral_N_s_per_m = 0.0;
  double damping_vertical_N_s_per_m = 4.0e4;
  /** The frame runs along the track's mean line (average of both rails' irregularity,
  with the cross level as roll) instead of a straight line, as a bogie guided by the
  track does at the wavelengths of track geometry. **/
  bool frame_follows_track = true;
  /** With frame_follows_track: the frame heads along the chord of the mean line from the
  bogie's other wheelset, this far behind, to this one (a two-axle bogie frame cannot
  turn with alignment waves shorter than its wheelbase); 0: along the slope at this
  wheelset. Assumed 2.8 m (a locomotive bogie). **/
  double frame_wheelbase_m = 2.8;
};

/** The sleeper under the wheelset, running with it, on the ballast. **/
struct SleeperParams {
  double mass_kg = 308.0;
  double ballast_stiffness_vertical_N_per_m = 5.4e8;
  double ballast_damping_vertical_N_s_per_m = 1.5e5;
  bool lateral_dof = false;
  double ballast_stiffness_lateral_N_per_m = 0.0;
  double ballast_damping_lateral_N_s_per_m = 0.0;
  bool roll_dof = false;
  double roll_inertia_kg_m2 = 0.0;
  double ballast_stiffness_roll_N_m_per_rad = 0.0;
  double ballast_damping_roll_N_m_s_per_rad = 0.0;
};

/** Rails as bodies on pads on the sleeper (off: rails rigid on the sleeper). **/
struct RailPadParams {
  bool enabled = false;
  double rail_mass_kg = 0.0;  ///< co-running mass of one rail
  double stiffness_N_per_m = 0.0;
  double damping_N_s_per_m = 0.0;
};

struct VehicleModel {
  WheelsetParams wheelset;
  SuspensionParams suspension;
  SleeperParams sleeper;
  RailPadParams rail_pads;
  Material material;  ///< G from E and ν
  double youngs_modulus_Pa = 2.1e11;
  double gravity_m_per_s2 = 9.81;
  std::shared_ptr<const geometry::ContactGeometry> geometry;
  Json geometry_config;  ///< the resolved "wheel_rail_geometry" section
};

/** Schema of a model file. **/
Json vehicleModelSchema();

/** Cross-field checks of a resolved model section at JSON pointer `path`. **/
void checkVehicleModel(const Json& model, const std::string& path, Diagnostics& diag);

/** Builds the model (including the contact geometry tables) from a resolved section. **/
VehicleModel buildVehicleModel(const Json& model);

}  // namespace polywear::model
