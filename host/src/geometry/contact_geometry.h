/** @file
What the dynamics asks of the wheel–rail contact geometry: for one wheel, the contact
point and the local shape, as a function of the wheelset's lateral shift and roll
relative to that wheel's rail.

Frames. Track frame T: x along the track (running direction), y lateral to the left,
z up. Wheelset frame W: origin at the axle centre, y along the axle to the left, z up
when the wheelset is not rolled. Roll φ is the rotation of W about T's x axis
(right-hand rule: positive roll lifts the left wheel). Side 0 is the left wheel/rail
(y > 0), side 1 the right one.

The geometry is rigid (no penetration): `z_touch_m` is the height of the axle centre,
relative to its height in the centred, unrolled position, at which the wheel just
touches its rail. The dynamics turns a deeper position into a penetration:
    δ_vertical = z_touch(y, φ) + z_rail − z_axle + ΔR_oor,   δ_normal ≈ δ_vertical cos γ. **/
#pragma once

#include <cstdint>

namespace polywear::geometry {

/** One wheel on its rail at one (lateral shift, roll). **/
struct WheelRailContact {
  double z_touch_m = 0.0;         ///< see the file comment
  double y_wheel_m = 0.0;         ///< lateral position of the contact point in W
  double rolling_radius_m = 0.0;  ///< wheel radius at the contact point
  /** Angle γ of the contact normal from W's z axis; positive when the normal force of
  the rail on the wheel points towards the track centre (tread slope, flange). **/
  double contact_angle_rad = 0.0;
  double wheel_transverse_curvature_1_per_m =
      0.0;                                         ///< convex positive (a hollow tread is negative)
  double rail_transverse_curvature_1_per_m = 0.0;  ///< convex positive (crown R300 → 3.33)
  double y_rail_m = 0.0;      ///< lateral position of the contact point in T (centred track)
  bool two_point = false;     ///< a second, separate contact is within the tolerance
  double second_gap_m = 0.0;  ///< gap at the second candidate point (+infinity if there is none)
};

/** Contact geometry of a wheelset on a track. Implementations precompute tables so
that find() is cheap (it is called in every force evaluation). **/
class ContactGeometry {
 public:
  virtual ~ContactGeometry() = default;

  /** Contact of wheel `side` when the wheelset is shifted laterally by
  `lateral_shift_m` relative to that wheel's rail (positive to the left) and rolled by
  `roll_rad` relative to the track. **/
  virtual void find(std::uint32_t side, double lateral_shift_m, double roll_rad,
                    WheelRailContact& out) const = 0;

  /** Rolling radius of the centred, unrolled wheelset (both wheels alike for a
  symmetric pair); the spin rate at speed V is V / this. **/
  virtual double centredRollingRadius() const = 0;

  /** Lateral distance between the left and the right contact points, centred. **/
  virtual double contactSpacing() const = 0;
};

}  // namespace polywear::geometry
