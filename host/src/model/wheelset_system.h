/** @file
The Simbody system of one wheelset on the track (METHOD §8 and §11, ARCHITECTURE §2).

Ground is the frame that runs with the bogie at the constant speed V (an inertial frame,
since V is constant); in it the rails move backwards at −V and the wheelset and the
co-running sleeper only vibrate about their equilibrium. Track position of a point at
ground x: x_track = x_track0 + V t + x.

Bodies and mobilizers:
- wheelset W: MobilizedBody::Bushing from Ground, with its F/M frames turned so that
  the body-fixed x-y-z sequence is yaw (about vertical), roll (about longitudinal), spin
  (about the axle, last, so that it never meets the Euler singularity);
  q = [yaw, roll, spin, z, x, y] in that order;
- sleeper S: Slider along vertical (or Planar with lateral and roll when enabled);
- rails R: optional Sliders on the sleeper (rail pads).
Forces, all host-side Force::Custom elements (Simbody owns and deletes them, so no
plug-in code is adopted): primary suspension (three-axis spring-dampers at both axle
ends, plus the preload), ballast (vertical, lateral, roll, with the support stiffness
factor of the excitation), rail pads, traction torque, and one wheel–rail contact element
per wheel which asks the geometry and the contact plug-in. Gravity on. **/
#pragma once

#include <Simbody.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "model/track_inputs.h"
#include "model/vehicle_model.h"
#include "plugins/plugin_host.h"

namespace polywear::model {

/** Traction or braking: none, a constant axle torque, or a target mean longitudinal
creepage (turned into the constant torque that holds it in steady state). **/
struct TractionSettings {
  enum class Mode { None, Torque, Creepage } mode = Mode::None;
  double torque_Nm = 0.0;  ///< positive drives forward
  double creepage = 0.0;   ///< target ξ (negative under traction, Kalker's sign)
};

struct RunSettings {
  double speed_m_s = 0.0;
  double track_start_m = 0.0;  ///< track position of the wheelset at t = 0
  TractionSettings traction;
  bool allow_flight = false;  ///< lift-off allowed (else a run error)
  /** The contact's longitudinal curvatures include the wheel's own polar curvature with
  its OOR and the rail's longitudinal curvature −z″ (off: the wheel's radius 1/(r + ΔR)
  only, the rail straight along the track — the "radius only" treatment). **/
  bool contact_shape_from_waviness = true;
};

/** Everything about one contact at one instant. **/
struct ContactRecord {
  double wheel_angle_rad = 0.0;   ///< material angle at the contact (unwrapped spin angle)
  double track_position_m = 0.0;  ///< x_track of the contact point
  double lateral_shift_m = 0.0;   ///< wheelset relative to this rail
  double penetration_vertical_m = 0.0;
  double oor_m = 0.0;                ///< radius deviation at the contact
  double oor_slope_m_per_rad = 0.0;  ///< dΔR/dθ at the contact
  double rail_vertical_m = 0.0;      ///< rail irregularity at the contact
  double rail_slope = 0.0;           ///< dz/dx of the rail irregularity at the contact
  double rail_lateral_m = 0.0;       ///< lateral rail irregularity at the contact (+y: left)
  /** Longitudinal offset of the contact point from below the axle, along the wheelset's
  heading: where the wheel's and the rail's slopes agree, r·z′ + dΔR/dθ (first order). **/
  double contact_point_shift_m = 0.0;
  double rolling_radius_m = 0.0;  ///< including the OOR
  bool in_contact = false;
  geometry::WheelRailContact geometry;
  ContactInput input;
  ContactOutput output;
  /** Total contact force on the wheel and its point, ground frame. **/
  SimTK::Vec3 force_G{0.0};
  SimTK::Vec3 moment_G{0.0};
  SimTK::Vec3 point_G{0.0};
};

/** A snapshot at one accepted integrator step. **/
struct StepRecord {
  double time_s = 0.0;
  double track_position_m = 0.0;  ///< of the wheelset centre
  std::array<ContactRecord, 2> contact;
  double wheelset_z_m = 0.0, wheelset_y_m = 0.0, wheelset_x_m = 0.0;
  double wheelset_roll_rad = 0.0, wheelset_yaw_rad = 0.0;
  double spin_rate_rad_s = 0.0;
  double sleeper_z_m = 0.0, sleeper_y_m = 0.0, sleeper_roll_rad = 0.0;
};

class WheelsetSystem {
 public:
  /** The contact objects (one per wheel) are owned by the system. **/
  WheelsetSystem(const VehicleModel& model, const RunSettings& run, ContactHandle left,
                 ContactHandle right);
  ~WheelsetSystem();
  WheelsetSystem(const WheelsetSystem&) = delete;
  WheelsetSystem& operator=(const WheelsetSystem&) = delete;

