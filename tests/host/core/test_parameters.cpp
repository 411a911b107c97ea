// Unit tests of the section declarations (core/parameters.h): the schema they give, the
// filling of the struct from a section and from the defaults, conversions, choices,
// nested and optional sections, and removed keys.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/parameters.h"
#include "core/schema.h"

namespace polywear {
namespace {

constexpr double kPi = 3.14159265358979323846;

enum class Shape { Round, Square };

struct Inner {
  int count{};
};

struct Section {
  double length_m{};
  double slope{};
  bool on{};
  std::string name;
  Shape shape{};
  std::array<double, 2> point_mm{};
  Inner inner;
  std::optional<Inner> extra;
  double nested_value{};
};

ParameterTable<Inner> innerTable() {
  ParameterTable<Inner> t("inner part");
  t.add("count", &Inner::count).min(1).max(10).def(3).describe("how many");
  return t;
}

ParameterTable<Section> table() {
  ParameterTable<Section> t;
  t.add("length_m", &Section::length_m).above(0).unit("m").describe("a length").required();
  t.convert<double>("angle_deg", &Section::slope, [](double deg) { return std::tan(deg * kPi / 180.0); })
      .min(0)
      .max(80)
      .def(45)
      .unit("deg")
      .describe("an angle, kept as its slope");
  t.add("on", &Section::on).def(true).describe("a switch");
  t.add("name", &Section::name).def("first").describe("a name");
  t.choice("shape", &Section::shape, {{"round", Shape::Round}, {"square", Shape::Square}})
      .def("square")
      .describe("a shape");
  t.add("point_mm", &Section::point_mm)
      .keyword("minItems", 2)
      .keyword("maxItems", 2)
      .def(Json::array({1, 2}))
      .unit("mm")
      .describe("a point");
  t.section("inner", &Section::inner, innerTable());
  t.optionalSection("extra", &Section::extra, innerTable());
  t.add("nested_value", [](Section& s) -> double& { return s.nested_value; })
      .def(0.5)
      .unit("1")
      .describe("through an accessor");
  t.other("plugin", {{"type", "object"}, {"x-plugin", "wear"}});
  t.removed("old_key", "use length_m instead");
  return t;
}

TEST(Parameters, TheSchemaCarriesEveryDeclaredProperty) {
  const Json s = table().schema();
  Diagnostics d;
  checkSchema(s, "", d);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(s["required"], Json::array({"length_m"}));
  const Json& p = s["properties"];
  EXPECT_EQ(p["length_m"]["type"], "number");
  EXPECT_EQ(p["length_m"]["exclusiveMinimum"], 0.0);
  EXPECT_EQ(p["length_m"]["unit"], "m");
  EXPECT_FALSE(p["length_m"].contains("default"));
  EXPECT_EQ(p["angle_deg"]["default"], 45);
  EXPECT_EQ(p["on"]["type"], "boolean");
  EXPECT_EQ(p["name"]["type"], "string");
  EXPECT_EQ(p["shape"]["enum"], Json::array({"round", "square"}));
  EXPECT_EQ(p["point_mm"]["type"], "array");
  EXPECT_EQ(p["point_mm"]["items"]["type"], "number");
  EXPECT_EQ(p["inner"]["properties"]["count"]["type"], "integer");
  EXPECT_EQ(p["inner"]["description"], "inner part");
  EXPECT_TRUE(p["extra"]["x-optional"].get<bool>());
  EXPECT_EQ(p["plugin"]["x-plugin"], "wear");
  // Declaration order is property order (it is the order defaults enter a resolved file).
  std::vector<std::string> keys;
  for (const auto& [k, v] : p.items()) keys.push_back(k);
  EXPECT_EQ(keys.front(), "length_m");
  EXPECT_EQ(keys.back(), "old_key");
}

TEST(Parameters, FillTakesGivenValuesAndDefaultsOtherwise) {
  const Section s = table().fill(Json{{"length_m", 2.5}, {"angle_deg", 0}, {"shape", "round"},
                                      {"extra", {{"count", 7}}}});
  EXPECT_EQ(s.length_m, 2.5);
  EXPECT_EQ(s.slope, 0.0);
  EXPECT_EQ(s.shape, Shape::Round);
  EXPECT_TRUE(s.on);  // defaults where the key is absent
  EXPECT_EQ(s.name, "first");
  EXPECT_EQ(s.point_mm[1], 2.0);
  EXPECT_EQ(s.inner.count, 3);  // a section left out gets its table's defaults
  ASSERT_TRUE(s.extra.has_value());
  EXPECT_EQ(s.extra->count, 7);
  EXPECT_EQ(s.nested_value, 0.5);
}

TEST(Parameters, DefaultsConvertOnTheWayIn) {
  const Section s = table().defaults();
  EXPECT_DOUBLE_EQ(s.slope, 1.0);  // tan 45°
  EXPECT_EQ(s.shape, Shape::Square);
  EXPECT_FALSE(s.extra.has_value());  // an optional section left out stays empty
  EXPECT_EQ(s.length_m, 0.0);         // required: no default, value-initialised
}

TEST(Parameters, AValidatedSectionAndTheDefaultsGiveTheSameStruct) {
  Json section = {{"length_m", 1.0}};
  Diagnostics d;
  validateSchema(table().schema(), section, "/s", d, SchemaContext{});
  ASSERT_TRUE(d.empty()) << d.items()[0].str();
  const Section a = table().fill(section), b = table().fill(Json{{"length_m", 1.0}});
  EXPECT_EQ(a.slope, b.slope);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.point_mm, b.point_mm);
  EXPECT_EQ(a.inner.count, b.inner.count);
}

TEST(Parameters, LeavesReadEveryMemberBack) {
  const ParameterTable<Section> t = table();
  const Section s = t.defaults();
  std::vector<std::string> paths;
  for (const auto& leaf : t.leaves()) {
    paths.push_back(leaf.path);
    if (leaf.schema.contains("default")) {
      EXPECT_EQ(leaf.read(s), leaf.member_value_of(leaf.schema["default"])) << leaf.path;
    }
  }
  // Sections are walked (inner/count); optional sections, other and removed keys are not
  // members the table fills from defaults.
  const std::vector<std::string> expected = {"/length_m", "/angle_deg", "/on",
                                             "/name",     "/shape",     "/point_mm",
                                             "/inner/count", "/nested_value"};
  EXPECT_EQ(paths, expected);
  EXPECT_EQ(t.leaves()[4].read(s), "square");  // a choice reads back as its name
}

TEST(Parameters, ARemovedKeyIsRefusedWithItsReason) {
  Json section = {{"length_m", 1.0}, {"old_key", 3}};
  Diagnostics d;
  validateSchema(table().schema(), section, "/s", d, SchemaContext{});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].where, "/s/old_key");
  EXPECT_EQ(d.items()[0].message, "no longer accepted: use length_m instead");
  // Not offered as the near match of a misspelt key.
  Json typo = {{"length_m", 1.0}, {"old_kez", 3}};
  Diagnostics d2;
  validateSchema(table().schema(), typo, "/s", d2, SchemaContext{});
  ASSERT_EQ(d2.size(), 1u);
  EXPECT_EQ(d2.items()[0].message.find("old_key"), std::string::npos) << d2.items()[0].message;
}

}  // namespace
}  // namespace polywear
