#include <gtest/gtest.h>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

TEST(CompareWear, TheExampleWritesCsvSummaryAndFigure) {
  test::TempDir dir("compare_wear");
  auto r = test::runPolywear(
      {"run", (test::modelsDir() / "experiments" / "compare_wear_reference_70kmh.json").string(),
       "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const Json s = readJsonFile(dir / "out" / "summary.json");
  EXPECT_EQ(s["type"], "compare_wear");
  ASSERT_EQ(s["models"].size(), 4u);
  for (const Json& m : s["models"]) {
    EXPECT_GT(m["mean_depth_m"].get<double>(), 0.0) << m["label"];
    EXPECT_GT(m["fluctuation_rms_m"].get<double>(), 0.0) << m["label"];
  }
  // Same contact history. KTH (Archard, p·|s| per element, one mild-wear k here) and
  // Zobory (frictional power density τ·s) integrate the same local frictional work: their
  // fluctuations coincide. USFD and BRR are both functions of Tγ (per area or not): they
  // coincide with each other. Across the two families the spin slip enters differently
  // (locally vs through Mz φ), but the shapes still go together (METHOD §9).
  const Json& c = s["correlation"]["left"];  // order: kth, usfd, brr, zobory
  EXPECT_GT(c[0][3].get<double>(), 0.99) << c.dump();
  EXPECT_GT(c[1][2].get<double>(), 0.95) << c.dump();
  EXPECT_GT(s["min_correlation"].get<double>(), 0.5) << c.dump();
  const std::string csv = test::readFile(dir / "out" / "wear_compare.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const char* col : {"angle_deg", "left_kth_wear_depth_m", "left_usfd_fluctuation_m",
                          "right_brr_normalised", "right_zobory_wear_depth_m"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  EXPECT_TRUE(fs::exists(dir / "out" / "figures" / "wear_compare.png"));
  EXPECT_TRUE(fs::exists(dir / "out" / "figures" / "wear_compare.gp"));
}

}  // namespace
}  // namespace polywear
