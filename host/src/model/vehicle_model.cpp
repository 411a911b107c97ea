#include "model/vehicle_model.h"

#include "core/schema.h"
#include "geometry/geometry_config.h"
#include "model/cone_geometry.h"

namespace polywear::model {

namespace {

const char* kModelSchema = R"json({
  "type": "object",
  "properties": {
    "title": {"type": "string", "description": "free text"},
    "description": {"type": "string", "description": "free text"},
    "wheelset": {
      "type": "object",
      "required": ["mass_kg"],
      "properties": {
        "mass_kg": {"type": "number", "exclusiveMinimum": 0, "unit": "kg", "description": "wheelset mass"},
        "roll_inertia_kg_m2": {"type": "number", "exclusiveMinimum": 0, "default": 1900, "unit": "kg m^2",
                               "description": "moment of inertia about the longitudinal axis (assumed default)"},
        "yaw_inertia_kg_m2": {"type": "number", "exclusiveMinimum": 0, "default": 1900, "unit": "kg m^2",
                              "description": "moment of inertia about the vertical axis (assumed default)"},
        "spin_inertia_kg_m2": {"type": "number", "exclusiveMinimum": 0, "default": 350, "unit": "kg m^2",
                               "description": "moment of inertia about the axle (assumed default)"}
      }
    },
    "primary_suspension": {
      "type": "object",
      "required": ["preload_N", "stiffness_vertical_N_per_m"],
      "properties": {
        "lateral_half_spacing_m": {"type": "number", "exclusiveMinimum": 0, "default": 1.0, "unit": "m",
                                   "description": "lateral distance of each spring from the wheelset centre (assumed default)"},
        "preload_N": {"type": "number", "minimum": 0, "unit": "N", "description": "vertical preload on each axle end"},
        "stiffness_longitudinal_N_per_m": {"type": "number", "minimum": 0, "default": 0, "unit": "N/m"},
        "stiffness_lateral_N_per_m": {"type": "number", "minimum": 0, "default": 0, "unit": "N/m"},
        "stiffness_vertical_N_per_m": {"type": "number", "minimum": 0, "unit": "N/m"},
        "damping_longitudinal_N_s_per_m": {"type": "number", "minimum": 0, "default": 0, "unit": "N s/m"},
        "damping_lateral_N_s_per_m": {"type": "number", "minimum": 0, "default": 0, "unit": "N s/m"},
        "damping_vertical_N_s_per_m": {"type": "number", "minimum": 0, "default": 0, "unit": "N s/m"},
        "frame_follows_track": {"type": "boolean", "default": true,
                                "description": "the frame the springs are tied to runs along the track's mean line (the average of both rails' irregularity, cross level as roll) like a bogie guided by the track; false: a straight line"},
        "frame_wheelbase_m": {"type": "number", "minimum": 0, "maximum": 20, "default": 2.8, "unit": "m",
                              "description": "with frame_follows_track: the frame heads along the chord of the mean line between this wheelset and the bogie's other wheelset this far behind, as a two-axle bogie frame does (assumed 2.8 m); 0: along the mean line's own slope at the wheelset"}
      }
    },
    "sleeper": {
      "type": "object",
      "required": ["mass_kg", "ballast_stiffness_vertical_N_per_m"],
      "properties": {
        "mass_kg": {"type": "number", "exclusiveMinimum": 0, "unit": "kg", "description": "co-running sleeper mass"},
        "ballast_stiffness_vertical_N_per_m": {"type": "number", "exclusiveMinimum": 0, "unit": "N/m"},
        "ballast_damping_vertical_N_s_per_m": {"type": "number", "minimum": 0, "default": 0, "unit": "N s/m"},
        "lateral_dof": {"type": "boolean", "default": false, "description": "let the sleeper move laterally"},
        "ballast_stiffness_lateral_N_per_m": {"type": "number", "minimum": 0, "default": 5.0e7, "unit": "N/m",
                                              "description": "used when lateral_dof (assumed default)"},
        "ballast_damping_lateral_N_s_per_m": {"type": "number", "minimum": 0, "default": 4.0e4, "unit": "N s/m",
                                              "description": "used when lateral_dof (assumed default)"},
        "roll_dof": {"type": "boolean", "default": false, "description": "let the sleeper roll"},
        "roll_inertia_kg_m2": {"type": "number", "exclusiveMinimum": 0, "default": 60, "unit": "kg m^2",
                               "description": "used when roll_dof (assumed default)"},
        "ballast_stiffness_roll_N_m_per_rad": {"type": "number", "minimum": 0, "default": 3.0e8, "unit": "N m/rad",
                                               "description": "used when roll_dof (assumed default)"},
        "ballast_damping_roll_N_m_s_per_rad": {"type": "number", "minimum": 0, "default": 8.0e4, "unit": "N m s/rad",
                                               "description": "used when roll_dof (assumed default)"}
      }
    },
    "rail_pads": {
      "type": "object",
      "properties": {
        "enabled": {"type": "boolean", "default": false, "description": "rails as bodies on pads (else rigid on the sleeper)"},
        "rail_mass_kg": {"type": "number", "exclusiveMinimum": 0, "default": 36, "unit": "kg",
                         "description": "co-running mass of one rail: 60 kg/m over one 0.6 m bay (assumed default)"},
        "stiffness_N_per_m": {"type": "number", "exclusiveMinimum": 0, "default": 6.5e8, "unit": "N/m",
                              "description": "pad stiffness under one rail (assumed default)"},
        "damping_N_s_per_m": {"type": "number", "minimum": 0, "default": 7.5e4, "unit": "N s/m",
                              "description": "pad damping under one rail (assumed default)"}
      }
    },
    "material": {
      "type": "object",
      "properties": {
        "youngs_modulus_Pa": {"type": "number", "exclusiveMinimum": 0, "default": 2.1e11, "unit": "Pa"},
        "poisson_ratio": {"type": "number", "minimum": 0, "exclusiveMaximum": 0.5, "default": 0.28},
        "friction_coefficient": {"type": "number", "exclusiveMinimum": 0, "maximum": 2, "default": 0.3}
      }
    },
    "gravity_m_per_s2": {"type": "number", "minimum": 0, "default": 9.81, "unit": "m/s^2"},
    "wheel_rail_geometry": {
      "type": "object",
      "properties": {
        "type": {"type": "string", "enum": ["profiles", "cone_on_crown"], "default": "profiles",
                 "description": "profiles: wheel and rail profiles with a contact table; cone_on_crown: conical tread on a circular rail crown, linearised"},
        "cone_on_crown": {
          "type": "object",
          "properties": {
            "nominal_radius_m": {"type": "number", "exclusiveMinimum": 0, "default": 0.625, "unit": "m"},
            "conicity": {"type": "number", "minimum": 0, "maximum": 0.5, "default": 0.025,
                         "description": "tread slope (1:40 = 0.025)"},
            "rail_crown_radius_m": {"type": "number", "exclusiveMinimum": 0, "default": 0.3, "unit": "m"},
            "contact_half_spacing_m": {"type": "number", "exclusiveMinimum": 0, "default": 0.75, "unit": "m"},
            "wheel_transverse_radius_m": {"type": "number", "default": 0, "unit": "m",
                                          "description": "0: straight cone; > 0 convex, < 0 hollow tread"}
          }
        }
      }
    }
  },
  "required": ["wheelset", "primary_suspension", "sleeper"]
})json";

}  // namespace

