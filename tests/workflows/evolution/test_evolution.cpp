// The evolution loop end to end: the results contract, the built-in default, resume
// after a kill, independence of --jobs, and contact loss.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

const char* kSmall = R"({
  "type": "evolution",
  "speed_kmh": 70,
  "excitations": [{"plugin": "oor", "params": {"wheel": "both", "source": "file", "file": "oor/measured_like.csv"}}],
  "evolution": {"iterations": 3, "revolutions": 2, "points_per_revolution": 1024, "amplification": 1e6,
                "max_order": 40, "settling_revolutions": 0.5, "segments": 2}
})";

void expectSameResults(const fs::path& a, const fs::path& b) {
  for (const char* f : {"oor_vs_angle.csv", "oor_orders.csv", "wear_vs_angle.csv"})
    EXPECT_EQ(test::readFile(a / f), test::readFile(b / f)) << f << " differs";
  Json sa = readJsonFile(a / "summary.json"), sb = readJsonFile(b / "summary.json");
  for (Json* s : {&sa, &sb}) s->erase("wall_time_s");
  EXPECT_EQ(sa, sb);
}

TEST(Evolution, DefaultRunWritesTheSummaryKeysAndFigures) {
  test::TempDir dir("evo_default");
  const auto t0 = std::chrono::steady_clock::now();
  auto r = test::runPolywear({"run", "--out", (dir / "out").string(), "--quiet"});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("results: "), std::string::npos);
  EXPECT_NE(r.out.find("figures: "), std::string::npos);
  std::printf("default run: %.1f s wall\n", wall);
  const Json s = readJsonFile(dir / "out" / "summary.json");
  EXPECT_EQ(s["type"], "evolution");
  ASSERT_EQ(s["orders"].size(), 40u);
  for (const char* w : {"left", "right"}) {
    ASSERT_EQ(s[w]["amplitude_um"].size(), 11u) << w;  // iterations 0..10
    ASSERT_EQ(s[w]["level_dB"].size(), 11u) << w;
    EXPECT_EQ(s[w]["amplitude_um"][0].size(), 40u) << w;
  }
  EXPECT_TRUE(s.contains("contact_loss"));
  EXPECT_TRUE(s["contact_loss"].is_null());
  for (const char* fig : {"roughness_levels.png", "oor_polar.png", "wear_per_iteration.png"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / "figures" / fig)) << fig;
    const std::string stem = std::string(fig).substr(0, std::string(fig).size() - 4);
    EXPECT_TRUE(fs::exists(dir / "out" / "figures" / (stem + ".gp"))) << stem;
  }
  for (const char* csv :
       {"oor_vs_angle.csv", "oor_orders.csv", "wear_vs_angle.csv", "resolved.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / csv)) << csv;
  // The level in dB is 20 log10 of the amplitude in µm.
  const double a = s["left"]["amplitude_um"][0][0], l = s["left"]["level_dB"][0][0];
  EXPECT_NEAR(l, 20 * std::log10(a), 1e-9);
}

TEST(Evolution, KillAndResumeEndsBitForBitLikeAnUninterruptedRun) {
  test::TempDir dir("evo_resume");
  test::writeFile(dir / "small.json", kSmall);
  const std::string exp = (dir / "small.json").string();
  const std::map<std::string, std::string> env = {
      {"POLYWEAR_MODELS_DIR", test::modelsDir().string()}};
  auto full = test::runPolywear({"run", exp, "--out", (dir / "full").string(), "--quiet"}, env);
  ASSERT_EQ(full.exit_status, 0) << full.err;

  // Start the same run and kill it (SIGKILL) once its first iteration is checkpointed.
  const fs::path out = dir / "killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setenv("POLYWEAR_MODELS_DIR", test::modelsDir().string().c_str(), 1);
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execl(POLYWEAR_EXECUTABLE, POLYWEAR_EXECUTABLE, "run", exp.c_str(), "--out", out.c_str(),
            "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const fs::path marker = out / "checkpoint" / "iteration_00001.json";
  bool seen = false;
  for (int i = 0; i < 6000 && !seen; ++i) {
    seen = fs::exists(marker);
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(seen) << "the run never finished its first iteration";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed; nothing was interrupted";
  EXPECT_FALSE(fs::exists(out / "checkpoint" / "iteration_00003.json"));

  auto resumed = test::runPolywear({"run", exp, "--out", out.string(), "--resume", "--quiet"}, env);
  ASSERT_EQ(resumed.exit_status, 0) << resumed.err;
  expectSameResults(dir / "full", out);
}

TEST(Evolution, ResultsDoNotDependOnJobs) {
  test::TempDir dir("evo_jobs");
  test::writeFile(dir / "small.json", kSmall);
  const std::map<std::string, std::string> env = {
      {"POLYWEAR_MODELS_DIR", test::modelsDir().string()}};
  const std::string exp = (dir / "small.json").string();
  auto one = test::runPolywear({"run", exp, "--out", (dir / "j1").string(), "--quiet", "--jobs",
                                "1", "--set", "evolution.iterations=2"},
                               env);
  auto two = test::runPolywear({"run", exp, "--out", (dir / "j2").string(), "--quiet", "--jobs",
                                "2", "--set", "evolution.iterations=2"},
                               env);
  ASSERT_EQ(one.exit_status, 0) << one.err;
  ASSERT_EQ(two.exit_status, 0) << two.err;
  expectSameResults(dir / "j1", dir / "j2");
}

TEST(Evolution, ResumeRefusesADifferentExperiment) {
  test::TempDir dir("evo_resume_diff");
  test::writeFile(dir / "small.json", kSmall);
  const std::map<std::string, std::string> env = {
      {"POLYWEAR_MODELS_DIR", test::modelsDir().string()}};
  const std::string exp = (dir / "small.json").string();
  auto first = test::runPolywear(
      {"run", exp, "--out", (dir / "o").string(), "--quiet", "--set", "evolution.iterations=1"},
      env);
  ASSERT_EQ(first.exit_status, 0) << first.err;
  auto other =
      test::runPolywear({"run", exp, "--out", (dir / "o").string(), "--resume", "--quiet", "--set",
                         "evolution.amplification=2e6", "--set", "evolution.iterations=1"},
                        env);
  EXPECT_EQ(other.exit_status, 2);
  EXPECT_NE(
      other.err.find(
          "--resume: the experiment differs from the one this folder holds (first difference at "
          "/evolution/amplification)"),
      std::string::npos)
      << other.err;
}

TEST(Evolution, ContactLossStopsWithExitThreeAndKeepsFinishedIterations) {
  test::TempDir dir("evo_loss");
  test::writeFile(dir / "small.json", kSmall);
  const std::map<std::string, std::string> env = {
      {"POLYWEAR_MODELS_DIR", test::modelsDir().string()}};
  // An amplification this large turns the first update into a millimetre-scale polygon.
  auto r =
      test::runPolywear({"run", (dir / "small.json").string(), "--out", (dir / "o").string(),
                         "--quiet", "--set", "evolution.amplification=3e9", "--set",
                         "evolution.segments=1", "--set", "evolution.max_oor_peak_to_peak_um=1e6"},
                        env);
  EXPECT_EQ(r.exit_status, 3) << r.err;
  EXPECT_NE(r.err.find("wheel lost contact at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Try a smaller evolution.amplification (now 3e+09)"), std::string::npos)
      << r.err;
  const Json s = readJsonFile(dir / "o" / "summary.json");
  EXPECT_EQ(s["status"], "failed");
  ASSERT_TRUE(s["contact_loss"].is_object());
  EXPECT_EQ(s["contact_loss"]["iteration"], 2);
  EXPECT_EQ(s["left"]["amplitude_um"].size(), 2u);  // iterations 0 and 1 are kept
  EXPECT_TRUE(fs::exists(dir / "o" / "checkpoint" / "iteration_00001.json"));
}

TEST(Evolution, OorBeyondTheLimitStopsWithExitThreeAndKeepsTheIteration) {
  test::TempDir dir("evo_limit");
  test::writeFile(dir / "small.json", kSmall);
  const std::map<std::string, std::string> env = {
      {"POLYWEAR_MODELS_DIR", test::modelsDir().string()}};
  // The first update grows the polygon to millimetres; the wheel still touches in
  // iteration 1, so it is the limit that stops the run, before iteration 2 runs on it.
  auto r = test::runPolywear(
      {"run", (dir / "small.json").string(), "--out", (dir / "o").string(), "--quiet", "--set",
       "evolution.amplification=3e9", "--set", "evolution.segments=1"},
      env);
  EXPECT_EQ(r.exit_status, 3) << r.err;
  EXPECT_NE(r.err.find("iteration 1: the OOR of the "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("beyond evolution.max_oor_peak_to_peak_um (1000 um)"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("use a smaller evolution.amplification (now 3e+09)"), std::string::npos)
      << r.err;
  const Json s = readJsonFile(dir / "o" / "summary.json");
  EXPECT_EQ(s["status"], "failed");
  ASSERT_TRUE(s["oor_limit"].is_object());
  EXPECT_EQ(s["oor_limit"]["iteration"], 1);
  EXPECT_GT(s["oor_limit"]["peak_to_peak_um"].get<double>(), 1000.0);
  EXPECT_EQ(s["left"]["amplitude_um"].size(), 2u);  // iterations 0 and 1 are kept

  // A limit below the initial OOR stops before the first iteration, also on resume.
  auto r0 = test::runPolywear({"run", (dir / "small.json").string(), "--out", (dir / "o0").string(),
                               "--quiet", "--set", "evolution.max_oor_peak_to_peak_um=1"},
                              env);
  EXPECT_EQ(r0.exit_status, 3) << r0.err;
  EXPECT_NE(r0.err.find("iteration 0: the OOR of the left wheel is "), std::string::npos) << r0.err;
  EXPECT_FALSE(fs::exists(dir / "o0" / "checkpoint" / "iteration_00001.json"));
}

}  // namespace
}  // namespace polywear
