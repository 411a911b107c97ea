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
      {"evolution.frequency_domain.track_wear=sometimes", "/evolution/frequency_domain/track_wear"},
      {"evolution.frequency_domain.probe_start=moving", "/evolution/frequency_domain/probe_start"},
      {"evolution.frequency_domain.anti_phase_probe=never",
       "/evolution/frequency_domain/anti_phase_probe"}};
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
  // Both wheels start with the same OOR: iteration 1 runs the in-phase probe alone. The
  // rail harmonic on the left rail wears the left wheel only, so from iteration 2 on the
  // wheels differ and the anti-phase probe is run as well.
  EXPECT_FALSE(readJsonFile(out / "checkpoint" /
                            "iteration_00001.json")["frequency_domain"]["anti_phase_derived"]
                   .get<bool>());
  EXPECT_TRUE(cp["frequency_domain"]["anti_phase_derived"].get<bool>());
  const std::string transfer = test::readFile(out / "wear_transfer.csv");
  EXPECT_NE(transfer.find("\n1,1,left_in_phase,"), std::string::npos);
  EXPECT_EQ(transfer.find("\n1,1,left_anti_phase,"), std::string::npos);
  EXPECT_NE(transfer.find("\n3,1,left_anti_phase,"), std::string::npos);
  EXPECT_NE(transfer.find("\n3,1,right_left,"), std::string::npos);
  // The track (a rail harmonic on the left rail only) wears order 13 of the round wheels.
  const Json& e = cp["frequency_domain"]["track_wear_m"];
  const double l13 =
      std::hypot(e["left"]["real"][12].get<double>(), e["left"]["imag"][12].get<double>());
  const double l12 =
      std::hypot(e["left"]["real"][11].get<double>(), e["left"]["imag"][11].get<double>());
  EXPECT_GT(l13, 10.0 * l12);
}

TEST(EvolutionFrequencyDomain, AntiPhaseProbeAlwaysRunsBothProbesForTheSameOor) {
  // The wheels start with the same OOR and the rail harmonic lies under both rails, so
  // they stay the same: by default the in-phase probe alone; with `always` both, and the
  // model wear of wheels with the same OOR is the same either way (the anti-phase
  // transfer multiplies their zero difference), to round-off. Verification of the
  // identity, not only a regression guard.
  test::TempDir dir("evo_fd_always");
  const std::vector<std::string> base = {"excitations.1.params.rail=both",
                                         "evolution.frequency_domain.refresh_factor=100"};
  Json first[2];
  for (int always = 0; always < 2; ++always) {
    std::vector<std::string> sets = base;
    if (always) sets.push_back("evolution.frequency_domain.anti_phase_probe=always");
    fs::remove_all(dir / "out");
    const auto r = runShort(dir.path(), sets);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    first[always] = readJsonFile(dir / "out" / "checkpoint" / "iteration_00001.json");
    EXPECT_EQ(first[always]["frequency_domain"]["anti_phase_derived"].get<bool>(), always == 1);
  }
  const std::vector<double> a = first[0]["oor_m"]["left"].get<std::vector<double>>(),
                            b = first[1]["oor_m"]["left"].get<std::vector<double>>();
  ASSERT_EQ(a.size(), b.size());
  const std::vector<double> x0 =
      readJsonFile(dir / "out" / "checkpoint" / "iteration_00000.json")["oor_m"]["left"]
          .get<std::vector<double>>();
  double update = 0.0, diff = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    update = std::max(update, std::abs(b[j] - x0[j]));
    diff = std::max(diff, std::abs(a[j] - b[j]));
  }
  ASSERT_GT(update, 0.0);
  // Measured 1.5e-15 of the update: the two-probe matrix adds and takes away the
  // anti-phase transfer, a hundred times the in-phase one on this case.
  EXPECT_LT(diff, 1e-12 * update) << "the anti-phase transfer changed the wear of equal wheels";
}