Json vehicleModelSchema() {
  static const Json schema = [] {
    Json s = Json::parse(kModelSchema);
    Json profiles = geometry::wheelsetGeometrySchema();
    profiles["description"] = "wheel and rail profiles on the track (used when type is profiles)";
    s["properties"]["wheel_rail_geometry"]["properties"]["profiles"] = profiles;
    return s;
  }();
  return schema;
}

void checkVehicleModel(const Json& m, const std::string& path, Diagnostics& diag) {
  if (m["wheel_rail_geometry"]["type"] == "profiles")
    geometry::checkWheelsetGeometry(m["wheel_rail_geometry"]["profiles"],
                                    path + "/wheel_rail_geometry/profiles", diag);
  const Json& cone = m["wheel_rail_geometry"]["cone_on_crown"];
  if (m["wheel_rail_geometry"]["type"] == "cone_on_crown") {
    const double rt = cone["wheel_transverse_radius_m"].get<double>();
    const double R = cone["rail_crown_radius_m"].get<double>();
    // The contact must stay non-conforming: the relative transverse curvature > 0.
    if (rt != 0.0 && 1.0 / rt + 1.0 / R <= 0.0)
      diag.add(path + "/wheel_rail_geometry/cone_on_crown/wheel_transverse_radius_m",
               "a hollow tread of radius " + cone["wheel_transverse_radius_m"].dump() +
                   " m conforms to (or is tighter than) the rail crown of radius " +
                   cone["rail_crown_radius_m"].dump() +
                   " m; its magnitude must exceed the crown radius");
  }
}

