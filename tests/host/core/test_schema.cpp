#include <gtest/gtest.h>

#include "core/schema.h"

namespace polywear {
namespace {

const Json kSchema = Json::parse(R"({
  "type": "object",
  "required": ["mass_kg"],
  "properties": {
    "mass_kg": {"type": "number", "exclusiveMinimum": 0, "unit": "kg", "description": "wheelset mass"},
    "poisson_ratio": {"type": "number", "minimum": 0, "exclusiveMaximum": 0.5, "default": 0.28},
    "iterations": {"type": "integer", "minimum": 1, "default": 10},
    "mode": {"type": "string", "enum": ["fixed", "adaptive"], "default": "adaptive"},
    "nested": {"type": "object", "properties": {"gain": {"type": "number", "default": 2}}},
    "list": {"type": "array", "items": {"type": "number", "minimum": 0}, "default": []}
  }
})");

Diagnostics check(Json& v) {
  Diagnostics d;
  validateSchema(kSchema, v, "", d, SchemaContext{});
  return d;
}

TEST(Schema, FillsDefaultsIncludingNestedSections) {
  Json v = {{"mass_kg", 3562}};
  ASSERT_TRUE(check(v).empty());
  EXPECT_EQ(v["poisson_ratio"], 0.28);
  EXPECT_EQ(v["iterations"], 10);
  EXPECT_EQ(v["mode"], "adaptive");
  EXPECT_EQ(v["nested"]["gain"], 2);
}

TEST(Schema, FillingDefaultsAloneGivesWhatValidationFills) {
  // What the plug-in host hands a plug-in: the same defaults, nothing checked (an
  // out-of-range value stays as it is, for the plug-in to refuse).
  Json validated = {{"mass_kg", 3562}};
  ASSERT_TRUE(check(validated).empty());
  Json filled = {{"mass_kg", 3562}};
  fillSchemaDefaults(kSchema, filled);
  EXPECT_EQ(filled, validated);
  Json bad = {{"iterations", -4}, {"nested", {{"other", 1}}}};
  fillSchemaDefaults(kSchema, bad);
  EXPECT_EQ(bad["iterations"], -4);
  EXPECT_FALSE(bad.contains("mass_kg"));
  EXPECT_EQ(bad["nested"]["gain"], 2);
  EXPECT_EQ(bad["nested"]["other"], 1);
}

TEST(Schema, UnknownKeyNamesTheClosestValidKey) {
  Json v = {{"mass_kg", 1}, {"iteration", 3}};
  const Diagnostics d = check(v);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].str(), "/iteration: unknown key; did you mean 'iterations'?");
}

TEST(Schema, KeyWithoutItsUnitSuffixSuggestsTheUnitKey) {
  Json v = {{"mass", 1}, {"mass_kg", 1}};
  const Diagnostics d = check(v);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].str(), "/mass: unknown key; did you mean 'mass_kg'?");
}

TEST(Schema, WrongTypeOutOfRangeAndMissingAreAllCollected) {
  Json v = {{"poisson_ratio", 0.5}, {"iterations", "ten"}, {"mode", "adaptiv"}, {"list", {1, -2}}};
  const Diagnostics d = check(v);
  ASSERT_EQ(d.size(), 5u);
  EXPECT_EQ(d.items()[0].str(), "/poisson_ratio: got 0.5, allowed range [0, 0.5)");
  EXPECT_EQ(d.items()[1].str(), "/iterations: expected integer, got string \"ten\"");
  EXPECT_EQ(d.items()[2].str(),
            "/mode: got \"adaptiv\", allowed: fixed, adaptive; did you mean 'adaptive'?");
  EXPECT_EQ(d.items()[3].str(), "/list/1: got -2, allowed range [0, inf)");
  EXPECT_EQ(d.items()[4].str(), "/: missing required key 'mass_kg' (number in kg: wheelset mass)");
}

TEST(Schema, RangeMessageCarriesTheUnit) {
  Json v = {{"mass_kg", -3}};
  const Diagnostics d = check(v);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items()[0].str(), "/mass_kg: got -3 kg, allowed range (0, inf) kg");
}

TEST(Schema, IntegralFloatIsAcceptedAsInteger) {
  Json v = {{"mass_kg", 1}, {"iterations", 1e3}};
  ASSERT_TRUE(check(v).empty());
  EXPECT_TRUE(v["iterations"].is_number_integer());
  EXPECT_EQ(v["iterations"], 1000);
  Json w = {{"mass_kg", 1}, {"iterations", 2.5}};
  EXPECT_EQ(check(w).size(), 1u);
}

TEST(Schema, SchemaTextIsCheckedForUnknownKeywords) {
  EXPECT_THROW(parseSchemaText(R"({"type": "object", "propertes": {}})"), std::invalid_argument);
  EXPECT_THROW(parseSchemaText("{not json"), std::invalid_argument);
  EXPECT_NO_THROW(parseSchemaText(kSchema.dump()));
}

TEST(Schema, DescribesRanges) {
  EXPECT_EQ(describeRange(Json::parse(R"({"minimum": 0, "maximum": 1})")), "[0, 1]");
  EXPECT_EQ(describeRange(Json::parse(R"({"exclusiveMinimum": 0, "unit": "Pa"})")), "(0, inf) Pa");
  EXPECT_EQ(describeRange(Json::parse(R"({"exclusiveMaximum": 0.5})")), "(-inf, 0.5)");
  EXPECT_EQ(describeRange(Json::parse(R"({"type": "number"})")), "");
}

}  // namespace
}  // namespace polywear
