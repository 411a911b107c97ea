// evolution.method = frequency_domain through the command line: its configuration keys
// are checked like every other key (exit 2, JSON path, allowed values), and a short run
// writes the time-domain outputs plus the method's own. Regression guards; the method's
// arithmetic is verified in test_evolution_fd_unit, its agreement with the time-domain
// loop in test_evolution_methods.
#include <gtest/gtest.h>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

const char* kShort = R"({
  "type": "evolution",
  "speed_kmh": 70,
  "excitations": [{"plugin": "oor", "params": {"wheel": "both", "source": "file", "file": "oor/measured_like.csv"}},
                  {"plugin": "rail_harmonic", "params": {"waves_per_circumference": 13, "amplitude_um": 2, "component": "vertical", "rail": "left"}}],
  "evolution": {"iterations": 3, "revolutions": 1, "points_per_revolution": 1024, "amplification": 1e6,
                "max_order": 20, "settling_revolutions": 0.5, "method": "frequency_domain",
                "frequency_domain": {"refresh_factor": 1.05, "probe_settling_revolutions": 0.5}}
})";

test::CommandResult runShort(const fs::path& dir, const std::vector<std::string>& sets) {
  test::writeFile(dir / "short.json", kShort);
  std::vector<std::string> args = {"run", (dir / "short.json").string(), "--out",
                                   (dir / "out").string(), "--quiet"};
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return test::runPolywear(args, {{"POLYWEAR_MODELS_DIR", test::modelsDir().string()}});
}

TEST(EvolutionFrequencyDomain, BadKeysExitWithStatus2AndTheirPaths) {
  test::TempDir dir("evo_fd_bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"evolution.method=spectral", "/evolution/method"},
      {"evolution.frequency_domain.refresh_factor=1", "/evolution/frequency_domain/refresh_factor"},
      {"evolution.frequency_domain.min_probe_amplitude_um=0",
       "/evolution/frequency_domain/min_probe_amplitude_um"},
      {"evolution.frequency_domain.probe_revolutions=0",
       "/evolution/frequency_domain/probe_revolutions"},
      {"evolution.frequency_domain.track_wear=sometimes",
       "/evolution/frequency_domain/track_wear"}};
  for (const auto& [set, path] : cases) {
    const auto r = runShort(dir.path(), {set});
    EXPECT_EQ(r.exit_status, 2) << set << "\n" << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << set << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "summary.json")) << set << ": something was written";
  }
  // The allowed values are named.
  const auto r = runShort(dir.path(), {"evolution.method=spectral"});
  for (const char* v : {"time_domain", "frequency_domain", "compare_methods"})
    EXPECT_NE(r.err.find(v), std::string::npos) << r.err;
}

TEST(EvolutionFrequencyDomain, ShortRunWritesTheOutputsOfTheLoopAndItsOwn) {
  test::TempDir dir("evo_fd_run");
  const auto r = runShort(dir.path(), {});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const fs::path out = dir / "out";
  const Json s = readJsonFile(out / "summary.json");
  EXPECT_EQ(s["method"], "frequency_domain");
  EXPECT_EQ(s["status"], "done");
  EXPECT_EQ(s["iterations_done"], 3);
  ASSERT_EQ(s["left"]["level_dB"].size(), 4u);
  EXPECT_EQ(s["left"]["level_dB"][3].size(), 20u);
  // H is derived in iteration 1; with a refresh factor of 1.05 the measured-like OOR's
  // orders move far enough in one update to derive it again.
  ASSERT_TRUE(s["refreshed_iterations"].is_array());
  ASSERT_GE(s["refreshed_iterations"].size(), 2u);
  EXPECT_EQ(s["refreshed_iterations"][0], 1);
  for (const char* f :
       {"oor_vs_angle.csv", "oor_orders.csv", "wear_vs_angle.csv", "wear_transfer.csv",
        "figures/roughness_levels.png", "figures/oor_polar.png", "figures/wear_per_iteration.png",
        "checkpoint/iteration_00003.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const Json cp = readJsonFile(out / "checkpoint" / "iteration_00003.json");
  ASSERT_TRUE(cp.contains("frequency_domain"));
  EXPECT_EQ(cp["frequency_domain"]["transfer"]["left_right"]["real"].size(), 20u);
  // The track (a rail harmonic on the left rail only) wears order 13 of the round wheels.
  const Json& e = cp["frequency_domain"]["track_wear_m"];
  const double l13 =
      std::hypot(e["left"]["real"][12].get<double>(), e["left"]["imag"][12].get<double>());
  const double l12 =
      std::hypot(e["left"]["real"][11].get<double>(), e["left"]["imag"][11].get<double>());
  EXPECT_GT(l13, 10.0 * l12);
}

}  // namespace
}  // namespace polywear
