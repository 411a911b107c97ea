#include "geometry/geometry_config.h"

#include <cmath>
#include <filesystem>

#include "core/parameters.h"
#include "core/schema.h"
#include "geometry/profile_io.h"

namespace polywear::geometry {
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

/** The set-up's own members, reached from the section struct. **/
template <class M>
auto setupMember(M member) {
  return [member](WheelsetGeometrySection& g) -> auto& { return g.setup.*member; };
}

const ParameterTable<TableSpec>& tableParameters() {
  static const ParameterTable<TableSpec> table = [] {
    using P = TableSpec;
    ParameterTable<P> t("precomputed table that the dynamics interpolates");
    t.add("lateral_shift_max_m", &P::lateral_shift_max_m)
        .above(0)
        .max(0.05)
        .def(0.015)
        .unit("m")
        .describe("table covers lateral shifts ±this");
    t.add("lateral_shift_step_m", &P::lateral_shift_step_m)
        .above(0)
        .max(0.002)
        .def(1e-4)
        .unit("m")
        .describe("table step in lateral shift");
    t.add("roll_max_rad", &P::roll_max_rad)
        .above(0)
        .max(0.1)
        .def(0.01)
        .unit("rad")
        .describe("table covers rolls ±this");
    t.add("roll_points", &P::roll_points)
        .min(2)
        .max(101)
        .def(11)
        .describe("table points in roll");
    return t;
  }();
  return table;
}

const ParameterTable<ElasticContactSpec>& contactPointParameters() {
  static const ParameterTable<ElasticContactSpec> table = [] {
    using P = ElasticContactSpec;
    ParameterTable<P> t(
        "contact point the table gives the dynamics, and the elastic contact (virtual "
        "penetration, Kik & Piotrowski) that defines it");
    t.choice("method", &P::table_contact_point,
             {{"virtual_penetration", TableContactPoint::VirtualPenetration},
              {"rigid", TableContactPoint::Rigid}})
        .def("virtual_penetration")
        .describe(
            "virtual_penetration: pressure centre of the Kik-Piotrowski patch at "
            "table_normal_load_N (smooth in conformal contact); rigid: point of minimum gap. "
            "z_touch is the rigid touching height either way");
    t.add("table_normal_load_N", &P::table_normal_load_N)
        .above(0)
        .max(1e6)
        .def(122471.61)
        .unit("N")
        .describe(
            "normal load of the table's contact points; default: the static wheel load of the "
            "reference locomotive wheelset (105 kN preload + half of 3562 kg x 9.81 m/s^2)");
    t.add("virtual_penetration_factor", [](P& e) -> double& { return e.options.reduction_factor; })
        .min(0.3)
        .max(1)
        .def(kDefaultReductionFactor)
        .unit("1")
        .describe(
            "reduction factor: the contact region is where the rigid interpenetration exceeds "
            "(1 - this) x the approach");
    t.add("youngs_modulus_Pa", [](P& e) -> double& { return e.options.youngs_modulus_Pa; })
        .above(0)
        .max(1e12)
        .def(2.1e11)
        .unit("Pa")
        .describe("Young's modulus of wheel and rail (both alike)");
    t.add("poisson_ratio", [](P& e) -> double& { return e.options.poisson_ratio; })
        .min(0)
        .below(0.5)
        .def(0.28)
        .unit("1")
        .describe("Poisson's ratio of wheel and rail (both alike)");
    return t;
  }();
  return table;
}

ParameterTable<ProfileSource> makeProfileParameters(ProfileKind kind) {
  using P = ProfileSource;
  const bool wheel = kind == ProfileKind::Wheel;
  ParameterTable<P> t(wheel ? "wheel profile" : "rail profile");
  if (wheel)
    t.add("source", &P::source)
        .keyword("enum", Json::array({"s1002", "file"}))
        .def("s1002")
        .describe("s1002: generated EN 13715 S1002; file: read from 'file'");
  else
    t.add("source", &P::source)
        .keyword("enum", Json::array({"60e1", "file"}))
        .def("60e1")
        .describe("60e1: generated EN 13674-1 60E1 (UIC60) head; file: read from 'file'");
  t.add("file", &P::file)
      .keyword("format", "file")
      .keyword("minLength", 1)
      .describe(
          "profile file, with source 'file' (relative to the experiment file or models/)");
  t.choice("format", [](P& p) -> ProfileFormat& { return p.import.format; },
           {{"auto", ProfileFormat::Auto},
            {"text", ProfileFormat::Text},
            {"simpack", ProfileFormat::Simpack},
            {"miniprof", ProfileFormat::MiniProf}})
      .def("auto")
      .describe(
          "file format; auto: .prw/.prr Simpack, .ban/.whl MiniProf, else two-column text");
  t.choice("length_unit", [](P& p) -> LengthUnit& { return p.import.length_unit; },
           {{"mm", LengthUnit::Millimetre}, {"m", LengthUnit::Metre}})
      .def("mm")
      .describe("unit of text files (Simpack files carry their own, MiniProf files are mm)");
  t.add("origin_mm", [](P& p) -> std::array<double, 2>& { return p.import.origin_mm; })
      .keyword("minItems", 2)
      .keyword("maxItems", 2)
      .def(Json::array({0, 0}))
      .unit("mm")
      .describe(
          "file point (y, z) that becomes the profile origin: taping line of a wheel, head top "
          "of a rail");
  t.add("mirror", [](P& p) -> bool& { return p.import.mirror; })
      .def(false)
      .describe("negate y: for files whose y points to the track centre");
  t.choice("z_axis", [](P& p) -> bool& { return p.import.z_up; }, {{"down", false}, {"up", true}})
      .def("down")
      .describe(
          "direction of the file's z axis (profiles use z down: rail depth, wheel radius "
          "increase)");
  t.convert<double>("smoothing_length_mm",
                    [](P& p) -> double& { return p.import.smoothing_length_m; },
                    [](double mm) { return 1e-3 * mm; })
      .min(0)
      .max(20)
      .def(0)
      .unit("mm")
      .describe("cubic smoothing spline: waves of length 2π·this are halved (0: interpolate)");
  if (wheel)
    t.add("flange_back_to_taping_line_m", &P::flange_back_to_taping_line_m)
        .min(0.03)
        .max(0.12)
        .def(0.07)
        .unit("m")
        .describe("lateral distance from the flange back to the profile origin (taping line)");
  else
    t.add("inclined_in_file", &P::inclined_in_file)
        .def(false)
        .describe("the file's rail is already inclined: rail_inclination is not applied to it");
  return t;
}

/** The right side's profile: the same keys, and it may be left out. **/
ParameterTable<ProfileSource> rightProfileParameters(ProfileKind kind) {
  ParameterTable<ProfileSource> t = makeProfileParameters(kind);
  t.describe(std::string(kind == ProfileKind::Wheel ? "wheel" : "rail") +
             " profile of the right side (default: the left one's)");
  return t;
}

void checkProfileSection(const Json& p, ProfileKind kind, const std::string& path,
                         Diagnostics& diag) {
  const ProfileSource src = profileSourceParameters(kind).fill(p);
  if (src.source == "file") {
    if (!p.contains("file")) {
      diag.add(path, "missing required key 'file' (source is 'file')");
      return;
    }
    const fs::path file = src.file;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
      diag.add(path + "/file", "file not found: " + file.string());
      return;
    }
    try {
      readProfile(file, kind, src.import);
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.items())
        diag.add(d.where, d.message + " (profile of " + path + ")");
    }
  } else if (p.contains("file")) {
    diag.add(path + "/file", "only used with source 'file' (source is '" + src.source + "')");
  }
}

}  // namespace

