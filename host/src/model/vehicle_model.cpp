#include "model/vehicle_model.h"

#include "core/schema.h"
#include "geometry/geometry_config.h"
#include "model/cone_geometry.h"

namespace polywear::model {

namespace {

const ParameterTable<WheelsetParams>& wheelsetParameters() {
  static const ParameterTable<WheelsetParams> table = [] {
    using P = WheelsetParams;
    ParameterTable<P> t;
    t.add("mass_kg", &P::mass_kg).above(0).unit("kg").describe("wheelset mass").required();
    t.add("roll_inertia_kg_m2", &P::roll_inertia_kg_m2)
        .above(0)
        .def(1900)
        .unit("kg m^2")
        .describe("moment of inertia about the longitudinal axis (assumed default)");
    t.add("yaw_inertia_kg_m2", &P::yaw_inertia_kg_m2)
        .above(0)
        .def(1900)
        .unit("kg m^2")
        .describe("moment of inertia about the vertical axis (assumed default)");
    t.add("spin_inertia_kg_m2", &P::spin_inertia_kg_m2)
        .above(0)
        .def(350)
        .unit("kg m^2")
        .describe("moment of inertia about the axle (assumed default)");
    return t;
  }();
  return table;
}

// The defaults of the suspension and the sleeper are the reference model's values
// (METHOD §8, models/vehicles/reference_wheelset.json), so that a file leaving a key
// out gets the physical value and not a spring of zero stiffness.
const ParameterTable<SuspensionParams>& suspensionParameters() {
  static const ParameterTable<SuspensionParams> table = [] {
    using P = SuspensionParams;
    ParameterTable<P> t;
    t.add("lateral_half_spacing_m", &P::lateral_half_spacing_m)
        .above(0)
        .def(1.0)
        .unit("m")
        .describe("lateral distance of each spring from the wheelset centre (assumed default)");
    t.add("preload_N", &P::preload_N)
        .min(0)
        .unit("N")
        .describe("vertical preload on each axle end")
        .required();
    t.add("stiffness_longitudinal_N_per_m", &P::stiffness_longitudinal_N_per_m)
        .min(0)
        .def(3.6e7)
        .unit("N/m")
        .describe("longitudinal stiffness at each axle end");
    t.add("stiffness_lateral_N_per_m", &P::stiffness_lateral_N_per_m)
        .min(0)
        .def(4.8e6)
        .unit("N/m")
        .describe("lateral stiffness at each axle end");
    t.add("stiffness_vertical_N_per_m", &P::stiffness_vertical_N_per_m)
        .min(0)
        .unit("N/m")
        .describe("vertical stiffness at each axle end")
        .required();
    t.add("damping_longitudinal_N_s_per_m", &P::damping_longitudinal_N_s_per_m)
        .min(0)
        .def(0)
        .unit("N s/m")
        .describe("longitudinal damping at each axle end (not given in the source)");
    t.add("damping_lateral_N_s_per_m", &P::damping_lateral_N_s_per_m)
        .min(0)
        .def(0)
        .unit("N s/m")
        .describe("lateral damping at each axle end (not given in the source)");
    t.add("damping_vertical_N_s_per_m", &P::damping_vertical_N_s_per_m)
        .min(0)
        .def(4.0e4)
        .unit("N s/m")
        .describe("vertical damping at each axle end");
    t.add("frame_follows_track", &P::frame_follows_track)
        .def(true)
        .describe(
            "the frame the springs are tied to runs along the track's mean line (the average of "
            "both rails' irregularity, cross level as roll) like a bogie guided by the track; "
            "false: a straight line");
    t.add("frame_wheelbase_m", &P::frame_wheelbase_m)
        .min(0)
        .max(20)
        .def(2.8)
        .unit("m")
        .describe(
            "with frame_follows_track: the frame heads along the chord of the mean line between "
            "this wheelset and the bogie's other wheelset this far behind, as a two-axle bogie "
            "frame does (assumed 2.8 m); 0: along the mean line's own slope at the wheelset");
    return t;
  }();
  return table;
}

const ParameterTable<SleeperParams>& sleeperParameters() {
  static const ParameterTable<SleeperParams> table = [] {
    using P = SleeperParams;
    ParameterTable<P> t;
    t.add("mass_kg", &P::mass_kg)
        .above(0)
        .unit("kg")
        .describe("co-running sleeper mass")
        .required();
    t.add("ballast_stiffness_vertical_N_per_m", &P::ballast_stiffness_vertical_N_per_m)
        .above(0)
        .unit("N/m")
        .describe("vertical ballast stiffness under the sleeper")
        .required();
    t.add("ballast_damping_vertical_N_s_per_m", &P::ballast_damping_vertical_N_s_per_m)
        .min(0)
        .def(1.5e5)
        .unit("N s/m")
        .describe("vertical ballast damping under the sleeper");
    t.add("lateral_dof", &P::lateral_dof).def(false).describe("let the sleeper move laterally");
    t.add("ballast_stiffness_lateral_N_per_m", &P::ballast_stiffness_lateral_N_per_m)
        .min(0)
        .def(5.0e7)
        .unit("N/m")
        .describe("used when lateral_dof (assumed default)");
    t.add("ballast_damping_lateral_N_s_per_m", &P::ballast_damping_lateral_N_s_per_m)
        .min(0)
        .def(4.0e4)
        .unit("N s/m")
        .describe("used when lateral_dof (assumed default)");
    t.add("roll_dof", &P::roll_dof).def(false).describe("let the sleeper roll");
    t.add("roll_inertia_kg_m2", &P::roll_inertia_kg_m2)
        .above(0)
        .def(60)
        .unit("kg m^2")
        .describe("used when roll_dof (assumed default)");
    t.add("ballast_stiffness_roll_N_m_per_rad", &P::ballast_stiffness_roll_N_m_per_rad)
        .min(0)
        .def(3.0e8)
        .unit("N m/rad")
        .describe("used when roll_dof (assumed default)");
    t.add("ballast_damping_roll_N_m_s_per_rad", &P::ballast_damping_roll_N_m_s_per_rad)
        .min(0)
        .def(8.0e4)
        .unit("N m s/rad")
        .describe("used when roll_dof (assumed default)");
    return t;
  }();
  return table;
}

const ParameterTable<RailPadParams>& railPadParameters() {
  static const ParameterTable<RailPadParams> table = [] {
    using P = RailPadParams;
    ParameterTable<P> t;
    t.add("enabled", &P::enabled)
        .def(false)
        .describe("rails as bodies on pads (else rigid on the sleeper)");
    t.add("rail_mass_kg", &P::rail_mass_kg)
        .above(0)
        .def(36)
        .unit("kg")
        .describe("co-running mass of one rail: 60 kg/m over one 0.6 m bay (assumed default)");
    t.add("stiffness_N_per_m", &P::stiffness_N_per_m)
        .above(0)
        .def(6.5e8)
        .unit("N/m")
        .describe("pad stiffness under one rail (assumed default)");
    t.add("damping_N_s_per_m", &P::damping_N_s_per_m)
        .min(0)
        .def(7.5e4)
        .unit("N s/m")
        .describe("pad damping under one rail (assumed default)");
    return t;
  }();
  return table;
}

/** The material section fills members of the model itself. **/
const ParameterTable<VehicleModel>& materialParameters() {
  static const ParameterTable<VehicleModel> table = [] {
    using P = VehicleModel;
    ParameterTable<P> t;
    t.add("youngs_modulus_Pa", &P::youngs_modulus_Pa)
        .above(0)
        .def(2.1e11)
        .unit("Pa")
        .describe("Young's modulus of wheel and rail (steel)");
    t.add("poisson_ratio", [](P& v) -> double& { return v.material.poisson_ratio; })
        .min(0)
        .below(0.5)
        .def(0.28)
        .describe("Poisson's ratio of wheel and rail");
    t.add("friction_coefficient", [](P& v) -> double& { return v.material.friction_coefficient; })
        .above(0)
        .max(2)
        .def(0.3)
        .describe("wheel-rail coefficient of friction (dry rail)");
    return t;
  }();
  return table;
}

/** The wheel_rail_geometry section: which geometry, and its parameters. **/
struct GeometrySection {
  std::string type;
  ConeOnCrownParams cone_on_crown;
};

const ParameterTable<GeometrySection>& geometryParameters() {
  static const ParameterTable<GeometrySection> table = [] {
    using P = GeometrySection;
    ParameterTable<P> t;
    t.add("type", &P::type)
        .keyword("enum", Json::array({"profiles", "cone_on_crown"}))
        .def("profiles")
        .describe(
            "profiles: wheel and rail profiles with a contact table; cone_on_crown: conical "
            "tread on a circular rail crown, linearised");
    t.section("cone_on_crown", &P::cone_on_crown, coneOnCrownParameters())
        .describe("conical tread on a circular rail crown (used when type is cone_on_crown)");
    Json profiles = geometry::wheelsetGeometrySchema(
        "the model's static wheel load (primary_suspension/preload_N plus half the "
        "wheelset's weight)");
    profiles["description"] = "wheel and rail profiles on the track (used when type is profiles)";
    t.other("profiles", profiles);
    return t;
  }();
  return table;
}

}  // namespace

const ParameterTable<ConeOnCrownParams>& coneOnCrownParameters() {
  static const ParameterTable<ConeOnCrownParams> table = [] {
    using P = ConeOnCrownParams;
    ParameterTable<P> t;
    t.add("nominal_radius_m", &P::nominal_radius_m)
        .above(0)
        .def(0.625)
        .unit("m")
        .describe("wheel rolling radius in the centred position");
    t.add("conicity", &P::conicity)
        .min(0)
        .max(0.5)
        .def(0.025)
        .describe("tread slope (1:40 = 0.025)");
    t.add("rail_crown_radius_m", &P::rail_crown_radius_m)
        .above(0)
        .def(0.3)
        .unit("m")
        .describe("radius of the rail head's crown");
    t.add("contact_half_spacing_m", &P::contact_half_spacing_m)
        .above(0)
        .def(0.75)
        .unit("m")
        .describe("lateral distance of each contact from the wheelset centre");
    t.add("wheel_transverse_radius_m", &P::wheel_transverse_radius_m)
        .def(0)
        .unit("m")
        .describe("0: straight cone; > 0 convex, < 0 hollow tread");
    return t;
  }();
  return table;
}

const ParameterTable<VehicleModel>& vehicleModelParameters() {
  static const ParameterTable<VehicleModel> table = [] {
    using P = VehicleModel;
    ParameterTable<P> t;
    t.other("title", {{"type", "string"}, {"description", "free text"}});
    t.other("description", {{"type", "string"}, {"description", "free text"}});
    t.section("wheelset", &P::wheelset, wheelsetParameters()).required();
    t.section("primary_suspension", &P::suspension, suspensionParameters()).required();
    t.section("sleeper", &P::sleeper, sleeperParameters()).required();
    t.section("rail_pads", &P::rail_pads, railPadParameters());
    t.section("material", [](P& v) -> P& { return v; }, materialParameters());
    t.add("gravity_m_per_s2", &P::gravity_m_per_s2)
        .min(0)
        .def(9.81)
        .unit("m/s^2")
        .describe("gravitational acceleration");
    t.other("wheel_rail_geometry", geometryParameters().schema());
    return t;
  }();
  return table;
}

double VehicleModel::staticWheelLoad() const {
  return suspension.preload_N + 0.5 * wheelset.mass_kg * gravity_m_per_s2;
}

Json vehicleModelSchema() {
  static const Json schema = vehicleModelParameters().schema();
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
  VehicleModel v = vehicleModelParameters().fill(m);
  v.material.shear_modulus_Pa = v.youngs_modulus_Pa / (2.0 * (1.0 + v.material.poisson_ratio));
  v.geometry_config = m["wheel_rail_geometry"];
  const GeometrySection g = geometryParameters().fill(v.geometry_config);
  if (g.type == "profiles") {
    // The elastic contact points of the table are those of this model's static wheel load.
    v.geometry = geometry::buildContactGeometry(v.geometry_config["profiles"],
                                                "/model/wheel_rail_geometry/profiles",
                                                v.staticWheelLoad());
    return v;
  }
  v.geometry = std::make_shared<ConeOnCrownGeometry>(g.cone_on_crown);
  return v;
}

}  // namespace polywear::model
