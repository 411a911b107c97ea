#include "model/cone_geometry.h"

#include <cmath>

namespace polywear::model {

ConeOnCrownGeometry::ConeOnCrownGeometry(const ConeOnCrownParams& p)
    : p_(p), angle_rad_(std::atan(p.conicity)) {}

void ConeOnCrownGeometry::find(std::uint32_t side, double y, double roll,
                               geometry::WheelRailContact& c) const {
  const double sigma = side == 0 ? 1.0 : -1.0;
  const double l = p_.contact_half_spacing_m;
  c.rolling_radius_m = p_.nominal_radius_m + sigma * p_.conicity * y;
  c.z_touch_m = sigma * p_.conicity * y - sigma * l * roll;
  c.y_wheel_m = sigma * l - y;
  c.y_rail_m = sigma * l;
  c.contact_angle_rad = angle_rad_;
  c.wheel_transverse_curvature_1_per_m =
      p_.wheel_transverse_radius_m != 0.0 ? 1.0 / p_.wheel_transverse_radius_m : 0.0;
  c.rail_transverse_curvature_1_per_m = 1.0 / p_.rail_crown_radius_m;
  c.two_point = false;
  c.second_gap_m = 0.0;
}

}  // namespace polywear::model