const ParameterTable<ProfileSource>& profileSourceParameters(ProfileKind kind) {
  static const ParameterTable<ProfileSource> wheel = makeProfileParameters(ProfileKind::Wheel),
                                             rail = makeProfileParameters(ProfileKind::Rail);
  return kind == ProfileKind::Wheel ? wheel : rail;
}

const ParameterTable<WheelsetGeometrySection>& wheelsetGeometryParameters() {
  static const ParameterTable<WheelsetGeometrySection> table = [] {
    using P = WheelsetGeometrySetup;
    using G = WheelsetGeometrySection;
    ParameterTable<G> t("wheelset on a track: wheel and rail profiles and their placement");
    t.add("gauge_m", setupMember(&P::gauge_m))
        .min(0.6)
        .max(2.0)
        .def(1.435)
        .unit("m")
        .describe("track gauge between the gauge faces, gauge_depth_m below the rail tops");
    t.add("gauge_depth_m", setupMember(&P::gauge_depth_m))
        .min(0.005)
        .max(0.025)
        .def(0.014)
        .unit("m")
        .describe("depth below the rail top at which the gauge is measured");
    t.add("flange_back_spacing_m", setupMember(&P::flange_back_spacing_m))
        .min(0.5)
        .max(2.0)
        .def(1.36)
        .unit("m")
        .describe("distance between the inner faces (flange backs) of the wheels");
    t.add("nominal_wheel_radius_m", setupMember(&P::nominal_radius_m))
        .min(0.15)
        .max(1.0)
        .def(0.625)
        .unit("m")
        .describe("wheel radius at the taping line (profile origin)");
    t.add("rail_inclination", &G::rail_inclination)
        .min(0)
        .max(0.1)
        .def(0.025)
        .unit("1")
        .describe(
            "rail cant as a slope, head towards the track centre: 0.025 = 1:40, 0.05 = 1:20, 0 "
            "upright");
    t.add("two_point_tolerance_m", setupMember(&P::two_point_tolerance_m))
        .min(0)
        .max(0.005)
        .def(1e-4)
        .unit("m")
        .describe(
            "a second contact candidate within this vertical gap is reported as two-point "
            "contact");
    t.add("search_step_m", setupMember(&P::search_step_m))
        .above(0)
        .max(0.001)
        .def(1e-4)
        .unit("m")
        .describe("sampling of the wheel profile before the Newton refinement of the contact point");
    t.convert<double>("max_contact_angle_deg", setupMember(&P::max_surface_slope),
                      [](double deg) { return std::tan(deg * kPi / 180.0); })
        .min(45)
        .max(89)
        .def(80)
        .unit("deg")
        .describe("profile parts steeper than this cannot carry contact and are cut off");
    t.section("table", setupMember(&P::table), tableParameters());
    t.section("contact_point", setupMember(&P::elastic), contactPointParameters());
    t.section("wheel_profile", &G::wheel_profile, profileSourceParameters(ProfileKind::Wheel));
    t.section("rail_profile", &G::rail_profile, profileSourceParameters(ProfileKind::Rail));
    t.optionalSection("right_wheel_profile", &G::right_wheel_profile,
                      rightProfileParameters(ProfileKind::Wheel));
    t.optionalSection("right_rail_profile", &G::right_rail_profile,
                      rightProfileParameters(ProfileKind::Rail));
    return t;
  }();
  return table;
}

