// compare_contact through `polywear run`. Regression guards of the experiment's contract:
// the shipped file in a short form (--set) writes its summary keys, tables with units,
// figures, report and one results folder per model's evolution, all listed in the
// manifest; a model compared with itself gives the identical FRF, with any --jobs; bad
// input exits 2 with the JSON path and writes nothing; a contact plug-in of a user's own,
// loaded from a plug-in path, is compared with the shipped ones. The physics of the
// slopes and saturation levels is verified in test_creep_curves.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "core/json_io.h"
#include "support/report_dom.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

const std::string kExperiment =
    (test::modelsDir() / "experiments" / "compare_contact_reference_70kmh.json").string();

/** The FRF around the P2 boundary (orders 9–13 at 70 km/h: 45–64 Hz), one revolution. **/
const std::vector<std::string> kShortFrf = {"compare_contact.frf.first_order=9",
                                            "compare_contact.frf.last_order=13",
                                            "compare_contact.frf.revolutions=1",
                                            "compare_contact.frf.settling_s=0.3",
                                            "compare_contact.frf.points_per_revolution=1024",
                                            "compare_contact.creep_curves.points=11"};

class CompareContact : public ::testing::Test {
 protected:
  test::TempDir dir{"compare_contact"};
  test::CommandResult run(const std::string& out, std::vector<std::string> sets, int jobs = 2,
                          const std::vector<std::string>& before = {}) {
    std::vector<std::string> args = before;
    for (const std::string& a :
         {std::string("run"), kExperiment, std::string("--out"), (dir / out).string(),
          std::string("--quiet"), std::string("--jobs"), std::to_string(jobs)})
      args.push_back(a);
    for (const std::string& s : sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    return test::runPolywear(args);
  }
  static std::vector<std::string> with(std::vector<std::string> a,
                                       const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }
  std::string header(const fs::path& csv) {
    const std::string text = test::readFile(csv);
    return text.substr(0, text.find('\n'));
  }
};

TEST_F(CompareContact, TheShortFormWritesTheContract) {
  // The shipped file with FASTSIM on its coarse grid only, and one short iteration.
  const test::CommandResult r = run(
      "short",
      with(kShortFrf,
           {R"(compare_contact.models=[{"plugin": "hertz_fastsim", "params": {"nx": 10, "ny": 10}},
                                   {"plugin": "hertz_linear"}, {"plugin": "hertz_polach"}, {"plugin": "hertz_she"}])",
            "compare_contact.evolution.iterations=1", "compare_contact.evolution.revolutions=1",
            "compare_contact.evolution.settling_revolutions=0.3",
            "compare_contact.evolution.points_per_revolution=1024",
            "compare_contact.evolution.max_order=20"}));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const fs::path out = dir / "short";
  const Json s = readJsonFile(out / "summary.json");
  EXPECT_EQ(s["type"], "compare_contact");
  EXPECT_EQ(s["status"], "done");
  EXPECT_EQ(s["labels"],
            Json::parse(R"(["hertz_fastsim", "hertz_linear", "hertz_polach", "hertz_she"])"));
  for (const char* k : {"normal_force_N", "semi_axes_m", "muN_N", "kalker", "saturation_creepage",
                        "combined_path_end", "geometry"})
    EXPECT_TRUE(s["creep_contact"].contains(k)) << k;
  // The centred S1002 wheel on 60E1 at 1:40 under its static load of 122.5 kN.
  EXPECT_NEAR(s["creep_contact"]["geometry"]["vertical_load_N"].get<double>(), 122471.61, 0.01);
  ASSERT_EQ(s["models"].size(), 4u);
  for (const Json& m : s["models"]) {
    SCOPED_TRACE(m["label"].get<std::string>());
    for (const char* k : {"C11", "C22", "C23_lateral_force", "C23_spin_moment", "C33"})
      EXPECT_TRUE(m["creep"]["initial_slope"][k].contains("ratio")) << k;
    EXPECT_GT(m["creep"]["solve_time_us"].get<double>(), 0.0);
    for (const char* k : {"stable", "boundary_frequencies_Hz", "boundary_orders", "growing_orders",
                          "dominant_order", "max_amplitude", "mean_wear_depth_m",
                          "running_growth_rate_1_per_s", "critical_speed_kmh", "wall_time_s"})
      EXPECT_TRUE(m["frf"].contains(k)) << k;
    EXPECT_TRUE(m["frf"]["stable"].get<bool>());
    EXPECT_EQ(m["frf"]["boundary_frequencies_Hz"].size(), 1u) << "the P2 boundary";
    EXPECT_EQ(m["evolution"]["status"], "done");
    EXPECT_EQ(m["evolution"]["left_final_level_dB"].size(), 20u);
  }
  // Polach's slope is (kA + kS)/2 of Kalker's; its method has no spin moment.
  EXPECT_NEAR(s["models"][2]["creep"]["initial_slope"]["C11"]["ratio"].get<double>(), 0.7, 1e-4);
  EXPECT_TRUE(s["models"][2]["creep"]["initial_slope"]["C33"]["ratio"].is_null());
  EXPECT_EQ(s["frf"]["amplitude"].size(), 4u);
  EXPECT_EQ(s["frf"]["order"], Json::parse("[9, 10, 11, 12, 13]"));

  EXPECT_NE(header(out / "creep_curves.csv").find("creepage_spin_1_per_m"), std::string::npos);
  EXPECT_NE(header(out / "creep_curves.csv").find("force_longitudinal_over_muN"),
            std::string::npos);
  EXPECT_NE(header(out / "creep_table.csv").find("c11_ratio"), std::string::npos);
  EXPECT_NE(header(out / "creep_table.csv").find("solve_time_us"), std::string::npos);
  EXPECT_NE(header(out / "frf_per_model.csv").find("frequency_Hz"), std::string::npos);
  EXPECT_NE(header(out / "frf_table.csv").find("mean_wear_depth_m"), std::string::npos);
  EXPECT_NE(header(out / "evolution_levels.csv").find("left_final_level_dB"), std::string::npos);
  for (const char* f :
       {"creep_curves", "solve_cost", "tendency_overlay", "frf_overlay", "evolution_levels"}) {
    EXPECT_TRUE(fs::exists(out / "figures" / (std::string(f) + ".png"))) << f;
    EXPECT_TRUE(fs::exists(out / "figures" / (std::string(f) + ".gp"))) << f;
  }
  // Each model's evolution is a results folder of its own, with its report, and its
  // files are in the parent's manifest (so that --overwrite removes them).
  const fs::path evo = out / "evolution" / "hertz_polach";
  EXPECT_EQ(readJsonFile(evo / "summary.json")["type"], "evolution");
  EXPECT_EQ(readJsonFile(evo / "resolved.json")["contact"]["plugin"], "hertz_polach");
  EXPECT_EQ(readJsonFile(evo / "run_status.json")["status"], "done");
  EXPECT_TRUE(fs::exists(evo / "index.html"));
  EXPECT_TRUE(fs::exists(evo / "figures" / "roughness_levels.png"));
  const Json files = readJsonFile(out / "manifest.json")["files"];
  for (const char* f : {"evolution/hertz_polach/summary.json",
                        "evolution/hertz_she/figures/roughness_levels.png", "creep_curves.csv"})
    EXPECT_NE(std::find(files.begin(), files.end(), Json(f)), files.end()) << f;
  EXPECT_FALSE(fs::exists(evo / "manifest.json"));

  const std::string dom = test::stripScripts(test::readFile(out / "index.html"));
  for (const char* id : {"creep", "frf", "evolution"})
    EXPECT_NE(dom.find("id=\"" + std::string(id) + "\""), std::string::npos) << id;
  EXPECT_EQ(dom.find("cannot be shown"), std::string::npos);
  EXPECT_NE(dom.find("evolution/hertz_she/index.html"), std::string::npos);
}