  /** Excitation of the current realisation. Set before initialState(). **/
  void setTrackInputs(std::shared_ptr<const TrackInputs> inputs);
  /** Radius deviation of each wheel versus material angle (empty: round). **/
  void setWheelOor(std::uint32_t side, PeriodicGrid oor);
  const PeriodicGrid& wheelOor(std::uint32_t side) const;

  /** Static equilibrium at time t0 with the wheel at material angle theta0_rad at the
  contact: preload and weight carried, spin rate for the traction setting, springs at
  rest length so that the preload is exactly carried. With `lateral_offset_m` the
  wheelset starts that far to the left of the track's mean line, both wheels on their
  rails (its height and roll follow), at rest laterally: a release from an offset. **/
  SimTK::State initialState(double t0_s = 0.0, double theta0_rad = 0.0,
                            double lateral_offset_m = 0.0);

  const SimTK::MultibodySystem& system() const { return system_; }
  SimTK::MultibodySystem& updSystem() { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }

  /** Contact state of one wheel (state realized to Velocity). **/
  void calcContact(const SimTK::State& s, std::uint32_t side, ContactRecord& out) const;
  /** Full snapshot (state realized to Velocity). **/
  void calcStepRecord(const SimTK::State& s, StepRecord& out) const;
  /** The same at time t_s of y = [q, u], laid out as the State's Y. **/
  void calcStepRecord(double t_s, const double* y, StepRecord& out) const;

  /** Whether the equations of motion of this system are also available in closed form
  (calcClosedFormDerivatives): the wheelset's six coordinates on the vertical slider of
  the sleeper, with no planar sleeper and no rail pads. **/
  bool hasClosedFormDynamics() const;
  /** Length of y = [q, u] (the system has no auxiliary states). **/
  int stateSize() const;
  /** ẏ at time t_s of y, from the same force elements as the Simbody system and the
  Newton–Euler equations of its bodies written out (Bushing: Euler-angle rates, so
  q̇ = u). Agrees with Simbody's realisation of the same state to round-off
  (test_closed_form_dynamics). Only when hasClosedFormDynamics(). **/
  void calcClosedFormDerivatives(double t_s, const double* y, double* ydot) const;
  /** Sets time and y of s through the mobilizers (see addToCoordinate). Only when
  hasClosedFormDynamics(). **/
  void setStateY(SimTK::State& s, double t_s, const double* y) const;

  /** First failure seen inside a force evaluation (a plug-in error, a NaN), or empty.
  Force elements do not throw through the integrator; the driver checks this. **/
  const std::string& failure() const;
  void clearFailure();

  /** Number of contact force evaluations so far (both wheels count one). **/
  long long forceEvaluations() const;
  /** Contact solutions reused between a step record and the force evaluation of the
  same state. **/
  long long recordCacheHits() const;

  const VehicleModel& model() const { return model_; }
  const RunSettings& run() const { return run_; }
  double nominalSpinRate() const;
  /** Largest damping rate (1/s) the creep forces give the wheelset's spin, longitudinal
and lateral motion in this state, from the linear creep coefficients G a b C_ij (both
wheels): the stiffness an explicit integrator must resolve. **/
  double calcCreepDampingRate(const SimTK::State& s) const;

  /** Static wheel load carried by each wheel: preload + half the wheelset weight. **/
  double staticWheelLoad() const;

  /** One free generalised coordinate of the system and its speed. **/
  struct Coordinate {
    std::string body;       ///< "wheelset", "sleeper", "left_rail", "right_rail"
    std::string direction;  ///< "lateral", "vertical", "longitudinal", "roll", "yaw", "spin"
    std::string unit;       ///< "m" or "rad"
    int q_index = 0, u_index = 0;
  };
  /** The free coordinates (those no constraint holds fixed), wheelset first. **/
  std::vector<Coordinate> coordinates() const;
  /** Adds `delta` to coordinate c (or to its speed) in s. Through the mobilizers, not
  State::updQ(): that inline accessor, compiled into this program, would not match the
  layout of the Simbody library's own build of the state's cache entries. **/
  void addToCoordinate(SimTK::State& s, const Coordinate& c, bool speed, double delta) const;

  struct Impl;

 private:
  VehicleModel model_;
  RunSettings run_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::unique_ptr<Impl> impl_;
};

/** Index of the wheelset's q and u entries of the Bushing mobilizer. **/
enum WheelsetCoordinate {
  kYaw = 0,
  kRoll = 1,
  kSpin = 2,
  kVertical = 3,
  kLongitudinal = 4,
  kLateral = 5
};

}  // namespace polywear::model
