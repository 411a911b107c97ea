/** @file
Rigid contact geometry of a wheelset on a track, for the frames and signs of
contact_geometry.h.

Placement. The wheel profiles sit in W with their origins (taping lines) at
±(flange_back_spacing/2 + flange back to taping line), radius r0 there; the rail
profiles, as laid (inclined), sit in T so that the gauge-side point 14 mm (gauge depth)
below each rail's highest point is at ±gauge/2, and the highest points at z_T = 0. Each
profile's y_P points to the field side, so the left side uses it as is and the right
side mirrored.

Search. For one wheel at lateral shift y and roll φ, every point of the wheel profile
(sampled at search_step, then refined by Newton's method) is rotated and shifted into T;
the axle height at which the wheel touches is the largest over the wheel points of
    q = H_rail(y_T) − y_W sin φ + r cos φ,   y_T = y + y_W cos φ + r sin φ
(r the radius, y_W the lateral position in W, H_rail the rail height). The maximiser is
the point of minimum vertical gap, where wheel and rail are tangent. A second local
maximum (separated by a valley deeper than 1 µm) within two_point_tolerance of the first
is a two-point contact. The derivatives of z_touch follow from the envelope theorem:
∂z/∂y = H_rail'(y_T) and ∂z/∂φ = ∂q/∂φ at the contact point.

Table and jumps. find() interpolates a table built from the search. Its rows are at
fixed roll φ_j and sheared: node i of row j lies at lateral shift ỹ_i − r0 sin φ_j, so
that all rows see the wheel rim at the same place on the rail and differ only by the
rotation of the profile (without the shear a roll of 5 mrad moves the contact 2.3 mm).
z_touch is interpolated by cubic Hermite polynomials with the exact derivatives, first
along ỹ, then along φ (C¹, error O(h⁴) on smooth parts); the other quantities linearly.
Between two nodes whose contacts are not on one branch (the hill-climb from one node's
contact does not reach the other's, or the contact moves more than 2 mm along the wheel:
the jump or fast sweep from tread to flange) nothing is blended. Each node's branch is
extended from its own side (with the polynomial of the cell beyond it when that cell is
continuous, else with the first-order Taylor series) and the branch that touches first
(larger z_touch) wins: z_touch stays continuous with a kink at the crossing, the contact
point jumps there, and within the two-point tolerance of the crossing both branches
are reported as a two-point contact. Rows are combined in φ by the same rule. Outside
the table the edge values continue with their first derivatives in z_touch and stay
constant in the rest. Measured on S1002/60E1 1:40 with the default table (0.1 mm,
11 rolls over ±10 mrad): median |Δz_touch| against the exact search 2e-11 m, 99th
percentile 5e-8 m, largest 3e-6 m (in the sweep through the flange root).

Elastic contact point (the default, TableContactPoint::VirtualPenetration). Where the
gap stays within µm of its minimum over many mm (S1002 on 60E1 1:40 near the centre),
the minimum-gap point wanders and jumps with tiny changes of the position, while the
loaded patch hardly moves. The table then carries, at every node, the contact of the
virtual-penetration method (virtual_penetration.h) under a representative normal load:
the gap of the profiles along the contact tangent through the rigid point (the
vertical gap seen along the normal there, cos γ; second order in the angle change
across the patch), the approach that carries the load, and the pressure centre, mean
radius, resultant direction and mean curvatures of the interpenetration region.
z_touch and its derivatives stay rigid: the dynamics computes the penetration from
them. Between nodes whose regions overlap these fields are blended linearly even where
z_touch has a kink (the rigid point jumps inside one patch). Measured on S1002/60E1 1:40
at 122.5 kN: the centred contact lies 2.8 mm inside the rigid point; no step larger than
0.05 mm per 10 µm of lateral shift where the rigid point jumps by 10 mm; the table
within 0.02 % (median) and 1.4 % (99th percentile) of the patch width of the exact
elastic contact. Building the table costs about three times the rigid one. **/
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/contact_geometry.h"
#include "geometry/profile.h"
#include "geometry/virtual_penetration.h"