VehicleModel buildVehicleModel(const Json& m) {
  VehicleModel v;
  const Json& w = m["wheelset"];
  v.wheelset.mass_kg = w["mass_kg"];
  v.wheelset.roll_inertia_kg_m2 = w["roll_inertia_kg_m2"];
  v.wheelset.yaw_inertia_kg_m2 = w["yaw_inertia_kg_m2"];
  v.wheelset.spin_inertia_kg_m2 = w["spin_inertia_kg_m2"];
  const Json& s = m["primary_suspension"];
  v.suspension.lateral_half_spacing_m = s["lateral_half_spacing_m"];
  v.suspension.preload_N = s["preload_N"];
  v.suspension.stiffness_longitudinal_N_per_m = s["stiffness_longitudinal_N_per_m"];
  v.suspension.stiffness_lateral_N_per_m = s["stiffness_lateral_N_per_m"];
  v.suspension.stiffness_vertical_N_per_m = s["stiffness_vertical_N_per_m"];
  v.suspension.damping_longitudinal_N_s_per_m = s["damping_longitudinal_N_s_per_m"];
  v.suspension.damping_lateral_N_s_per_m = s["damping_lateral_N_s_per_m"];
  v.suspension.damping_vertical_N_s_per_m = s["damping_vertical_N_s_per_m"];
  v.suspension.frame_follows_track = s["frame_follows_track"];
  v.suspension.frame_wheelbase_m = s["frame_wheelbase_m"];
  const Json& sl = m["sleeper"];
  v.sleeper.mass_kg = sl["mass_kg"];
  v.sleeper.ballast_stiffness_vertical_N_per_m = sl["ballast_stiffness_vertical_N_per_m"];
  v.sleeper.ballast_damping_vertical_N_s_per_m = sl["ballast_damping_vertical_N_s_per_m"];
  v.sleeper.lateral_dof = sl["lateral_dof"];
  v.sleeper.ballast_stiffness_lateral_N_per_m = sl["ballast_stiffness_lateral_N_per_m"];
  v.sleeper.ballast_damping_lateral_N_s_per_m = sl["ballast_damping_lateral_N_s_per_m"];
  v.sleeper.roll_dof = sl["roll_dof"];
  v.sleeper.roll_inertia_kg_m2 = sl["roll_inertia_kg_m2"];
  v.sleeper.ballast_stiffness_roll_N_m_per_rad = sl["ballast_stiffness_roll_N_m_per_rad"];
  v.sleeper.ballast_damping_roll_N_m_s_per_rad = sl["ballast_damping_roll_N_m_s_per_rad"];
  const Json& rp = m["rail_pads"];
  v.rail_pads.enabled = rp["enabled"];
  v.rail_pads.rail_mass_kg = rp["rail_mass_kg"];
  v.rail_pads.stiffness_N_per_m = rp["stiffness_N_per_m"];
  v.rail_pads.damping_N_s_per_m = rp["damping_N_s_per_m"];
  const Json& mat = m["material"];
  v.youngs_modulus_Pa = mat["youngs_modulus_Pa"];
  v.material.poisson_ratio = mat["poisson_ratio"];
  v.material.friction_coefficient = mat["friction_coefficient"];
  v.material.shear_modulus_Pa = v.youngs_modulus_Pa / (2.0 * (1.0 + v.material.poisson_ratio));
  v.gravity_m_per_s2 = m["gravity_m_per_s2"];
  v.geometry_config = m["wheel_rail_geometry"];
  if (v.geometry_config["type"] == "profiles") {
    // The elastic contact points of the table are those of this model's static wheel load.
    Json profiles = v.geometry_config["profiles"];
    profiles["contact_point"]["table_normal_load_N"] =
        v.suspension.preload_N + 0.5 * v.wheelset.mass_kg * v.gravity_m_per_s2;
    v.geometry = geometry::buildContactGeometry(profiles, "/model/wheel_rail_geometry/profiles");
    return v;
  }
  const Json& cone = v.geometry_config["cone_on_crown"];
  ConeOnCrownParams cp;
  cp.nominal_radius_m = cone["nominal_radius_m"];
  cp.conicity = cone["conicity"];
  cp.rail_crown_radius_m = cone["rail_crown_radius_m"];
  cp.contact_half_spacing_m = cone["contact_half_spacing_m"];
  cp.wheel_transverse_radius_m = cone["wheel_transverse_radius_m"];
  v.geometry = std::make_shared<ConeOnCrownGeometry>(cp);
  return v;
}

}  // namespace polywear::model
