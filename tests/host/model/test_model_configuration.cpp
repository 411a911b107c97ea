// Regression guards of the configuration: a model file (and an experiment) that leaves
// every optional key out gets, in the struct the dynamics reads, exactly the default its
// schema states. The checks walk the declarations (core/parameters.h), so a key added
// later is checked too; what they guard is that no code between the file and the model
// puts a value of its own in place of the declared one.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/schema.h"
#include "geometry/geometry_config.h"
#include "geometry/profile.h"
#include "model/cone_geometry.h"
#include "model/simulation.h"
#include "model/vehicle_model.h"
#include "support/test_support.h"
#include "workflows/simulation_case.h"

namespace polywear {
namespace {

using model::VehicleModel;

std::string messages(const Diagnostics& d) {
  std::string s;
  for (const Diagnostic& x : d.items()) s += x.str() + "\n";
  return s;
}

/** The reference model's file with every key that has a default left out: only what
the schema requires. **/
Json requiredOnlyModel() {
  const Json ref = readJsonFile(test::modelsDir() / "vehicles" / "reference_wheelset.json");
  return {
      {"wheelset", {{"mass_kg", ref["wheelset"]["mass_kg"]}}},
      {"primary_suspension",
       {{"preload_N", ref["primary_suspension"]["preload_N"]},
        {"stiffness_vertical_N_per_m", ref["primary_suspension"]["stiffness_vertical_N_per_m"]}}},
      {"sleeper",
       {{"mass_kg", ref["sleeper"]["mass_kg"]},
        {"ballast_stiffness_vertical_N_per_m",
         ref["sleeper"]["ballast_stiffness_vertical_N_per_m"]}}}};
}

Json validated(Json model) {
  Diagnostics d;
  validateSchema(model::vehicleModelSchema(), model, "", d, SchemaContext{});
  EXPECT_TRUE(d.empty()) << messages(d);
  return model;
}

/** Each declared default reaches its member; returns how many were compared. **/
template <class S>
int expectDefaults(const ParameterTable<S>& table, const S& built, const std::string& where,
                   const std::set<std::string>& skip = {}) {
  int compared = 0;
  for (const auto& leaf : table.leaves()) {
    if (skip.count(leaf.path) || !leaf.schema.contains("default")) continue;
    EXPECT_EQ(leaf.read(built), leaf.member_value_of(leaf.schema["default"]))
        << where << leaf.path << ": schema default " << leaf.schema["default"].dump();
    ++compared;
  }
  return compared;
}

TEST(ModelConfiguration, EveryKeyLeftOutOfAModelFileGetsItsSchemaDefault) {
  const Json file = requiredOnlyModel();
  const VehicleModel m = model::buildVehicleModel(validated(file));
  const int compared = expectDefaults(model::vehicleModelParameters(), m, "/model");
  EXPECT_GE(compared, 25);
  // The keys without a default are the required ones, and they hold the file's values.
  std::set<std::string> without_default;
  for (const auto& leaf : model::vehicleModelParameters().leaves())
    if (!leaf.schema.contains("default")) {
      without_default.insert(leaf.path);
      const std::string section = leaf.path.substr(1, leaf.path.find('/', 1) - 1);
      const std::string key = leaf.path.substr(leaf.path.rfind('/') + 1);
      EXPECT_EQ(leaf.read(m), file[section][key]) << leaf.path;
    }
  const std::set<std::string> required = {"/wheelset/mass_kg", "/primary_suspension/preload_N",
                                          "/primary_suspension/stiffness_vertical_N_per_m",
                                          "/sleeper/mass_kg",
                                          "/sleeper/ballast_stiffness_vertical_N_per_m"};
  EXPECT_EQ(without_default, required);
  EXPECT_DOUBLE_EQ(m.material.shear_modulus_Pa,
                   m.youngs_modulus_Pa / (2.0 * (1.0 + m.material.poisson_ratio)));
}

TEST(ModelConfiguration, TheSuspensionDefaultsAreTheReferenceModelsValues) {
  // METHOD §8: a file that leaves out a spring or damper the reference file sets gets
  // the reference value, not a spring of zero stiffness.
  const Json ref = readJsonFile(test::modelsDir() / "vehicles" / "reference_wheelset.json");
  const Json schema = model::vehicleModelSchema();
  for (const char* section : {"primary_suspension", "sleeper", "wheelset"})
    for (const auto& [key, value] : ref[section].items()) {
      const Json& p = schema["properties"][section]["properties"][key];
      if (p.contains("default")) {
        EXPECT_EQ(p["default"], value) << section << "/" << key;
      }
    }
}

TEST(ModelConfiguration, TheProfilesOfAModelGetTheirDefaultsAndTheStaticWheelLoad) {
  const VehicleModel m = model::buildVehicleModel(validated(requiredOnlyModel()));
  const auto* g = dynamic_cast<const geometry::WheelsetGeometry*>(m.geometry.get());
  ASSERT_NE(g, nullptr);
  geometry::WheelsetGeometrySection built;
  built.setup = g->getSetup();
  // The profile sections and the inclination are not members of the set-up: their
  // effect, the laid profiles, is compared below. The table load is the model's.
  std::set<std::string> skip = {"/rail_inclination", "/contact_point/table_normal_load_N"};
  for (const auto& leaf : geometry::wheelsetGeometryParameters().leaves())
    if (leaf.path.find("_profile/") != std::string::npos) skip.insert(leaf.path);
  const int compared = expectDefaults(geometry::wheelsetGeometryParameters(), built,
                                      "/model/wheel_rail_geometry/profiles", skip);
  EXPECT_GE(compared, 15);
  EXPECT_EQ(built.setup.elastic.table_normal_load_N, m.staticWheelLoad());
  EXPECT_NEAR(m.staticWheelLoad(), 105000.0 + 0.5 * 3562.0 * 9.81, 1e-6);  // METHOD §8

  const Json wheel_defaults =
      geometry::profileSourceParameters(geometry::ProfileKind::Wheel).schema()["properties"];
  const Json section_defaults = geometry::wheelsetGeometryParameters().schema()["properties"];
  for (int side = 0; side < 2; ++side)
    EXPECT_EQ(built.setup.flange_back_to_taping_line_m[side],
              wheel_defaults["flange_back_to_taping_line_m"]["default"].get<double>());
  const geometry::Profile wheel = geometry::makeS1002Wheel();
  const geometry::Profile rail = geometry::make60E1Rail().calcInclined(
      section_defaults["rail_inclination"]["default"].get<double>());
  for (int side = 0; side < 2; ++side) {
    EXPECT_EQ(built.setup.wheels[side].y(), wheel.y()) << "side " << side;
    EXPECT_EQ(built.setup.wheels[side].z(), wheel.z()) << "side " << side;
    EXPECT_EQ(built.setup.rails[side].y(), rail.y()) << "side " << side;
    EXPECT_EQ(built.setup.rails[side].z(), rail.z()) << "side " << side;
  }
}

TEST(ModelConfiguration, AConeOnCrownGetsItsDefaults) {
  Json file = requiredOnlyModel();
  file["wheel_rail_geometry"] = {{"type", "cone_on_crown"}};
  const VehicleModel m = model::buildVehicleModel(validated(file));
  const auto* g = dynamic_cast<const model::ConeOnCrownGeometry*>(m.geometry.get());
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(expectDefaults(model::coneOnCrownParameters(), g->params(),
                           "/model/wheel_rail_geometry/cone_on_crown"),
            5);
}

TEST(ModelConfiguration, AModelMayNotSetTheTableLoad) {
  // The table is built at the model's static wheel load; a file that still sets the key
  // of earlier versions is told so, at its path.
  Json file = requiredOnlyModel();
  file["wheel_rail_geometry"] = {{"profiles", {{"contact_point", {{"table_normal_load_N", 1e5}}}}}};
  Diagnostics d;
  validateSchema(model::vehicleModelSchema(), file, "/model", d, SchemaContext{});
  ASSERT_EQ(d.size(), 1u) << messages(d);
  EXPECT_EQ(d.items()[0].where,
            "/model/wheel_rail_geometry/profiles/contact_point/table_normal_load_N");
  EXPECT_NE(d.items()[0].message.find("no longer accepted"), std::string::npos);
  EXPECT_NE(d.items()[0].message.find("static wheel load"), std::string::npos);
}

TEST(ModelConfiguration, TheIntegratorDefaultsAreTheSchemas) {
  const model::IntegratorSettings s = model::defaultIntegratorSettings();
  EXPECT_EQ(expectDefaults(model::integratorParameters(), s, "/integrator"), 7);
  EXPECT_EQ(s.equations_of_motion, "closed_form");
  EXPECT_EQ(s.method, "rk_merson");  // the accuracy study's choice (models/vehicles/README.md)
  EXPECT_EQ(s.fixed_step_s, 2.5e-4);
}

TEST(ModelConfiguration, EveryKeyLeftOutOfTheSharedSectionsGetsItsSchemaDefault) {
  Json config = {{"type", "simulate"}};
  Diagnostics d;
  SchemaContext ctx;
  ctx.search_dirs = {test::modelsDir()};
  validateSchema(experimentSchema(Json::object()), config, "", d, ctx);
  ASSERT_TRUE(d.empty()) << messages(d);
  const SimulationCase c = simulationCaseFrom(config);
  EXPECT_GE(expectDefaults(simulationCaseParameters(), c, ""), 15);
  EXPECT_DOUBLE_EQ(c.run.speed_m_s, 70.0 / 3.6);
  EXPECT_EQ(c.run.traction.mode, model::TractionSettings::Mode::None);
}

}  // namespace
}  // namespace polywear
