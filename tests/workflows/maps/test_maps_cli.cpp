// The speed map, the modes and the per-kind tendency through `polywear run` on the
// reference model, cut short by --set so that CI runs them in seconds. Regression guards
// of the contracts (summary keys, tables, figures), and one exact check: the map at one
// speed is the single-speed multi-order FRF (the same probe, the same phases).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

std::string experiment(const std::string& name) {
  return (test::modelsDir() / "experiments" / name).string();
}

class Maps : public ::testing::Test {
 protected:
  test::TempDir dir{"maps"};
  test::CommandResult runRaw(const std::string& file, const std::string& out,
                             const std::vector<std::string>& sets, int jobs = 1) {
    std::vector<std::string> args = {
        "run",    experiment(file),    "--out", (dir / out).string(), "--quiet",
        "--jobs", std::to_string(jobs)};
    for (const std::string& s : sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    return test::runPolywear(args);
  }
  Json run(const std::string& file, const std::string& out, const std::vector<std::string>& sets,
           int jobs = 1) {
    const test::CommandResult r = runRaw(file, out, sets, jobs);
    EXPECT_EQ(r.exit_status, 0) << r.err;
    if (r.exit_status != 0) return Json();
    return readJsonFile(dir / out / "summary.json");
  }
  void expectFigure(const std::string& out, const std::string& name) {
    EXPECT_TRUE(fs::exists(dir / out / "figures" / (name + ".gp"))) << name;
    EXPECT_TRUE(fs::exists(dir / out / "figures" / (name + ".png"))) << name;
  }
};

const std::vector<std::string> kShortMap = {"wear_map.first_order=1", "wear_map.last_order=12",
                                            "wear_map.revolutions=1", "wear_map.settling_s=0.3"};

TEST_F(Maps, TheMapAtOneSpeedIsTheSingleSpeedMultiOrderFrf) {
  std::vector<std::string> map = kShortMap;
  map.push_back("wear_map.speeds_kmh=[70]");
  const Json m = run("wear_map_reference_40_200kmh.json", "map", map);
  const Json f = run("wear_frf_multi_order_70kmh.json", "frf",
                     {"wear_frf.first_order=1", "wear_frf.last_order=12", "wear_frf.revolutions=1",
                      "wear_frf.settling_s=0.3", "integrator.fixed_step_s=1e-4"});
  ASSERT_TRUE(m.is_object() && f.is_object());
  // Compare the numbers of the summary of wear_frf with the map's table, order by order.
  std::vector<double> amp, phase;
  std::ifstream in(dir / "map" / "wear_map.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    amp.push_back(v[3]);
    phase.push_back(v[4]);
  }
  ASSERT_EQ(amp.size(), 12u);
  ASSERT_EQ(f["amplitude"].size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_NEAR(amp[i], f["amplitude"][i].get<double>(), 1e-9 * f["amplitude"][i].get<double>())
        << "order " << i + 1;
    EXPECT_NEAR(phase[i], f["phase_deg"][i].get<double>(), 1e-6) << "order " << i + 1;
  }
  const Json& v = m["cases"][0]["speeds"][0];
  EXPECT_EQ(v["growing_orders"], f["speeds"][0]["growing_orders"]);
  EXPECT_EQ(v["dominant_order"], f["speeds"][0]["dominant_order"]);
  ASSERT_EQ(v["boundaries"].size(), f["boundary_frequencies_Hz"].size());
  for (std::size_t b = 0; b < v["boundaries"].size(); ++b) {
    EXPECT_NEAR(v["boundaries"][b]["frequency_Hz"].get<double>(),
                f["boundary_frequencies_Hz"][b].get<double>(), 0.011);
    // Both label the boundary with the same mode.
    EXPECT_EQ(v["boundaries"][b]["mode"], f["boundary_modes"][b]["mode"]);
  }
}

TEST_F(Maps, AShortMapUnderTwoTractionsWritesItsContract) {
  std::vector<std::string> map = kShortMap;
  map.push_back("wear_map.speeds_kmh=[60,90,120]");
  map.push_back(R"(wear_map.tractions=[{"mode":"none"},{"mode":"torque","torque_Nm":15000}])");
  const Json s = run("wear_map_reference_40_200kmh.json", "map2", map, 2);
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["type"], "wear_map");
  ASSERT_EQ(s["cases"].size(), 2u);
  for (const Json& c : s["cases"]) {
    ASSERT_EQ(c["speeds"].size(), 3u);
    for (const Json& v : c["speeds"]) {
      for (const char* k : {"speed_kmh", "stable", "boundaries", "boundary_orders",
                            "growing_orders", "dominant_order"})
        EXPECT_TRUE(v.contains(k)) << k;
      for (const Json& b : v["boundaries"]) EXPECT_TRUE(b.contains("mode"));
    }
  }
  expectFigure("map2", "wear_map_1");
  expectFigure("map2", "wear_map_2");
  expectFigure("map2", "dominant_order");
  EXPECT_TRUE(fs::exists(dir / "map2" / "index.html"));
}