namespace polywear::geometry {

// The set-up is filled from the declaration of the wheelset-geometry section
// (geometry_config.h, wheelsetGeometryParameters()), which holds the defaults; in code,
// start from defaultWheelsetGeometrySetup(). No member has a default of its own.

/** Range and resolution of the precomputed table. **/
struct TableSpec {
  double lateral_shift_max_m{};  ///< table covers ±this
  double lateral_shift_step_m{};
  double roll_max_rad{};       ///< table covers ±this
  std::uint32_t roll_points{};  ///< ≥ 2
};

/** Which contact point the table gives the dynamics. **/
enum class TableContactPoint {
  /** The pressure centre of the virtual-penetration patch (virtual_penetration.h) at
  a representative load: smooth where the rigid point wanders or jumps inside a
  conformal zone. **/
  VirtualPenetration,
  /** The point of minimum gap of the rigid profiles. **/
  Rigid
};

/** The elastic contact (virtual penetration) and its use in the table. **/
struct ElasticContactSpec {
  TableContactPoint table_contact_point{};
  /** Normal load of the table's contact points (a vehicle model builds its table at its
  own static wheel load). **/
  double table_normal_load_N{};
  VirtualPenetrationOptions options;
};

/** Everything that defines the contact geometry of a wheelset on a track. **/
struct WheelsetGeometrySetup {
  /** Profiles in the profile frame; index 0 left, 1 right (the same profile twice for a
  symmetric pair). Rails as laid, i.e. already inclined. **/
  std::array<Profile, 2> wheels;
  std::array<Profile, 2> rails;
  std::array<double, 2> flange_back_to_taping_line_m{};
  double gauge_m{};
  double gauge_depth_m{};
  double flange_back_spacing_m{};
  double nominal_radius_m{};
  /** Surfaces steeper than this (wheel and rail) are cut off: no contact there. **/
  double max_surface_slope{};
  double search_step_m{};
  double two_point_tolerance_m{};
  TableSpec table;
  ElasticContactSpec elastic;
};

/** The exact search result of one wheel with what the table needs besides. **/
struct ContactPoint {
  WheelRailContact contact;
  double dz_touch_dy = 0.0;        ///< ∂z_touch/∂(lateral shift)
  double dz_touch_droll = 0.0;     ///< ∂z_touch/∂(roll), 1/rad·m
  double y_wheel_profile_m = 0.0;  ///< contact point in the wheel's profile frame
  double y_rail_profile_m = 0.0;   ///< contact point in the laid rail's profile frame
};

/** One wheel's contact defined by the elastic approach under a given normal force. **/
struct ElasticContact {
  /** The rigid search: z_touch and its derivatives (the dynamics computes the
  penetration from them) and the minimum-gap point. **/
  ContactPoint rigid;
  /** z_touch as in `rigid`; the contact point, rolling radius and contact angle are
  the pressure-weighted means over the patches (the point where the resultant normal
  force acts; the angle its direction, to first order in the angle spread), the
  transverse curvatures the interpenetration-weighted means (never a negative relative
  curvature, see calcContactMean). A rigid second candidate inside the patch of the
  rigid point is no second contact (second_gap_m = +infinity then); in another patch
  it is a loaded one. **/
  WheelRailContact contact;
  double y_wheel_profile_m = 0.0;  ///< pressure centre in the wheel's profile frame
  double y_rail_profile_m = 0.0;   ///< pressure centre in the laid rail's profile frame
  /** Lateral extent of the contact region (all patches) in the laid rail's profile
  frame. **/
  double rail_patch_min_m = 0.0, rail_patch_max_m = 0.0;
  /** Gap along the contact tangent through the rigid point; s > 0 towards the field
  side of this wheel. **/
  ContactGapProfile gap;
  VirtualPenetrationSolution solution;
};

/** Both wheels touching at one lateral shift: the roll and axle height follow. **/
struct KinematicState {
  double lateral_shift_m = 0.0;
  double roll_rad = 0.0;
  double z_axle_m = 0.0;  ///< axle height relative to the centred unrolled reference
  std::array<ContactPoint, 2> contacts;
};

class WheelsetGeometry final : public ContactGeometry {
 public:
  /** Places the profiles and builds the table. Throws std::invalid_argument for an
  impossible set-up (rail without a gauge point, profiles that cannot touch). **/
  explicit WheelsetGeometry(const WheelsetGeometrySetup& setup);

