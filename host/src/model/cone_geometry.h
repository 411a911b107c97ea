/** @file
Idealised wheel–rail geometry: a conical tread of conicity λ on a rail head of crown
radius R whose inclination matches the cone, linearised about the centred position
(Wickens, Fundamentals of Rail Vehicle Dynamics, 2003, §2.3). With the wheelset
shifted by y and rolled by φ, for wheel side σ (+1 left, −1 right):

    r = r0 + σ λ y,   z_touch = σ λ y − σ l φ,   γ = atan λ,
    wheel transverse curvature 0 (cone), rail transverse curvature 1/R.

It has closed-form answers (equivalent conicity = λ, P2 frequency from the Hertz
stiffness of a cone on a cylinder), which makes it the geometry of the verification
tests and of studies that want to separate the effect of the profile shape. **/
#pragma once

#include "geometry/contact_geometry.h"

namespace polywear::model {

/** Filled from the model file's wheel_rail_geometry/cone_on_crown section, whose
declaration (coneOnCrownParameters() of vehicle_model.h) holds the defaults. **/
struct ConeOnCrownParams {
  double nominal_radius_m{};
  double conicity{};
  double rail_crown_radius_m{};
  double contact_half_spacing_m{};
  /** Transverse radius of the tread (0: a straight cone). Positive for a convex tread. **/
  double wheel_transverse_radius_m{};
};

class ConeOnCrownGeometry final : public geometry::ContactGeometry {
 public:
  explicit ConeOnCrownGeometry(const ConeOnCrownParams& p);
  void find(std::uint32_t side, double lateral_shift_m, double roll_rad,
            geometry::WheelRailContact& out) const override;
  double centredRollingRadius() const override { return p_.nominal_radius_m; }
  double contactSpacing() const override { return 2.0 * p_.contact_half_spacing_m; }
  const ConeOnCrownParams& params() const { return p_; }

 private:
  ConeOnCrownParams p_;
  double angle_rad_;
};

}  // namespace polywear::model
