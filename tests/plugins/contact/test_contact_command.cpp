// `polywear contact CASE.json [--json] [--fields DIR]`: the output of every contact
// plug-in, the patch fields, and wrong cases, which exit 2 with the JSON path and the
// allowed range and write nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/json_io.h"
#include "polywear/mechanics/hertz.h"
#include "polywear/mechanics/kalker.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

/** The reference wheel (rolling radius 0.46 m) on a rail with a 300 mm crown. **/
Json referenceCase(const std::string& plugin) {
  Json c = Json::parse(R"({
    "title": "reference wheel on rail",
    "speed_m_s": 20,
    "normal_force_N": 1e5,
    "curvatures_1_per_m": {"wheel_rolling": 2.173913043478261, "rail_transverse": 3.3333333333333335},
    "creepage": {"longitudinal": 1e-3, "lateral": -5e-4, "spin_1_per_m": 0.2}
  })");
  c["contact"] = {{"plugin", plugin}};
  return c;
}

class ContactCommand : public ::testing::Test {
 protected:
  test::TempDir dir{"contact"};
  test::CommandResult run(const Json& c, std::vector<std::string> extra = {}) {
    test::writeFile(dir / "case.json", dumpJson(c));
    std::vector<std::string> args = {"contact", (dir / "case.json").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::runPolywear(args);
  }
  /** Runs a wrong case: exit 2, the message on stderr, nothing on stdout or disk. **/
  void expectRefused(const Json& c, const std::string& message) {
    const test::CommandResult r = run(c, {"--json", "--fields", (dir / "fields").string()});
    EXPECT_EQ(r.exit_status, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos)
        << "expected: " << message << "\ngot: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(dir / "fields"));
  }
};

TEST_F(ContactCommand, ListedInHelp) {
  const test::CommandResult h = test::runPolywear({"--help"});
  EXPECT_NE(h.out.find("contact"), std::string::npos);
  const test::CommandResult c = test::runPolywear({"contact", "--help"});
  EXPECT_EQ(c.exit_status, 0);
  EXPECT_NE(c.out.find("--fields"), std::string::npos);
  EXPECT_NE(c.out.find("curvatures_1_per_m"), std::string::npos);
}

TEST_F(ContactCommand, AllFourPluginsSolveTheReferenceCase) {
  const Json c = referenceCase("hertz_linear");
  Curvatures k;
  k.wheel_rolling_1_per_m = c["curvatures_1_per_m"]["wheel_rolling"];
  k.rail_transverse_1_per_m = c["curvatures_1_per_m"]["rail_transverse"];
  const double E = 2.0 * 8.2e10 * 1.28;
  const mechanics::HertzContact h = mechanics::calcHertzFromForce(k, 1e5, E, 0.28);
  const mechanics::KalkerCoefficients kc = mechanics::calcKalkerCoefficients(h.a_m, h.b_m, 0.28);
  for (const char* plugin : {"hertz_fastsim", "hertz_linear", "hertz_polach", "hertz_she"}) {
    const test::CommandResult r = run(referenceCase(plugin), {"--json"});
    ASSERT_EQ(r.exit_status, 0) << plugin << ": " << r.err;
    const Json out = Json::parse(r.out);
    EXPECT_EQ(out["plugin"], plugin);
    // The normal problem is the shared Hertz solution (JSON carries doubles exactly).
    EXPECT_DOUBLE_EQ(out["semi_axes_m"]["a"].get<double>(), h.a_m) << plugin;
    EXPECT_DOUBLE_EQ(out["semi_axes_m"]["b"].get<double>(), h.b_m) << plugin;
    EXPECT_NEAR(out["max_pressure_Pa"].get<double>(), h.max_pressure_Pa, 1e-6 * h.max_pressure_Pa)
        << plugin;
    EXPECT_EQ(out["normal_force_N"].get<double>(), 1e5) << plugin;
    EXPECT_NEAR(out["kalker"]["C11"].get<double>(), kc.c11, 1e-12) << plugin;
    EXPECT_NEAR(out["kalker"]["C22"].get<double>(), kc.c22, 1e-12) << plugin;
    EXPECT_NEAR(out["kalker"]["C23"].get<double>(), kc.c23, 1e-12) << plugin;
    // Kalker's sign convention: ξ > 0 gives Fx < 0; η < 0 outweighs the spin term here.
    EXPECT_LT(out["force_N"]["longitudinal"].get<double>(), 0.0) << plugin;
    const double fx = out["force_N"]["longitudinal"], fy = out["force_N"]["lateral"];
    EXPECT_LE(std::hypot(fx, fy), 0.3 * 1e5 * (1.0 + 1e-12)) << plugin;
    const double slip = out["slip_area_fraction"];
    EXPECT_GE(slip, 0.0) << plugin;
    EXPECT_LE(slip, 1.0) << plugin;
    EXPECT_GT(out["frictional_power_W"].get<double>(), 0.0) << plugin;
    if (std::string(plugin) == "hertz_polach")
      EXPECT_TRUE(out["spin_moment_Nm"].is_null()) << "Polach's method has no spin moment";
    else
      EXPECT_TRUE(out["spin_moment_Nm"].is_number()) << plugin;
  }
}

TEST_F(ContactCommand, LinearForceMatchesKalkersFormula) {
  Json c = referenceCase("hertz_linear");
  c["semi_axes_m"] = {{"a", 6e-3}, {"b", 4e-3}};
  c.erase("curvatures_1_per_m");
  c["creepage"] = {{"longitudinal", 1e-4}};
  const test::CommandResult r = run(c, {"--json"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const Json out = Json::parse(r.out);
  const mechanics::KalkerCoefficients k = mechanics::calcKalkerCoefficients(6e-3, 4e-3, 0.28);
  EXPECT_NEAR(out["force_N"]["longitudinal"].get<double>(), -8.2e10 * 6e-3 * 4e-3 * k.c11 * 1e-4,
              1e-9);
  EXPECT_EQ(out["force_N"]["lateral"].get<double>(), 0.0);
}

TEST_F(ContactCommand, PenetrationGivesTheSameContactAsItsForce) {
  const test::CommandResult f = run(referenceCase("hertz_she"), {"--json"});
  ASSERT_EQ(f.exit_status, 0) << f.err;
  const Json by_force = Json::parse(f.out);
  Json c = referenceCase("hertz_she");
  c.erase("normal_force_N");
  c["penetration_m"] = by_force["penetration_m"];
  const test::CommandResult p = run(c, {"--json"});
  ASSERT_EQ(p.exit_status, 0) << p.err;
  EXPECT_NEAR(Json::parse(p.out)["normal_force_N"].get<double>(), 1e5, 1e-7);
}

TEST_F(ContactCommand, TextOutputNamesEveryQuantity) {
  const test::CommandResult r = run(referenceCase("hertz_polach"));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* key :
       {"normal_force_N", "penetration_m", "semi_axis_a_m", "semi_axis_b_m", "max_pressure_Pa",
        "force_longitudinal_N", "force_lateral_N", "spin_moment_Nm", "kalker_C11", "kalker_C22",
        "kalker_C23", "slip_area_fraction", "frictional_power_W"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  EXPECT_NE(r.out.find("n/a"), std::string::npos) << "the spin moment Polach does not compute";
}

TEST_F(ContactCommand, FieldsAsCsvAndFigure) {
  Json c = referenceCase("hertz_fastsim");
  c["contact"]["params"] = {{"nx", 12}, {"ny", 8}};
  const fs::path out = dir / "fields";
  const test::CommandResult r = run(c, {"--fields", out.string()});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "patch_fields.csv"));
  EXPECT_TRUE(fs::exists(out / "contact.json"));
  EXPECT_TRUE(fs::exists(out / "figures" / "patch_fields.gp"));
  EXPECT_TRUE(fs::exists(out / "figures" / "patch_fields.png")) << r.err;
  std::ifstream csv(out / "patch_fields.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "x_m,y_m,area_m2,pressure_Pa,traction_x_Pa,traction_y_Pa,slip_velocity_x_m_s,slip_"
            "velocity_y_m_s,"
            "slipping");
  std::size_t rows = 0;
  double N = 0.0, Fx = 0.0;
  for (std::string line; std::getline(csv, line);) {
    std::stringstream ss(line);
    double v[9];
    char comma;
    ss >> v[0];
    for (int i = 1; i < 9; ++i) ss >> comma >> v[i];
    N += v[3] * v[2];
    Fx += v[4] * v[2];
    ++rows;
  }
  EXPECT_EQ(rows, 12u * 8u);
  // CSV numbers carry 10 significant digits.
  EXPECT_NEAR(N / 1e5, 1.0, 1e-8);
  const Json report = readJsonFile(out / "contact.json");
  EXPECT_NEAR(Fx / report["force_N"]["longitudinal"].get<double>(), 1.0, 1e-8);
}

TEST_F(ContactCommand, FieldsNeedAModelWithFields) {
  expectRefused(referenceCase("hertz_linear"),
                "--fields: plug-in 'hertz_linear' has no patch solution");
}

TEST_F(ContactCommand, NegativeLoad) {
  Json c = referenceCase("hertz_fastsim");
  c["normal_force_N"] = -1e3;
  expectRefused(c, "/normal_force_N: got -1000 N, allowed range (0, inf) N");
  c["normal_force_N"] = 0;
  expectRefused(c, "/normal_force_N: got 0 N, allowed range (0, inf) N");
}

TEST_F(ContactCommand, FrictionCoefficientMustBePositive) {
  Json c = referenceCase("hertz_linear");
  c["material"] = {{"friction_coefficient", 0.0}};
  expectRefused(c, "/material/friction_coefficient: got 0, allowed range (0, inf)");
  c["material"] = {{"friction_coefficient", -0.2}};
  expectRefused(c, "/material/friction_coefficient: got -0.2, allowed range (0, inf)");
}

TEST_F(ContactCommand, PoissonRatioInItsRange) {
  Json c = referenceCase("hertz_she");
  c["material"] = {{"poisson_ratio", 0.5}};
  expectRefused(c, "/material/poisson_ratio: got 0.5, allowed range [0, 0.5)");
  c["material"] = {{"poisson_ratio", -0.1}};
  expectRefused(c, "/material/poisson_ratio: got -0.1, allowed range [0, 0.5)");
}

TEST_F(ContactCommand, SemiAxesMustBePositive) {
  Json c = referenceCase("hertz_polach");
  c.erase("curvatures_1_per_m");
  c["semi_axes_m"] = {{"a", 0.0}, {"b", -4e-3}};
  expectRefused(c, "/semi_axes_m/a: got 0 m, allowed range (0, inf) m");
  expectRefused(c, "/semi_axes_m/b: got -0.004 m, allowed range (0, inf) m");
}

TEST_F(ContactCommand, ExactlyOneOfForceAndPenetration) {
  Json both = referenceCase("hertz_fastsim");
  both["penetration_m"] = 1e-4;
  expectRefused(both,
                "/penetration_m: give exactly one of normal_force_N, penetration_m, "
                "vertical_load_N, got normal_force_N "
                "and penetration_m");
  Json neither = referenceCase("hertz_fastsim");
  neither.erase("normal_force_N");
  expectRefused(
      neither,
      "/: missing normal_force_N or penetration_m or vertical_load_N: give exactly one "
      "(normal_force_N in range "
      "(0, inf) N; or penetration_m in range (0, inf) m; or vertical_load_N in range (0, inf) N)");
}

TEST_F(ContactCommand, ShapeAndLoadCombinations) {
  Json both = referenceCase("hertz_linear");
  both["semi_axes_m"] = {{"a", 6e-3}, {"b", 4e-3}};
  expectRefused(both, "/semi_axes_m: give exactly one of curvatures_1_per_m, semi_axes_m");
  Json neither = referenceCase("hertz_linear");
  neither.erase("curvatures_1_per_m");
  expectRefused(neither, "/: missing curvatures_1_per_m or semi_axes_m");
  Json pen = referenceCase("hertz_linear");
  pen.erase("curvatures_1_per_m");
  pen.erase("normal_force_N");
  pen["semi_axes_m"] = {{"a", 6e-3}, {"b", 4e-3}};
  pen["penetration_m"] = 1e-4;
  expectRefused(pen, "/penetration_m: cannot be combined with semi_axes_m");
  Json flat = referenceCase("hertz_linear");
  flat["curvatures_1_per_m"] = {{"wheel_rolling", 2.0}};
  expectRefused(
      flat, "/curvatures_1_per_m: Hertz theory needs relative curvatures > 0 in both directions");
}

TEST_F(ContactCommand, PluginSectionIsValidatedByThePlugin) {
  Json c = referenceCase("hertz_fastsim");
  c["contact"]["params"] = {{"nx", 0}};
  expectRefused(c, "/contact/params/nx: got 0 elements, allowed range [1, 400] elements");
  Json typo = referenceCase("hertz_fastsm");
  expectRefused(
      typo,
      "/contact/plugin: unknown contact plug-in 'hertz_fastsm'; did you mean 'hertz_fastsim'?");
  Json polach = referenceCase("hertz_polach");
  polach["contact"]["params"] = {{"k_A", 0.2}};
  expectRefused(polach, "k_S must be <= k_A");
}

TEST_F(ContactCommand, UnknownKeysAndMissingFile) {
  Json c = referenceCase("hertz_fastsim");
  c["creepage"]["longitudinl"] = 1e-3;
  expectRefused(c, "/creepage/longitudinl: unknown key; did you mean 'longitudinal'?");
  const test::CommandResult r = test::runPolywear({"contact", (dir / "nope.json").string()});
  EXPECT_EQ(r.exit_status, 2);
}

}  // namespace
}  // namespace polywear