  void find(std::uint32_t side, double lateral_shift_m, double roll_rad,
            WheelRailContact& out) const override;
  double centredRollingRadius() const override { return centred_radius_; }
  double contactSpacing() const override { return contact_spacing_; }

  /** The exact search, without the table (for checks and set-up work). **/
  ContactPoint calcContact(std::uint32_t side, double lateral_shift_m, double roll_rad) const;
  /** The contact defined by the elastic approach that carries `normal_force_N` (the
method and material of getSetup().elastic). `approach_guess_m` > 0 starts the search
for the approach (from a neighbouring state, say). **/
  ElasticContact calcElasticContact(std::uint32_t side, double lateral_shift_m, double roll_rad,
                                    double normal_force_N, double approach_guess_m = 0.0) const;
  /** Rolls the rigid wheelset at lateral shift y on the track until both wheels touch. **/
  KinematicState calcKinematicState(double lateral_shift_m) const;

  const WheelsetGeometrySetup& getSetup() const { return setup_; }
  /** The profile parts used for contact (cropped at max_surface_slope). **/
  const Profile& getWheelProfile(std::uint32_t side) const { return sides_[side].wheel; }
  const Profile& getRailProfile(std::uint32_t side) const { return sides_[side].rail; }
  /** Lateral position in W (left-positive magnitude) of the wheel profile origin. **/
  double getWheelOffset(std::uint32_t side) const { return sides_[side].b_wheel; }
  /** Lateral distance from the track centre of the rail profile origin, as laid. **/
  double getRailOffset(std::uint32_t side) const { return sides_[side].b_rail; }
  /** Depth in the rail profile frame of the rail's highest point (z_T = 0 there). **/
  double getRailTopDepth(std::uint32_t side) const { return sides_[side].rail_top_depth; }
  /** Axle height above the rail tops, centred and unrolled (the z_touch reference). **/
  double getReferenceAxleHeight() const { return z_ref_; }
  const TableSpec& getTable() const { return setup_.table; }

 private:
  struct Side {
    Profile wheel, rail;
    double b_wheel = 0.0, b_rail = 0.0, rail_top_depth = 0.0, wheel_origin_z = 0.0;
    double sign = 1.0;      // +1 left, −1 right
    std::vector<double> u;  // wheel sample positions (profile frame)
  };
  struct Search;  // scratch and result of one search
  struct Node {
    double z = 0.0, zy = 0.0, zphi = 0.0;
    std::array<double, 7> f{};  // y_wheel, y_rail, radius, angle, k_wheel, k_rail, second_gap
    std::uint8_t cont_y = 0, cont_phi = 0;      // same branch as (i+1, j), (i, j+1)
    std::uint8_t cont_f_y = 0, cont_f_phi = 0;  // f of one contact patch: blend f
  };
  struct RowValue;

  struct GapSamples;  // per-sample quantities of a gap profile

  void searchLocal(const Side& s, double y_loc, double phi_loc, Search& out) const;
  ContactPoint makeContact(const Side& s, const Search& r) const;
  void makeElasticContact(const Side& s, const Search& r, double normal_force_N,
                          double approach_guess_m, ElasticContact& out) const;
  void buildTable();
  RowValue evalRow(const std::vector<Node>& nodes, std::size_t j, std::size_t i, double t) const;
  const Node& node(std::uint32_t side, std::size_t i, std::size_t j) const {
    return table_[side][j * ny_ + i];
  }

  WheelsetGeometrySetup setup_;
  std::array<Side, 2> sides_;
  double z_ref_ = 0.0;
  double centred_radius_ = 0.0;
  double contact_spacing_ = 0.0;
  std::size_t ny_ = 0, nphi_ = 0;
  double y0_ = 0.0, dy_ = 0.0, phi0_ = 0.0, dphi_ = 0.0;
  std::array<std::vector<Node>, 2> table_;
};

}  // namespace polywear::geometry