Json wheelsetGeometrySchema(const std::string& table_load) {
  Json s = wheelsetGeometryParameters().schema();
  if (!table_load.empty())
    s["properties"]["contact_point"]["properties"]["table_normal_load_N"] = {
        {"x-removed", "the contact table is built at " + table_load + "; remove this key"}};
  return s;
}

void checkWheelsetGeometry(const Json& section, const std::string& path, Diagnostics& diag) {
  if (section.contains("wheel_profile"))
    checkProfileSection(section["wheel_profile"], ProfileKind::Wheel, path + "/wheel_profile",
                        diag);
  if (section.contains("rail_profile"))
    checkProfileSection(section["rail_profile"], ProfileKind::Rail, path + "/rail_profile", diag);
  if (section.contains("right_wheel_profile"))
    checkProfileSection(section["right_wheel_profile"], ProfileKind::Wheel,
                        path + "/right_wheel_profile", diag);
  if (section.contains("right_rail_profile"))
    checkProfileSection(section["right_rail_profile"], ProfileKind::Rail,
                        path + "/right_rail_profile", diag);
  if (section.contains("table")) {
    const Json& t = section["table"];
    if (t.contains("lateral_shift_max_m") && t.contains("lateral_shift_step_m") &&
        t["lateral_shift_step_m"].get<double>() > t["lateral_shift_max_m"].get<double>())
      diag.add(path + "/table/lateral_shift_step_m",
               "must be <= lateral_shift_max_m (" + t["lateral_shift_max_m"].dump() + "), got " +
                   t["lateral_shift_step_m"].dump());
  }
}

