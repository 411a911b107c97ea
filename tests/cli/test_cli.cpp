// The command line contract (ARCHITECTURE §4): exit statuses, and the
// messages of wrong input, which must leave no results behind.
#include <gtest/gtest.h>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

bool hasResults(const fs::path& dir) {
  return fs::exists(dir / "out");
}

TEST(Cli, VersionAndHelp) {
  auto v = test::runPolywear({"--version"});
  EXPECT_EQ(v.exit_status, 0);
  EXPECT_EQ(v.out.rfind("polywear ", 0), 0u) << v.out;
  EXPECT_NE(v.out.find("plug-in ABI"), std::string::npos);
  auto h = test::runPolywear({"--help"});
  EXPECT_EQ(h.exit_status, 0);
  for (const char* cmd : {"run", "validate", "plugins", "plot"})
    EXPECT_NE(h.out.find(cmd), std::string::npos) << cmd;
  auto none = test::runPolywear({});
  EXPECT_EQ(none.exit_status, 2);
  auto bad = test::runPolywear({"frobnicate"});
  EXPECT_EQ(bad.exit_status, 2);
}

class CliInput : public ::testing::Test {
 protected:
  test::TempDir dir{"cli"};
  test::CommandResult runFile(const std::string& text, std::vector<std::string> extra = {}) {
    test::writeFile(dir / "case.json", text);
    std::vector<std::string> args = {"run", (dir / "case.json").string(), "--out",
                                     (dir / "out").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::runPolywear(args);
  }
};

TEST_F(CliInput, MalformedJsonGivesLineAndColumn) {
  auto r =
      runFile("{\n  \"type\": \"growth_ratio\",\n  \"growth_ratio\": {\"ratio_min\": 1e-6,}\n}\n");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("case.json:3:38: syntax error"), std::string::npos) << r.err;
  EXPECT_FALSE(hasResults(dir.path()));
}

TEST_F(CliInput, UnknownKeyGivesPathAndClosestKey) {
  auto r = runFile(R"({"type": "growth_ratio", "growth_ratio": {"curve_ration": 1e-5}})");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/growth_ratio/curve_ration: unknown key; did you mean 'curve_ratio'?"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(hasResults(dir.path()));
}

TEST_F(CliInput, WrongTypeGivesPathExpectedAndFound) {
  auto r = runFile(R"({"type": "growth_ratio", "growth_ratio": {"ratio_points": "many"}})");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/growth_ratio/ratio_points: expected integer, got string \"many\""),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(hasResults(dir.path()));
}

TEST_F(CliInput, OutOfRangeGivesValueAndAllowedRange) {
  auto r =
      runFile(R"({"type": "growth_ratio", "growth_ratio": {"ratio_max": 20, "phase_points": 1}})");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/growth_ratio/ratio_max: got 20, allowed range (0, 10]"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("/growth_ratio/phase_points: got 1, allowed range [3, 3601]"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(hasResults(dir.path()));
}

TEST_F(CliInput, UnknownExperimentTypeListsTypes) {
  auto r = runFile(R"({"type": "growth_ratoi"})");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(
      r.err.find("/type: unknown experiment type 'growth_ratoi'; did you mean 'growth_ratio'?"),
      std::string::npos)
      << r.err;
  EXPECT_FALSE(hasResults(dir.path()));
}

TEST_F(CliInput, MissingInputFile) {
  auto r =
      test::runPolywear({"run", (dir / "nope.json").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("nope.json: file not found"), std::string::npos) << r.err;
  EXPECT_FALSE(hasResults(dir.path()));
}

TEST_F(CliInput, SetOverridesAreValidatedLikeTheFile) {
  auto r = runFile(R"({"type": "growth_ratio"})", {"--set", "growth_ratio.ratio_points=1"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/growth_ratio/ratio_points: got 1, allowed range [2, 2000]"),
            std::string::npos)
      << r.err;
}

TEST_F(CliInput, ValidateDoesNotRun) {
  test::writeFile(dir / "ok.json", R"({"type": "growth_ratio"})");
  auto r = test::runPolywear({"validate", (dir / "ok.json").string()});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("valid growth_ratio experiment"), std::string::npos);
}

TEST_F(CliInput, RunWritesTheResultsContract) {
  auto r = runFile(R"({"type": "growth_ratio", "growth_ratio": {"phase_points": 37}})",
                   {"--set", "growth_ratio.ratio_points=5"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const fs::path out = dir / "out";
  const Json resolved = readJsonFile(out / "resolved.json");
  EXPECT_EQ(resolved["growth_ratio"]["ratio_points"], 5);
  EXPECT_EQ(resolved["growth_ratio"]["curve_ratio"], 1e-5);  // default filled in
  EXPECT_TRUE(resolved["provenance"].contains("polywear_version"));
  const Json summary = readJsonFile(out / "summary.json");
  EXPECT_EQ(summary["type"], "growth_ratio");
  // Growth band of METHOD §4 at B/A = 1e-5: cos ϕ < 5e-6, i.e. just inside 90°..270°.
  EXPECT_NEAR(summary["growing_phase_band_deg"][0].get<double>(), 90.0 - 5e-6 * 180 / 3.14159265,
              1e-9);
  EXPECT_NEAR(summary["max_growth_phase_deg"].get<double>(), 180.0, 1e-12);
  EXPECT_NEAR(summary["max_growth_ratio"].get<double>(), 1.0 + 1e-5, 1e-12);
  EXPECT_TRUE(fs::exists(out / "growth_ratio_curve.csv"));
  EXPECT_TRUE(fs::exists(out / "figures" / "growth_ratio_curve.gp"));
  EXPECT_TRUE(fs::exists(out / "figures" / "growth_ratio_curve.png"));
  // The resolved configuration reruns as it is.
  auto again = test::runPolywear(
      {"run", (out / "resolved.json").string(), "--out", (dir / "again").string()});
  EXPECT_EQ(again.exit_status, 0) << again.err;
  EXPECT_EQ(test::readFile(out / "growth_ratio_curve.csv"),
            test::readFile(dir / "again" / "growth_ratio_curve.csv"));
}

TEST_F(CliInput, UnwritableResultsFolderIsAnInputError) {
  test::writeFile(dir / "ok.json", R"({"type": "growth_ratio"})");
  test::writeFile(dir / "blocker", "a file where a folder should be");
  auto r = test::runPolywear(
      {"run", (dir / "ok.json").string(), "--out", (dir / "blocker" / "sub").string()});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("cannot create the results folder"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace polywear
