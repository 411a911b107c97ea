#include "workflows/contact_input.h"

#include <cmath>

#include "geometry/geometry_config.h"

namespace polywear {

Json contactShapeSchemas() {
  return Json::parse(R"json({
    "curvatures_1_per_m": {
      "type": "object", "x-optional": true,
      "description": "principal curvatures at the contact, convex positive, 0 = flat",
      "properties": {
        "wheel_rolling": {"type": "number", "default": 0, "unit": "1/m", "description": "wheel, rolling direction"},
        "wheel_transverse": {"type": "number", "default": 0, "unit": "1/m", "description": "wheel, across the tread"},
        "rail_rolling": {"type": "number", "default": 0, "unit": "1/m", "description": "rail, along the track"},
        "rail_transverse": {"type": "number", "default": 0, "unit": "1/m", "description": "rail, across the head"}
      }
    },
    "semi_axes_m": {
      "type": "object", "x-optional": true, "required": ["a", "b"],
      "description": "the contact ellipse given directly",
      "properties": {
        "a": {"type": "number", "exclusiveMinimum": 0, "unit": "m", "description": "semi-axis along the rolling direction"},
        "b": {"type": "number", "exclusiveMinimum": 0, "unit": "m", "description": "lateral semi-axis"}
      }
    }})json");
}

ContactInput contactInputOf(const Json& c, geometry::WheelRailContact* found) {
  ContactInput in;
  const Json& m = c["material"];
  in.material.shear_modulus_Pa = m["shear_modulus_Pa"].get<double>();
  in.material.poisson_ratio = m["poisson_ratio"].get<double>();
  in.material.friction_coefficient = m["friction_coefficient"].get<double>();
  in.speed_m_s = c["speed_m_s"].get<double>();
  if (c.contains("normal_force_N")) {
    in.normal_input = NormalInput::Force;
    in.normal_force_N = c["normal_force_N"].get<double>();
  } else if (c.contains("penetration_m")) {
    in.normal_input = NormalInput::Penetration;
    in.penetration_m = c["penetration_m"].get<double>();
  }
  if (c.contains("profiles")) {
    // The elastic contact point depends on the load: build the table at this case's
    // (the vertical load; on a tread the normal load is within 0.1 % of it).
    const auto geo = geometry::buildContactGeometry(c["profiles"], "/profiles",
                                                    c["vertical_load_N"].get<double>());
    geometry::WheelRailContact g;
    geo->find(c["wheel"] == "left" ? 0u : 1u, c["lateral_shift_m"].get<double>(), 0.0, g);
    const double cg = std::cos(g.contact_angle_rad);
    in.normal_input = NormalInput::Force;
    in.normal_force_N = c["vertical_load_N"].get<double>() / cg;
    in.shape_input = ShapeInput::Curvatures;
    in.curvatures.wheel_rolling_1_per_m = cg / g.rolling_radius_m;
    in.curvatures.wheel_transverse_1_per_m = g.wheel_transverse_curvature_1_per_m;
    in.curvatures.rail_rolling_1_per_m = 0.0;
    in.curvatures.rail_transverse_1_per_m = g.rail_transverse_curvature_1_per_m;
    if (found) *found = g;
  } else if (c.contains("semi_axes_m")) {
    in.shape_input = ShapeInput::SemiAxes;
    in.semi_axis_a_m = c["semi_axes_m"]["a"].get<double>();
    in.semi_axis_b_m = c["semi_axes_m"]["b"].get<double>();
  } else {
    in.shape_input = ShapeInput::Curvatures;
    const Json& k = c["curvatures_1_per_m"];
    in.curvatures.wheel_rolling_1_per_m = k["wheel_rolling"].get<double>();
    in.curvatures.wheel_transverse_1_per_m = k["wheel_transverse"].get<double>();
    in.curvatures.rail_rolling_1_per_m = k["rail_rolling"].get<double>();
    in.curvatures.rail_transverse_1_per_m = k["rail_transverse"].get<double>();
  }
  const Json& cr = c["creepage"];
  in.creepage.longitudinal = cr["longitudinal"].get<double>();
  in.creepage.lateral = cr["lateral"].get<double>();
  in.creepage.spin_1_per_m = cr["spin_1_per_m"].get<double>();
  return in;
}

}  // namespace polywear