namespace {

Profile loadProfileFrom(const ProfileSource& p, bool file_given, ProfileKind kind,
                        double inclination, const std::string& path) {
  Profile profile;
  bool inclined = false;
  if (p.source == "s1002") {
    profile = makeS1002Wheel();
  } else if (p.source == "60e1") {
    profile = make60E1Rail();
  } else {
    if (!file_given)
      throw InputError("", {{path, "missing required key 'file' (source is 'file')"}});
    const fs::path file = p.file;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
      throw InputError("", {{path + "/file", "file not found: " + file.string()}});
    try {
      profile = readProfile(file, kind, p.import);
    } catch (const InputError& e) {
      throw InputError("invalid profile file at " + path + "/file:", e.items());
    }
    inclined = p.inclined_in_file;
  }
  if (kind == ProfileKind::Rail && !inclined && inclination > 0.0)
    profile = profile.calcInclined(inclination);
  return profile;
}

}  // namespace

Profile loadProfile(const Json& p, ProfileKind kind, double inclination, const std::string& path) {
  return loadProfileFrom(profileSourceParameters(kind).fill(p), p.contains("file"), kind,
                         inclination, path);
}

WheelsetGeometrySetup makeWheelsetGeometrySetup(const Json& g, const std::string& path) {
  const WheelsetGeometrySection d = wheelsetGeometryParameters().fill(g);
  WheelsetGeometrySetup s = d.setup;
  const double incl = d.rail_inclination;
  const auto load = [&](const ProfileSource& p, ProfileKind kind, const char* key) {
    return loadProfileFrom(p, g.contains(key) && g[key].contains("file"), kind, incl,
                           path + "/" + key);
  };
  s.wheels[0] = load(d.wheel_profile, ProfileKind::Wheel, "wheel_profile");
  s.rails[0] = load(d.rail_profile, ProfileKind::Rail, "rail_profile");
  s.wheels[1] = d.right_wheel_profile
                    ? load(*d.right_wheel_profile, ProfileKind::Wheel, "right_wheel_profile")
                    : s.wheels[0];
  s.rails[1] = d.right_rail_profile
                   ? load(*d.right_rail_profile, ProfileKind::Rail, "right_rail_profile")
                   : s.rails[0];
  s.flange_back_to_taping_line_m[0] = d.wheel_profile.flange_back_to_taping_line_m;
  s.flange_back_to_taping_line_m[1] = d.right_wheel_profile
                                          ? d.right_wheel_profile->flange_back_to_taping_line_m
                                          : s.flange_back_to_taping_line_m[0];
  return s;
}

WheelsetGeometrySetup defaultWheelsetGeometrySetup() {
  return makeWheelsetGeometrySetup(Json::object(), "/wheelset_geometry");
}

std::unique_ptr<WheelsetGeometry> buildWheelsetGeometry(const Json& section,
                                                        const std::string& path,
                                                        std::optional<double> table_normal_load_N) {
  Json g = section;
  Diagnostics diag;
  SchemaContext ctx;
  ctx.search_dirs.push_back(fs::current_path());
  validateSchema(wheelsetGeometrySchema(), g, path, diag, ctx);
  if (diag.empty()) checkWheelsetGeometry(g, path, diag);
  diag.throwIfAny("invalid wheelset geometry:");
  WheelsetGeometrySetup setup = makeWheelsetGeometrySetup(g, path);
  if (table_normal_load_N) setup.elastic.table_normal_load_N = *table_normal_load_N;
  try {
    return std::make_unique<WheelsetGeometry>(setup);
  } catch (const std::invalid_argument& e) {
    throw InputError("", {{path, e.what()}});
  }
}

std::unique_ptr<ContactGeometry> buildContactGeometry(const Json& resolved_section,
                                                      const std::string& path,
                                                      std::optional<double> table_normal_load_N) {
  return buildWheelsetGeometry(resolved_section, path, table_normal_load_N);
}

}  // namespace polywear::geometry
