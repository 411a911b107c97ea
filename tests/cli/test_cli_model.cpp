// The command line with the wheelset model: bad model files exit 2 with the JSON path,
// a run that loses contact exits 3 and keeps what it recorded.
#include <gtest/gtest.h>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

class CliModel : public ::testing::Test {
 protected:
  test::TempDir dir{"climodel"};
  const std::string fixtures =
      (test::buildDir() / "tests" / "host" / "model" / "fixture_plugins").string();
  test::CommandResult run(const Json& experiment) {
    test::writeFile(dir / "case.json", experiment.dump(2));
    return test::runPolywear({"run", (dir / "case.json").string(), "--out", (dir / "out").string(),
                              "--quiet", "--plugin-path", fixtures});
  }
  Json simulate(const Json& model) {
    return {{"type", "simulate"},
            {"model", model},
            {"contact", {{"plugin", "fixture_hertz_linear"}}},
            {"simulate", {{"duration_s", 0.05}}}};
  }
  Json referenceModel() {
    return readJsonFile(test::modelsDir() / "vehicles" / "reference_wheelset.json");
  }
};

TEST_F(CliModel, NegativeMassIsRefusedWithItsPath) {
  Json m = referenceModel();
  m["wheelset"]["mass_kg"] = -3562;
  m["sleeper"]["ballast_stiffness_vertical_N_per_m"] = 0;
  auto r = run(simulate(m));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/model/wheelset/mass_kg: got -3562 kg, allowed range (0, inf) kg"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("/model/sleeper/ballast_stiffness_vertical_N_per_m: got 0 N/m, allowed "
                       "range (0, inf) N/m"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(CliModel, MissingRequiredValueIsRefusedWithItsPath) {
  Json m = referenceModel();
  m["sleeper"].erase("mass_kg");
  auto r = run(simulate(m));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/model/sleeper: missing required key 'mass_kg' (number in kg"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(CliModel, AModelThatSetsTheTableLoadIsRefusedWithItsPath) {
  // Regression guard: the contact table is built at the model's static wheel load; the
  // key of earlier versions, which was silently replaced, is refused with the reason.
  Json m = referenceModel();
  m["wheel_rail_geometry"]["profiles"]["contact_point"] = {{"table_normal_load_N", 1e5}};
  auto r = run(simulate(m));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/model/wheel_rail_geometry/profiles/contact_point/table_normal_load_N: no "
                       "longer accepted: the contact table is built at the model's static wheel "
                       "load"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(CliModel, ModelFileThatDoesNotExist) {
  auto r = run(simulate("vehicles/no_such_wheelset.json"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/model: file not found: vehicles/no_such_wheelset.json"), std::string::npos)
      << r.err;
}

TEST_F(CliModel, ErrorsInsideAModelFileNameTheFile) {
  Json m = referenceModel();
  m["wheelset"]["mass_kilograms"] = 1;
  test::writeFile(dir / "my_wheelset.json", m.dump(2));
  auto r = run(simulate("my_wheelset.json"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/model/wheelset/mass_kilograms: unknown key"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("my_wheelset.json"), std::string::npos) << r.err;
}

TEST_F(CliModel, ContactLossExitsThreeAndKeepsTheRecord) {
  Json ex = simulate("vehicles/reference_wheelset.json");
  ex["simulate"]["duration_s"] = 0.5;
  ex["excitations"] = Json::array({{{"plugin", "oor"},
                                    {"params",
                                     {{"wheel", "both"},
                                      {"source", "harmonics"},
                                      {"harmonics", {{{"order", 20}, {"amplitude_um", 500}}}}}}}});
  auto r = run(ex);
  EXPECT_EQ(r.exit_status, 3) << r.err;
  EXPECT_NE(r.err.find("wheel lost contact at t = "), std::string::npos) << r.err;
  const Json summary = readJsonFile(dir / "out" / "summary.json");
  ASSERT_TRUE(summary["contact_loss"].is_object()) << summary.dump();
  EXPECT_GT(summary["contact_loss"]["time_s"].get<double>(), 0.0);
  EXPECT_GT(summary["samples"].get<int>(), 10);
  EXPECT_TRUE(fs::exists(dir / "out" / "time_histories.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "resolved.json"));
}

TEST_F(CliModel, SimulateWritesTimeHistoriesFiguresAndResolvedConfiguration) {
  Json ex = simulate("vehicles/reference_wheelset.json");
  ex["excitations"] = Json::array({{{"plugin", "oor"},
                                    {"params",
                                     {{"wheel", "both"},
                                      {"source", "harmonics"},
                                      {"harmonics", {{{"order", 10}, {"amplitude_um", 1}}}}}}}});
  auto r = run(ex);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const fs::path out = dir / "out";
  const std::string csv = test::readFile(out / "time_histories.csv");
  for (const char* col :
       {"time_s", "left_normal_force_N", "right_longitudinal_force_N", "left_creepage_spin_1_per_m",
        "left_semi_axis_a_m", "wheelset_vertical_m", "sleeper_vertical_m"})
    EXPECT_NE(csv.substr(0, csv.find('\n')).find(col), std::string::npos) << col;
  for (const char* fig :
       {"contact_forces.png", "creepages.png", "contact_patch.png", "body_motion.png"})
    EXPECT_TRUE(fs::exists(out / "figures" / fig)) << fig;
  const Json resolved = readJsonFile(out / "resolved.json");
  EXPECT_EQ(resolved["model"]["wheelset"]["mass_kg"], 3562);  // the model file is inlined
  EXPECT_EQ(resolved["integrator"]["method"], "rk_merson");   // defaults filled in
}

}  // namespace
}  // namespace polywear

namespace polywear {
namespace {

TEST_F(CliModel, TheSimulateExampleRuns) {
  auto r = test::runPolywear(
      {"run", (test::modelsDir() / "experiments" / "simulate_reference_70kmh.json").string(),
       "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const Json s = readJsonFile(dir / "out" / "summary.json");
  EXPECT_EQ(s["type"], "simulate");
  EXPECT_GT(s["samples"].get<int>(), 1000);
  // The measured-like OOR (48.5 µm peak to peak) makes the normal force fluctuate by kN.
  EXPECT_GT(s["statistics"]["left_normal_force_N"]["std"].get<double>(), 500.0);
  EXPECT_NEAR(s["statistics"]["left_normal_force_N"]["mean"].get<double>(), 122471.6,
              0.01 * 122471.6);
  EXPECT_TRUE(fs::exists(dir / "out" / "time_histories.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "figures" / "contact_forces.png"));
}

TEST_F(CliModel, UnknownPluginNameListsTheAvailableOnesAndWritesNothing) {
  Json ex = simulate("vehicles/reference_wheelset.json");
  ex["contact"] = {{"plugin", "hertz_fastsin"}};
  ex["excitations"] = Json::array({{{"plugin", "rail_harmonc"}}});
  auto r = run(ex);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(
      r.err.find(
          "/contact/plugin: unknown contact plug-in 'hertz_fastsin'; did you mean "
          "'hertz_fastsim'?; "
          "available: fixture_hertz_linear, hertz_fastsim, hertz_linear, hertz_polach, hertz_she"),
      std::string::npos)
      << r.err;
  EXPECT_NE(
      r.err.find("/excitations/0/plugin: unknown excitation plug-in 'rail_harmonc'; did you mean "
                 "'rail_harmonic'?"),
      std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace polywear
