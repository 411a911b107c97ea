// Every experiment file in models/experiments/ runs as shipped and writes its summary
// and its report.
// Minutes to hours: label `long` (ctest -L long).
#include <gtest/gtest.h>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

TEST(ExperimentFiles, EachRunsAndWritesItsSummary) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(test::modelsDir() / "experiments"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  for (const fs::path& f : files) {
    test::TempDir dir("expfile");
    auto r = test::runPolywear(
        {"run", f.string(), "--out", (dir / "out").string(), "--quiet", "--jobs", "2"});
    // The full FRA class 5 case at the published amplification 1e4 stops at the OOR limit
    // (exit 3, the iterations done kept): its flange-contact wear, amplified 1e4 times,
    // changes the OOR by tens of µm per iteration (models/experiments/README.md).
    if (f.filename() == "evolution_fra5_full_sleepers_1000rev.json") {
      EXPECT_EQ(r.exit_status, 3) << f << "\n" << r.err;
      const Json s = readJsonFile(dir / "out" / "summary.json");
      EXPECT_EQ(s["status"], "failed") << f;
      EXPECT_TRUE(s.contains("oor_limit") && s["oor_limit"].is_object()) << f;
      EXPECT_TRUE(fs::exists(dir / "out" / "index.html")) << f << ": no report";
      continue;
    }
    EXPECT_EQ(r.exit_status, 0) << f << "\n" << r.err;
    if (r.exit_status != 0) continue;
    const Json s = readJsonFile(dir / "out" / "summary.json");
    EXPECT_EQ(s["type"], readJsonFile(f)["type"]) << f;
    EXPECT_TRUE(fs::exists(dir / "out" / "index.html")) << f << ": no report";
    std::printf("%s: done\n", f.filename().c_str());
  }
}

}  // namespace
}  // namespace polywear