TEST_F(CompareContact, AModelComparedWithItselfGivesTheIdenticalFrfWithAnyJobs) {
  const std::vector<std::string> sets = with(
      kShortFrf, {R"(compare_contact.models=[{"plugin": "hertz_she"}, {"plugin": "hertz_she"}])"});
  const test::CommandResult two = run("two", sets, 2), one = run("one", sets, 1);
  ASSERT_EQ(two.exit_status, 0) << two.err;
  ASSERT_EQ(one.exit_status, 0) << one.err;
  const Json a = readJsonFile(dir / "two" / "summary.json");
  const Json b = readJsonFile(dir / "one" / "summary.json");
  EXPECT_EQ(a["labels"], Json::parse(R"(["hertz_she #1", "hertz_she #2"])"));
  for (const char* k : {"amplitude", "phase_deg", "tendency"}) {
    ASSERT_EQ(a["frf"][k].size(), 2u) << k;
    EXPECT_EQ(a["frf"][k][0], a["frf"][k][1]) << k;
    EXPECT_EQ(a["frf"][k], b["frf"][k]) << k << ": --jobs 2 and --jobs 1 differ";
  }
  EXPECT_EQ(a["models"][0]["frf"]["mean_wear_depth_m"], a["models"][1]["frf"]["mean_wear_depth_m"]);
  EXPECT_EQ(a["models"][0]["creep"]["initial_slope"], a["models"][1]["creep"]["initial_slope"]);
  EXPECT_EQ(test::readFile(dir / "two" / "frf_per_model.csv"),
            test::readFile(dir / "one" / "frf_per_model.csv"));
}

TEST_F(CompareContact, TheFrfOfAModelIsTheOneWearFrfGives) {
  // compare_contact reads wear_frf's multi-order keys and runs the same probe: with the
  // same model, settings and seed the two types must give the same numbers.
  const test::CommandResult c =
      run("one_model", with(kShortFrf, {R"(compare_contact.models=[{"plugin": "hertz_fastsim"}])",
                                        "compare_contact.creep_curves.enabled=false",
                                        "compare_contact.evolution.enabled=false",
                                        "excitations=[]"}));
  ASSERT_EQ(c.exit_status, 0) << c.err;
  std::vector<std::string> args = {
      "run",   (test::modelsDir() / "experiments" / "wear_frf_multi_order_70kmh.json").string(),
      "--out", (dir / "wear_frf").string(),
      "--quiet"};
  for (const char* k : {"wear_frf.first_order=9", "wear_frf.last_order=13",
                        "wear_frf.revolutions=1", "wear_frf.settling_s=0.3",
                        "wear_frf.points_per_revolution=1024"}) {
    args.push_back("--set");
    args.push_back(k);
  }
  const test::CommandResult w = test::runPolywear(args);
  ASSERT_EQ(w.exit_status, 0) << w.err;
  const Json a = readJsonFile(dir / "one_model" / "summary.json");
  const Json b = readJsonFile(dir / "wear_frf" / "summary.json");
  EXPECT_EQ(a["frf"]["amplitude"][0], b["amplitude"]);
  EXPECT_EQ(a["frf"]["phase_deg"][0], b["phase_deg"]);
  EXPECT_EQ(a["frf"]["tendency"][0], b["tendency"]);
  EXPECT_EQ(a["models"][0]["frf"]["boundary_frequencies_Hz"], b["boundary_frequencies_Hz"]);
  EXPECT_EQ(a["models"][0]["frf"]["growing_orders"], b["speeds"][0]["growing_orders"]);
  EXPECT_EQ(a["models"][0]["frf"]["dominant_order"], b["speeds"][0]["dominant_order"]);
}

TEST_F(CompareContact, BadInputExits2WithTheJsonPathAndWritesNothing) {
  struct Case {
    std::vector<std::string> sets;
    std::string where;
  };
  const std::vector<Case> cases = {
      {{"compare_contact.models=[]"}, "/compare_contact/models: needs at least 1"},
      {{"compare_contact.models[1].plugin=no_such_model"},
       "/compare_contact/models/1/plugin: unknown contact plug-in 'no_such_model'; available: "
       "hertz_fastsim"},
      {{"compare_contact.creep_curves.combined.longitudinal=1e999"},
       "/compare_contact/creep_curves/combined/longitudinal: expected number"},
      {{"compare_contact.creep_curves.combined.lateral=-inf"},
       "/compare_contact/creep_curves/combined/lateral: expected number"},
      {{"compare_contact.creep_curves.combined.lateral=0"},
       "/compare_contact/creep_curves/combined: the combined path has zero length"},
      {{"compare_contact.labels=[\"a\"]"}, "/compare_contact/labels: gives 1 names for 6 models"},
      {{"excitations=[]"}, "/excitations: the evolution runs"}};
  int i = 0;
  for (const Case& c : cases) {
    const std::string out = "bad" + std::to_string(i++);
    const test::CommandResult r = run(out, c.sets);
    EXPECT_EQ(r.exit_status, 2) << c.where << "\n" << r.err;
    EXPECT_NE(r.err.find(c.where), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / out)) << c.where;
  }
  // A number a double cannot hold, in the file itself: its line and column.
  std::string text = test::readFile(kExperiment);
  const std::string key = "\"creep_curves\": {";
  text.replace(text.find(key), key.size(), key + "\"combined\": {\"longitudinal\": 1e999}, ");
  const std::string models = (test::modelsDir()).string() + "/";
  for (std::size_t p; (p = text.find("\"../")) != std::string::npos;)
    text.replace(p, 4, "\"" + models);
  test::writeFile(dir / "inf.json", text);
  const test::CommandResult r = test::runPolywear(
      {"run", (dir / "inf.json").string(), "--out", (dir / "inf").string(), "--quiet"});
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_NE(r.err.find("number out of range: 1e999"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "inf"));
}

TEST_F(CompareContact, AUsersOwnPluginFromAPluginPathIsComparedWithTheShippedOnes) {
  const std::vector<std::string> sets = with(
      kShortFrf,
      {R"(compare_contact.models=[{"plugin": "hertz_linear"}, {"plugin": "fixture_tanh_creep"}])",
       "compare_contact.evolution.enabled=false", "excitations=[]"});
  // Unknown without the plug-in path ...
  const test::CommandResult missing = run("missing", sets);
  EXPECT_EQ(missing.exit_status, 2);
  EXPECT_NE(missing.err.find("/compare_contact/models/1/plugin: unknown contact plug-in "
                             "'fixture_tanh_creep'"),
            std::string::npos)
      << missing.err;
  // ... found with it.
  const test::CommandResult r = run("own", sets, 2, {"--plugin-path", FIXTURE_PLUGIN_DIR});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const Json s = readJsonFile(dir / "own" / "summary.json");
  ASSERT_EQ(s["models"].size(), 2u);
  const Json& own = s["models"][1];
  EXPECT_EQ(own["label"], "fixture_tanh_creep");
  // F = μN tanh(|F_lin| / μN): Kalker's slope at small creepage, μN in full slip.
  EXPECT_NEAR(own["creep"]["initial_slope"]["C11"]["ratio"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(own["creep"]["saturation"]["longitudinal"]["full_slip_over_muN"].get<double>(), 1.0,
              1e-9);
  EXPECT_TRUE(own["frf"]["stable"].get<bool>());
  EXPECT_EQ(own["frf"]["dominant_order"], s["models"][0]["frf"]["dominant_order"]);
  bool listed = false;
  const Json plugins = readJsonFile(dir / "own" / "resolved.json")["provenance"]["plugins"];
  for (const Json& p : plugins)
    if (p["plugin"] == "fixture_tanh_creep")
      listed = p["file"].get<std::string>().find(FIXTURE_PLUGIN_DIR) == 0;
  EXPECT_TRUE(listed) << "the resolved configuration names the plug-in's file in "
                      << FIXTURE_PLUGIN_DIR << ": " << plugins.dump();
}

}  // namespace
}  // namespace polywear
