// `polywear contact` with profiles: geometry and contact solved together.
#include <gtest/gtest.h>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {

TEST(ContactWithProfiles, ManchesterCaseSolvesGeometryAndContact) {
  auto r = test::runPolywear(
      {"contact",
       (test::modelsDir() / "contact" / "manchester_benchmark_centred_left_wheel.json").string(),
       "--json"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const Json j = Json::parse(r.out);
  // A 10 kN vertical load on a contact angle of about 1.4°: N = 10 kN / cos γ.
  EXPECT_NEAR(j["normal_force_N"].get<double>(), 10000.0, 0.02 * 10000.0);
  EXPECT_GT(j["normal_force_N"].get<double>(), 10000.0);
  ASSERT_TRUE(j.contains("geometry"));
  EXPECT_EQ(j["geometry"]["wheel"], "left");
  EXPECT_NEAR(j["geometry"]["rolling_radius_m"].get<double>(), 0.46, 0.002);
  EXPECT_NEAR(j["geometry"]["contact_lateral_position_m"].get<double>(), 0.752, 0.005);
  EXPECT_GT(j["semi_axes_m"]["a"].get<double>(), 0.0);
}

TEST(ContactWithProfiles, ProfilesNeedTheVerticalLoad) {
  test::TempDir dir("contact_profiles");
  Json c =
      readJsonFile(test::modelsDir() / "contact" / "manchester_benchmark_centred_left_wheel.json");
  c.erase("vertical_load_N");
  c["profiles"]["wheel_profile"]["file"] =
      (test::modelsDir() / "profiles" / "MBench_S1002_v3.prw").string();
  c["profiles"]["rail_profile"]["file"] =
      (test::modelsDir() / "profiles" / "MBench_UIC60_v3.prr").string();
  test::writeFile(dir / "case.json", c.dump(2));
  auto r = test::runPolywear({"contact", (dir / "case.json").string()});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("missing normal_force_N or penetration_m or vertical_load_N"),
            std::string::npos)
      << r.err;
}

TEST(ContactWithProfiles, TheTableLoadIsTheCasesVerticalLoad) {
  // Regression guard: the contact table is built at vertical_load_N, so the geometry's
  // table_normal_load_N of earlier versions is refused at its path, nothing solved.
  test::TempDir dir("contact_profiles");
  Json c =
      readJsonFile(test::modelsDir() / "contact" / "manchester_benchmark_centred_left_wheel.json");
  c["profiles"]["wheel_profile"]["file"] =
      (test::modelsDir() / "profiles" / "MBench_S1002_v3.prw").string();
  c["profiles"]["rail_profile"]["file"] =
      (test::modelsDir() / "profiles" / "MBench_UIC60_v3.prr").string();
  c["profiles"]["contact_point"]["table_normal_load_N"] = 2e4;
  test::writeFile(dir / "case.json", c.dump(2));
  auto r = test::runPolywear({"contact", (dir / "case.json").string()});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/profiles/contact_point/table_normal_load_N: no longer accepted: the "
                       "contact table is built at the case's vertical_load_N"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace polywear