TEST_F(Maps, ModesAt70KmhIncludeP2) {
  const Json s = run("modes_reference.json", "modes", {"modes.speeds_kmh=[70]"});
  ASSERT_TRUE(s.is_object());
  ASSERT_EQ(s["speeds"].size(), 1u);
  bool p2 = false;
  for (const Json& m : s["speeds"][0]["modes"]) {
    for (const char* k : {"frequency_Hz", "undamped_frequency_Hz", "damping_ratio", "name",
                          "energy_shares", "shape"})
      EXPECT_TRUE(m.contains(k)) << k;
    if (m["name"].get<std::string>().rfind("P2", 0) == 0) {
      p2 = true;
      EXPECT_NEAR(m["undamped_frequency_Hz"].get<double>(), 56.5, 2.0);
    }
  }
  EXPECT_TRUE(p2);
  expectFigure("modes", "mode_shapes");
}

TEST_F(Maps, TrackTendencyOfThreeKindsWritesItsContract) {
  const Json s =
      run("track_tendency_fra5_full_70kmh.json", "kinds",
          {R"(track_tendency.inputs=["oor","cross_level","gauge"])", "track_tendency.last_order=8",
           "track_tendency.revolutions=1", "track_tendency.settling_s=0.3"},
          2);
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["type"], "track_tendency");
  for (const char* k : {"oor", "cross_level", "gauge"}) {
    ASSERT_TRUE(s["inputs"].contains(k)) << k;
    EXPECT_TRUE(s["inputs"][k].contains("growing_orders"));
    EXPECT_TRUE(s["inputs"][k].contains("largest_other_part_ratio"));
  }
  // A mirror-symmetric input (OOR in phase, gauge) leaves no left-right difference of
  // the wear at any order of its amplitude: the other part is round-off. (Cross level
  // leaves a mean part of second order, which is not checked here.)
  for (const char* k : {"oor", "gauge"})
    EXPECT_LT(s["inputs"][k]["largest_other_part_ratio"].get<double>(), 1e-6) << k;
  EXPECT_EQ(s["prediction"]["loop_change_dB"].size(), 8u);
  EXPECT_TRUE(fs::exists(dir / "kinds" / "indicator.csv"));
  expectFigure("kinds", "indicator");
  expectFigure("kinds", "tendency_by_input");
}

TEST_F(Maps, BadInputExitsTwoWithTheJsonPath) {
  struct Bad {
    std::string file, set, path;
  };
  const std::vector<Bad> cases = {
      {"wear_map_reference_40_200kmh.json", "wear_map.speeds_kmh=[]", "/wear_map/speeds_kmh"},
      {"wear_map_reference_40_200kmh.json", "wear_map.speeds_kmh=[70,0]", "/wear_map/speeds_kmh/1"},
      {"wear_map_reference_40_200kmh.json", "wear_map.speeds_kmh=[-40]", "/wear_map/speeds_kmh/0"},
      {"modes_reference.json", "modes.speeds_kmh=[]", "/modes/speeds_kmh"},
      {"track_tendency_fra5_full_70kmh.json", R"(track_tendency.inputs=["oor","rail_tilt"])",
       "/track_tendency/inputs/1"},
      {"track_tendency_fra5_full_70kmh.json", "track_tendency.track.source=file",
       "/track_tendency/track/file"}};
  int k = 0;
  for (const Bad& b : cases) {
    const std::string out = "bad" + std::to_string(k++);
    const test::CommandResult r = runRaw(b.file, out, {b.set});
    EXPECT_EQ(r.exit_status, 2) << b.set << "\n" << r.err;
    EXPECT_NE(r.err.find(b.path), std::string::npos) << b.set << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / out / "summary.json")) << b.set;
  }
}

}  // namespace
}  // namespace polywear
