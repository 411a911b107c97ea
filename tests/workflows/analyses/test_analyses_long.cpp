// The full experiment files of models/experiments for the analyses (minutes each; CTest
// label `long`, left out of CI): each runs and writes its summary keys and figures.
#include <gtest/gtest.h>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

class AnalysesLong : public ::testing::TestWithParam<const char*> {};

TEST_P(AnalysesLong, RunsAndWritesItsSummaryAndFigures) {
  test::TempDir dir{"analyses_long"};
  const std::string name = GetParam();
  const test::CommandResult r =
      test::runPolywear({"run", (test::modelsDir() / "experiments" / (name + ".json")).string(),
                         "--out", (dir / "out").string(), "--quiet", "--jobs", "2"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const Json s = readJsonFile(dir / "out" / "summary.json");
  std::vector<std::string> keys, figures;
  const std::string type = s["type"];
  if (type == "wear_frf") {
    keys = {"frequency_Hz", "amplitude", "phase_deg", "tendency", "boundary_frequencies_Hz",
            "speeds"};
    figures = {"wear_frf", "tendency"};
  } else if (type == "convergence") {
    keys = {"revolutions", "std_m"};
    figures = {"convergence"};
  } else if (type == "linearity") {
    keys = {"relative_residual"};
    figures = {"linearity"};
  } else if (type == "compare_contact") {
    keys = {"labels", "models", "creep_contact", "frf", "evolution"};
    figures = {"creep_curves", "solve_cost", "tendency_overlay", "frf_overlay",
               "evolution_levels"};
    EXPECT_EQ(s["status"], "done");
    for (const Json& m : s["models"])
      for (const char* k : {"creep", "frf", "evolution"}) EXPECT_TRUE(m.contains(k)) << k;
  } else if (type == "contact_phase") {
    keys = {"frequency_Hz", "oor", "rail"};
    if (s["mode"] == "at_speed")
      figures = {"contact_phase_at_speed"};
    else
      figures = {"contact_phase_amplitude", "contact_phase_phase"};
  } else if (type == "wear_map") {
    keys = {"speeds_kmh", "cases"};
    figures = {"dominant_order"};
    figures.push_back(s["cases"].size() > 1 ? "wear_map_1" : "wear_map");
  } else if (type == "modes") {
    keys = {"speeds", "p2_rigid_contact_estimate_Hz"};
    figures = {"mode_shapes", "mode_frequencies"};
  } else if (type == "track_tendency") {
    keys = {"inputs", "orders", "prediction"};
    figures = {"tendency_by_input", "indicator"};
  }
  ASSERT_FALSE(keys.empty()) << type;
  for (const std::string& k : keys) EXPECT_TRUE(s.contains(k)) << k;
  for (const std::string& f : figures)
    EXPECT_TRUE(fs::exists(dir / "out" / "figures" / (f + ".png"))) << f;
  if (type == "wear_frf") {
    for (const Json& v : s["speeds"])
      for (const char* k : {"speed_kmh", "boundary_orders", "growing_orders", "dominant_order"})
        EXPECT_TRUE(v.contains(k)) << k;
  }
}

INSTANTIATE_TEST_SUITE_P(
    ExperimentFiles, AnalysesLong,
    ::testing::Values("wear_frf_oor", "wear_frf_rail", "wear_frf_multi_order_70kmh",
                      "wear_frf_multi_order_120kmh", "convergence_rail_c_over_5p3",
                      "convergence_fra_class5",
                      "convergence_fra_class5_full", "linearity_measured_oor_white_noise",
                      "contact_phase_order5", "contact_phase_order18_120kmh",
                      "wear_map_reference_40_200kmh", "wear_map_traction_braking",
                      "modes_reference", "track_tendency_fra5_vertical_70kmh",
                      "track_tendency_fra5_full_70kmh", "track_tendency_fra5_full_on_track_70kmh",
                      "compare_contact_reference_70kmh",
                      "compare_contact_reference_70kmh_traction"));

}  // namespace
}  // namespace polywear
