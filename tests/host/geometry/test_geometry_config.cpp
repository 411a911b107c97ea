// Unit tests of the wheelset-geometry section: its schema, cross-field checks, errors
// with JSON paths, and the builder.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/schema.h"
#include "geometry/geometry_config.h"
#include "support/test_support.h"

namespace polywear::geometry {
namespace {

std::string joinedMessages(const Diagnostics& d) {
  std::string s;
  for (const Diagnostic& x : d.items()) s += x.str() + "\n";
  return s;
}

TEST(WheelsetGeometrySchema, UsesOnlyTheSchemaLanguage) {
  Diagnostics diag;
  checkSchema(wheelsetGeometrySchema(), "", diag);
  EXPECT_TRUE(diag.empty()) << joinedMessages(diag);
}

TEST(WheelsetGeometrySchema, EveryNumberHasUnitDefaultAndRange) {
  // Walks the schema: each number key must carry unit, default, a range and a
  // description, and dimensional keys their unit in the name.
  std::function<void(const Json&, const std::string&)> walk = [&](const Json& s,
                                                                  const std::string& path) {
    if (!s.contains("properties")) return;
    for (const auto& [k, sub] : s["properties"].items()) {
      const std::string p = path + "/" + k;
      const std::string type =
          sub.contains("type") && sub["type"].is_string() ? sub["type"].get<std::string>() : "";
      if (type == "number" || type == "integer") {
        EXPECT_TRUE(sub.contains("default")) << p;
        EXPECT_FALSE(describeRange(sub).empty()) << p;
        EXPECT_TRUE(sub.contains("description")) << p;
        if (type == "number") {
          EXPECT_TRUE(sub.contains("unit")) << p;
        }
      }
      if (type == "object") walk(sub, p);
    }
  };
  walk(wheelsetGeometrySchema(), "");
}

TEST(WheelsetGeometrySchema, FillsDefaults) {
  Json g = Json::object();
  Diagnostics diag;
  validateSchema(wheelsetGeometrySchema(), g, "/wheelset_geometry", diag, SchemaContext{});
  ASSERT_TRUE(diag.empty()) << joinedMessages(diag);
  EXPECT_EQ(g["gauge_m"], 1.435);
  EXPECT_EQ(g["flange_back_spacing_m"], 1.36);
  EXPECT_EQ(g["rail_inclination"], 0.025);
  EXPECT_EQ(g["wheel_profile"]["source"], "s1002");
  EXPECT_EQ(g["rail_profile"]["source"], "60e1");
  EXPECT_EQ(g["table"]["roll_points"], 11);
  EXPECT_EQ(g["contact_point"]["method"], "virtual_penetration");
  EXPECT_EQ(g["contact_point"]["virtual_penetration_factor"], 0.55);
  // The default is the static wheel load of the reference wheelset (METHOD §8).
  EXPECT_NEAR(g["contact_point"]["table_normal_load_N"].get<double>(), 105e3 + 0.5 * 3562.0 * 9.81,
              1e-6);
  EXPECT_FALSE(g.contains("right_wheel_profile"));
}

TEST(WheelsetGeometrySchema, ContactPointKeysAreRangeChecked) {
  Json g =
      Json::parse(R"({"contact_point": {"method": "centroid", "virtual_penetration_factor": 1.5,
                                             "table_normal_load_N": 0, "poisson_ratio": 0.5}})");
  Diagnostics diag;
  validateSchema(wheelsetGeometrySchema(), g, "/wheelset_geometry", diag, SchemaContext{});
  std::vector<std::string> where;
  for (const Diagnostic& d : diag.items()) where.push_back(d.where);
  std::sort(where.begin(), where.end());
  const std::vector<std::string> expected = {
      "/wheelset_geometry/contact_point/method", "/wheelset_geometry/contact_point/poisson_ratio",
      "/wheelset_geometry/contact_point/table_normal_load_N",
      "/wheelset_geometry/contact_point/virtual_penetration_factor"};
  EXPECT_EQ(where, expected) << joinedMessages(diag);
}

