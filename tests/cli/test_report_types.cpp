// Every experiment type writes its report (index.html), cut short by --set: its own
// section is there, found everything it shows (no "cannot be shown" note), shows the
// numbers of its summary.json, and links every table. Eleven short runs: label heavy.
// Regression guard of the report contract; the browser tests are in test_report.cpp.
#include <gtest/gtest.h>

#include "core/json_io.h"
#include "support/report_dom.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

std::string experiment(const std::string& name) {
  return (test::modelsDir() / "experiments" / name).string();
}

class ReportTypes : public ::testing::Test {
 protected:
  test::TempDir dir{"report_types"};
  fs::path run(const std::string& name, std::vector<std::string> args) {
    args.insert(args.begin(), "run");
    for (const std::string& a :
         {std::string("--out"), (dir / name).string(), std::string("--quiet")})
      args.push_back(a);
    const test::CommandResult r = test::runPolywear(args);
    EXPECT_EQ(r.exit_status, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / name / "index.html")) << name;
    return dir / name;
  }
};

TEST_F(ReportTypes, EveryExperimentTypeWritesItsPage) {
  struct Case {
    std::string name;
    std::vector<std::string> args;
    std::string section;  ///< id of the type's own section
  };
  test::writeFile(dir / "growth.json", R"({"type": "growth_ratio"})");
  test::writeFile(dir / "sample.json", R"({"type": "excitation_sample", "excitations": [
      {"plugin": "rail_random", "params": {}},
      {"plugin": "oor", "params": {"wheel": "both", "source": "file", "file": "oor/measured_like.csv"}}]})");
  const std::vector<Case> cases = {
      {"simulate",
       {experiment("simulate_reference_70kmh.json"), "--set", "simulate.duration_s=0.2"},
       "forces"},
      {"compare_wear",
       {experiment("compare_wear_reference_70kmh.json"), "--set", "compare_wear.revolutions=1"},
       "models"},
      {"contact_phase",
       {experiment("contact_phase_order5.json"), "--set", "contact_phase.frequency_min_Hz=40",
        "--set", "contact_phase.frequency_max_Hz=80", "--set", "contact_phase.frequency_step_Hz=40",
        "--set", "contact_phase.revolutions=1", "--set", "contact_phase.settling_s=0.3"},
       "responses"},
      {"convergence",
       {experiment("convergence_rail_c_over_5p3.json"), "--set", "convergence.revolutions=3",
        "--set", "convergence.settling_s=0.3"},
       "convergence"},
      {"linearity",
       {experiment("linearity_measured_oor_white_noise.json"), "--set", "linearity.revolutions=1",
        "--set", "linearity.settling_s=0.3", "--set", "linearity.points_per_revolution=1024"},
       "linearity"},
      {"profile_check",
       {experiment("profile_check_manchester.json"), "--set",
        "profile_check.lateral_shift_step_m=0.0005"},
       "geometry"},
      {"wear_map",
       {experiment("wear_map_reference_40_200kmh.json"), "--set", "wear_map.speeds_kmh=[60,80,100]",
        "--set", "wear_map.last_order=8", "--set", "wear_map.revolutions=1", "--set",
        "wear_map.settling_s=0.3"},
       "map"},
      {"modes", {experiment("modes_reference.json"), "--set", "modes.speeds_kmh=[70]"}, "modes"},
      {"track_tendency",
       {experiment("track_tendency_fra5_vertical_70kmh.json"), "--set",
        R"(track_tendency.inputs=["oor","vertical"])", "--set", "track_tendency.last_order=6",
        "--set", "track_tendency.revolutions=1", "--set", "track_tendency.settling_s=0.3"},
       "inputs"},
      {"growth_ratio", {(dir / "growth.json").string()}, "map"},
      {"excitation_sample", {(dir / "sample.json").string()}, "excitation"}};
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--jobs", "2"});
    const fs::path out = run(c.name, args);
    if (!fs::exists(out / "index.html")) continue;
    const std::string html = test::readFile(out / "index.html");
    const std::string dom = test::stripScripts(html);
    EXPECT_NE(dom.find("data-status=\"done\""), std::string::npos) << c.name;
    EXPECT_NE(dom.find("id=\"" + c.section + "\""), std::string::npos) << c.name;
    // Its own sections found everything they show.
    EXPECT_EQ(dom.find("cannot be shown"), std::string::npos) << c.name;
    EXPECT_EQ(dom.find("is not shown"), std::string::npos) << c.name;
    const Json summary = readJsonFile(out / "summary.json");
    for (const test::ShownValue& v : test::shownSummaryValues(dom))
      EXPECT_EQ(test::compareWithSummary(summary, v), "") << c.name;
    // Every table is linked.
    for (const auto& e : fs::directory_iterator(out)) {
      if (e.path().extension() != ".csv") continue;
      EXPECT_NE(dom.find("href=\"" + e.path().filename().string() + "\""), std::string::npos)
          << c.name << ": " << e.path().filename();
    }
  }
}

}  // namespace
}  // namespace polywear
