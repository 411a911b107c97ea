// A run killed with SIGKILL in the middle of an iteration, then continued with
// `--resume`, ends with exactly the results of a run that was never interrupted: the
// same summary (but for the wall time), the same tables byte for byte, the same OOR in
// every checkpoint. The kill happens at a known point: the wear fixture pauses there
// (while a marker file exists) and the test kills the process while it waits.
#include <gtest/gtest.h>
#include <signal.h>

#include "reliability_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

struct KillPoint {
  int iteration;     ///< iteration in progress when the process is killed
  const char* jobs;  ///< --jobs of the killed run (the resumed and the reference run use 1)
};

class KillResume : public ::testing::TestWithParam<KillPoint> {};

Json withoutWallTime(Json j) {
  j.erase("wall_time_s");
  j.erase("wall_s");
  return j;
}

TEST_P(KillResume, ResumedRunEndsWithTheResultsOfAnUninterruptedRun) {
  const KillPoint kp = GetParam();
  test::TempDir dir("killresume");
  const fs::path marker = dir / "pause";
  Json ex = test::faultExperiment(4);
  ex["wear"]["params"] = {{"mode", "pause"},
                          {"from_iteration", kp.iteration},
                          {"after_calls", 50},
                          {"pause_file", marker.string()}};
  test::writeFile(dir / "experiment.json", ex.dump(2));
  auto args = [&](const fs::path& out, const std::string& jobs) {
    return std::vector<std::string>{"run",
                                    (dir / "experiment.json").string(),
                                    "--out",
                                    out.string(),
                                    "--quiet",
                                    "--plugin-path",
                                    test::faultFixtureDir(),
                                    "--jobs",
                                    jobs};
  };

  // The reference: no marker, so the fixture never pauses.
  const fs::path ref = dir / "reference";
  const auto r0 = test::runPolywear(args(ref, "1"), {}, dir.path());
  ASSERT_EQ(r0.exit_status, 0) << r0.err;

  // Killed while iteration kp.iteration is being simulated.
  const fs::path out = dir / "killed";
  test::writeFile(marker, "pause\n");
  test::BackgroundRun bg = test::startPolywear(args(out, kp.jobs), dir.path());
  const pid_t bg_pid = bg.pid;
  const bool reached = test::waitForFile(marker.string() + ".reached", 300.0);
  ::kill(bg.pid, SIGKILL);
  EXPECT_EQ(bg.wait(), 128 + SIGKILL);
  ASSERT_TRUE(reached) << test::readFile(bg.err_file);
  EXPECT_TRUE(fs::exists(out / "checkpoint" /
                         ("iteration_0000" + std::to_string(kp.iteration - 1) + ".json")));
  EXPECT_FALSE(
      fs::exists(out / "checkpoint" / ("iteration_0000" + std::to_string(kp.iteration) + ".json")));
  const Json partial =
      readJsonFile(out / "summary.json");  // whole, and as of the last finished iteration
  EXPECT_EQ(partial["iterations_done"], kp.iteration - 1);
  EXPECT_EQ(partial["status"], "running");
  // The killed run's lock file is left with its pid, and locks nothing: the resume
  // below takes it.
  EXPECT_EQ(test::readFile(out / ".polywear.lock"), std::to_string(bg_pid) + "\n");

  fs::remove(marker);
  const auto r1 = test::runPolywear(
      [&] {
        auto a = args(out, "1");
        a.push_back("--resume");
        return a;
      }(),
      {}, dir.path());
  ASSERT_EQ(r1.exit_status, 0) << r1.err;

  EXPECT_EQ(withoutWallTime(readJsonFile(out / "summary.json")),
            withoutWallTime(readJsonFile(ref / "summary.json")));
  for (const char* table : {"oor_orders.csv", "oor_vs_angle.csv", "wear_vs_angle.csv"})
    EXPECT_TRUE(test::readFile(out / table) == test::readFile(ref / table)) << table << " differs";
  for (int i = 0; i <= 4; ++i) {
    const std::string name = "iteration_0000" + std::to_string(i) + ".json";
    EXPECT_EQ(withoutWallTime(readJsonFile(out / "checkpoint" / name)),
              withoutWallTime(readJsonFile(ref / "checkpoint" / name)))
        << name;
  }
  for (const char* fig : {"roughness_levels.png", "oor_polar.png", "wear_per_iteration.png"})
    EXPECT_TRUE(fs::exists(out / "figures" / fig)) << fig;
  EXPECT_TRUE(test::temporaries(out).empty());
  // The results are not trivial: the OOR did change over the iterations.
  const Json summary = readJsonFile(ref / "summary.json");
  EXPECT_NE(summary["left"]["amplitude_um"][0], summary["left"]["amplitude_um"][4]);
}

INSTANTIATE_TEST_SUITE_P(Points, KillResume,
                         ::testing::Values(KillPoint{2, "1"}, KillPoint{3, "2"}),
                         [](const ::testing::TestParamInfo<KillPoint>& point) {
                           return "iteration" + std::to_string(point.param.iteration) + "_jobs" +
                                  point.param.jobs;
                         });

}  // namespace
}  // namespace polywear