TEST(WheelsetGeometrySchema, MissingProfileFileNamesTheJsonPath) {
  Json g = Json::parse(R"({"rail_profile": {"source": "file", "file": "no/such/rail.prr"}})");
  Diagnostics diag;
  validateSchema(wheelsetGeometrySchema(), g, "/wheelset_geometry", diag, SchemaContext{});
  ASSERT_EQ(diag.size(), 1u);
  EXPECT_EQ(diag.items()[0].where, "/wheelset_geometry/rail_profile/file");
  EXPECT_NE(diag.items()[0].message.find("no/such/rail.prr"), std::string::npos);
}

TEST(WheelsetGeometryBuild, MissingProfileFileIsAnInputErrorWithTheJsonPath) {
  const Json g =
      Json::parse(R"({"wheel_profile": {"source": "file", "file": "/no/such/wheel.prw"}})");
  try {
    buildContactGeometry(g, "/model/wheelset_geometry");
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.items().empty());
    EXPECT_EQ(e.items()[0].where, "/model/wheelset_geometry/wheel_profile/file");
  }
}

TEST(WheelsetGeometryBuild, SourceFileNeedsAFileAndOtherSourcesRefuseOne) {
  Diagnostics diag;
  checkWheelsetGeometry(Json::parse(R"({"wheel_profile": {"source": "file"},
                                        "rail_profile": {"source": "60e1", "file": "x.prr"}})"),
                        "/g", diag);
  ASSERT_EQ(diag.size(), 2u) << joinedMessages(diag);
  EXPECT_EQ(diag.items()[0].where, "/g/wheel_profile");
  EXPECT_EQ(diag.items()[1].where, "/g/rail_profile/file");
}

TEST(WheelsetGeometryBuild, BadProfileFileNamesFileLineAndJsonPath) {
  test::TempDir dir("geomcfg");
  test::writeFile(dir / "w.txt", "-20 0.4\n-10 0.1\n0 0\n-5 0\n20 -0.6\n");
  Json g = Json::object();
  g["wheel_profile"] = {{"source", "file"}, {"file", (dir / "w.txt").string()}};
  Diagnostics diag;
  checkWheelsetGeometry(g, "/g", diag);
  ASSERT_EQ(diag.size(), 1u);
  EXPECT_EQ(diag.items()[0].where, (dir / "w.txt").string() + ":4");
  EXPECT_NE(diag.items()[0].message.find("/g/wheel_profile"), std::string::npos);
}

TEST(WheelsetGeometryBuild, BuildsFromAHandWrittenSection) {
  const Json g = Json::parse(R"({"nominal_wheel_radius_m": 0.46,
    "rail_profile": {"source": "file", "file": ")" +
                             (test::modelsDir() / "profiles" / "MBench_UIC60_v3.prr").string() +
                             R"(", "inclined_in_file": true},
    "table": {"lateral_shift_max_m": 0.002, "roll_points": 3}})");
  const std::unique_ptr<ContactGeometry> geom = buildContactGeometry(g);
  ASSERT_TRUE(geom);
  EXPECT_NEAR(geom->centredRollingRadius(), 0.46, 1e-3);
  EXPECT_NEAR(geom->contactSpacing(), 1.5, 0.02);
}

TEST(WheelsetGeometryBuild, ContactPointSectionReachesTheSetUp) {
  const Json g = Json::parse(R"({"contact_point": {"method": "rigid", "table_normal_load_N": 2e4,
    "virtual_penetration_factor": 0.6, "youngs_modulus_Pa": 2e11, "poisson_ratio": 0.3}})");
  Json resolved = g;
  Diagnostics diag;
  validateSchema(wheelsetGeometrySchema(), resolved, "/g", diag, SchemaContext{});
  ASSERT_TRUE(diag.empty()) << joinedMessages(diag);
  const WheelsetGeometrySetup s = makeWheelsetGeometrySetup(resolved, "/g");
  EXPECT_EQ(s.elastic.table_contact_point, TableContactPoint::Rigid);
  EXPECT_EQ(s.elastic.table_normal_load_N, 2e4);
  EXPECT_EQ(s.elastic.options.reduction_factor, 0.6);
  EXPECT_EQ(s.elastic.options.youngs_modulus_Pa, 2e11);
  EXPECT_EQ(s.elastic.options.poisson_ratio, 0.3);
}

}  // namespace
}  // namespace polywear::geometry
