/** @file
Plain value structs exchanged with plug-ins. SI units throughout; the unit is in the
field name where a field has a dimension.

Contact frame C (Kalker's convention): origin at the centre of the contact patch, x
along the rolling direction, y lateral in the tangent plane, z the normal into the
wheel. Creepages are the rigid slip of the wheel relative to the rail divided by the
rolling speed; tangential forces act on the wheel, so a positive creepage gives a
negative force (Kalker 1990, §1.3). **/
#pragma once

#include <cstddef>
#include <cstdint>

namespace polywear {

/** Elastic and frictional data of a wheel/rail pair of identical materials. **/
struct Material {
  double shear_modulus_Pa = 8.2e10;
  double poisson_ratio = 0.28;
  double friction_coefficient = 0.3;
};

/** Creepages of the wheel relative to the rail. **/
struct Creepage {
  double longitudinal = 0.0;  ///< ξ, dimensionless
  double lateral = 0.0;       ///< η, dimensionless
  double spin_1_per_m = 0.0;  ///< φ
};

enum class NormalInput : std::uint32_t {
  Force = 0,       ///< normal_force_N is given, the penetration follows
  Penetration = 1  ///< penetration_m is given (needs curvatures), the force follows
};

enum class ShapeInput : std::uint32_t {
  Curvatures = 0,  ///< principal curvatures of both bodies are given: Hertz gives a, b
  SemiAxes = 1     ///< the semi-axes are given directly (normal force required)
};

/** Principal curvatures at the contact point, positive when the surface is convex
(1/R). Zero means flat. The rolling curvature of a wheel on a conical tread is
cos(contact angle) / rolling radius. **/
struct Curvatures {
  double wheel_rolling_1_per_m = 0.0;
  double wheel_transverse_1_per_m = 0.0;
  double rail_rolling_1_per_m = 0.0;
  double rail_transverse_1_per_m = 0.0;
};

/** Everything a contact model needs to solve one contact. **/
struct ContactInput {
  Material material;
  double speed_m_s = 0.0;  ///< rolling speed the creepages refer to (> 0)
  NormalInput normal_input = NormalInput::Force;
  double normal_force_N = 0.0;
  double penetration_m = 0.0;
  ShapeInput shape_input = ShapeInput::Curvatures;
  Curvatures curvatures;
  double semi_axis_a_m = 0.0;  ///< along the rolling direction
  double semi_axis_b_m = 0.0;  ///< lateral
  Creepage creepage;
};

/** The solution of one contact. Quantities a model does not compute are NaN. **/
struct ContactOutput {
  double normal_force_N = 0.0;
  double penetration_m = 0.0;
  double semi_axis_a_m = 0.0;
  double semi_axis_b_m = 0.0;
  double max_pressure_Pa = 0.0;
  double force_longitudinal_N = 0.0;  ///< Fx on the wheel
  double force_lateral_N = 0.0;       ///< Fy on the wheel
  double spin_moment_Nm = 0.0;        ///< Mz on the wheel
  double c11 = 0.0;                   ///< Kalker coefficients at a/b and ν
  double c22 = 0.0;
  double c23 = 0.0;
  double slip_area_fraction = 0.0;  ///< slip area / patch area, in [0, 1]
  double frictional_power_W = 0.0;  ///< ∫ τ·s dA, rate of frictional work
  std::uint32_t has_patch = 0;      ///< 1 when the patch buffer was filled
};

/** One element of a discretised contact patch (frame C). **/
struct PatchElement {
  double x_m = 0.0;  ///< element centre
  double y_m = 0.0;
  double area_m2 = 0.0;
  double pressure_Pa = 0.0;
  double traction_x_Pa = 0.0;  ///< tangential traction on the wheel
  double traction_y_Pa = 0.0;
  double slip_velocity_x_m_s = 0.0;  ///< local slip of wheel relative to rail
  double slip_velocity_y_m_s = 0.0;
  std::uint32_t slipping = 0;  ///< 1 in the slip zone, 0 in the adhesion zone
};

/** Host-owned storage a contact model fills with its patch solution. Elements are
stored strip by strip: strip j (lateral, 0..ny-1) holds nx elements ordered from the
leading edge (x = +a) to the trailing edge. **/
struct PatchBuffer {
  PatchElement* elements = nullptr;
  std::size_t capacity = 0;  ///< number of elements the host allocated
  std::size_t count = 0;     ///< written by the model
  std::uint32_t nx = 0;      ///< elements per strip (rolling direction)
  std::uint32_t ny = 0;      ///< strips (lateral)
};

/** The state of one contact as a wear model sees it: the nine contact parameters
(N, ξ, η, φ, a, b, C11, C22, C23), the forces, the speed and the material. **/
struct ContactState {
  double normal_force_N = 0.0;
  Creepage creepage;
  double semi_axis_a_m = 0.0;
  double semi_axis_b_m = 0.0;
  double c11 = 0.0;
  double c22 = 0.0;
  double c23 = 0.0;
  double force_longitudinal_N = 0.0;
  double force_lateral_N = 0.0;
  double spin_moment_Nm = 0.0;
  double max_pressure_Pa = 0.0;
  double speed_m_s = 0.0;
  Material material;
};

/** Instantaneous wear of the tread strip that is passing through the patch. **/
struct WearOutput {
  /** Depth removed from the strip per passage, averaged over the patch width 2b:
  wear volume per metre rolled / (2b). **/
  double depth_m = 0.0;
  /** Common wear index: frictional work per rolled distance and contact area,
  Tγ / (π a b) with Tγ = |Fx ξ| + |Fy η| + |Mz φ|. **/
  double index_N_per_m2 = 0.0;
  /** Mass removed per metre rolled (wheel), for cross-checks of unit conversions. **/
  double mass_rate_kg_per_m = 0.0;
};

/** Which inputs of the vehicle/track model an excitation acts on. **/
enum ExcitationChannel : std::uint32_t {
  kWheelRadius = 1u << 0,       ///< radius deviation versus wheel angle
  kRailIrregularity = 1u << 1,  ///< rail displacement versus track position
  kSupportStiffness = 1u << 2   ///< relative support stiffness versus track position
};

/** Passed to an excitation before each realisation (each iteration of a loop). **/
struct ExcitationSetup {
  std::uint64_t seed = 0;       ///< base seed of the experiment
  std::uint32_t iteration = 0;  ///< iteration of the loop; 0 for single runs
  std::uint32_t segment = 0;    ///< independent segment within an iteration
  double nominal_wheel_radius_m = 0.0;
  double rail_spacing_m = 0.0;  ///< lateral distance between the rail contact lines
  double speed_m_s = 0.0;
  double track_start_m = 0.0;  ///< track position range the run will cover
  double track_end_m = 0.0;
};

/** Wheels and rails are indexed 0 = left, 1 = right (track frame: x along the track,
y to the left, z up). **/
enum Side : std::uint32_t { kLeft = 0, kRight = 1 };

}  // namespace polywear