/** Runs the short case with the settings `variant` added, in one go and resumed after
iteration 1, and compares the files; `anti_phase`: whether iteration 1 ran the anti-phase
probe. **/
void resumeEndsBitForBit(const std::vector<std::string>& variant, bool anti_phase) {
  SCOPED_TRACE(variant.front());
  test::TempDir dir("evo_fd_resume");
  std::vector<std::string> sets = {"evolution.frequency_domain.refresh_factor=3",
                                   "evolution.frequency_domain.track_wear=first_iteration"};
  sets.insert(sets.end(), variant.begin(), variant.end());
  test::writeFile(dir / "short.json", kShort);
  auto args = [&](const std::string& out, const std::string& jobs) {
    std::vector<std::string> a = {
        "run", (dir / "short.json").string(), "--out", out, "--quiet", "--jobs", jobs};
    for (const std::string& s : sets) {
      a.push_back("--set");
      a.push_back(s);
    }
    return a;
  };
  const std::map<std::string, std::string> env = {
      {"POLYWEAR_MODELS_DIR", test::modelsDir().string()}};
  const fs::path full = dir / "full", part = dir / "part";
  ASSERT_EQ(test::runPolywear(args(full.string(), "1"), env).exit_status, 0);
  const Json sf = readJsonFile(full / "summary.json");
  ASSERT_EQ(sf["refreshed_iterations"], Json::array({1})) << "a refresh would hide the restore";
  EXPECT_EQ(readJsonFile(full / "checkpoint" /
                         "iteration_00003.json")["frequency_domain"]["anti_phase_derived"]
                .get<bool>(),
            anti_phase);
  fs::copy(full, part, fs::copy_options::recursive);
  // What iterations 2 and 3 wrote is gone, so the files compared below are written anew.
  for (const char* f :
       {"checkpoint/iteration_00002.json", "checkpoint/iteration_00003.json", "oor_vs_angle.csv",
        "oor_orders.csv", "wear_vs_angle.csv", "wear_transfer.csv", "summary.json"})
    fs::remove(part / f);
  auto a = args(part.string(), "2");
  a.push_back("--resume");
  const auto r = test::runPolywear(a, env);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const char* f : {"oor_vs_angle.csv", "oor_orders.csv", "wear_vs_angle.csv",
                        "wear_transfer.csv", "checkpoint/iteration_00003.json"}) {
    std::string x = test::readFile(full / f), y = test::readFile(part / f);
    if (std::string(f).rfind("checkpoint", 0) == 0) {
      Json jx = Json::parse(x), jy = Json::parse(y);
      jx.erase("wall_s");
      jy.erase("wall_s");
      EXPECT_EQ(jx, jy) << f;
    } else {
      EXPECT_EQ(x, y) << f << " differs";
    }
  }
  Json sp = readJsonFile(part / "summary.json"), sf2 = sf;
  sp.erase("wall_time_s");
  sf2.erase("wall_time_s");
  EXPECT_EQ(sf2, sp);
}

TEST(EvolutionFrequencyDomain, ResumeFromACheckpointEndsBitForBitAndIndependentOfJobs) {
  // The transfer and the track wear come back from the checkpoint of iteration 1: with
  // the default refresh factor and track_wear = first_iteration iterations 2 and 3 use
  // them without a new simulation. Twice: the OOR on the left wheel alone (the wheels
  // differ from the start: both probes in iteration 1), and the rail harmonic on both
  // rails (the wheels stay the same: the in-phase probe alone).
  // (The round right wheel's orders move more than threefold relative to the mean
  // amplitude they are probed at; a larger refresh factor keeps iteration 1's transfer.)
  resumeEndsBitForBit(
      {"excitations.0.params.wheel=left", "evolution.frequency_domain.refresh_factor=100"}, true);
  resumeEndsBitForBit({"excitations.1.params.rail=both"}, false);
}

}  // namespace
}  // namespace polywear
