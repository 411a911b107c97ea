// The frequency-domain evolution loop (METHOD §3.1) against the time-domain loop of
// METHOD §3 on the same experiment: 10 iterations of the built-in default (measured-like
// OOR, no track excitation) and of the 13th-order rail irregularity, compared by the
// levels per order after the last iteration. Validation of the linear picture behind the
// frequency-domain loop, with the time-domain loop as reference: every order whose
// time-domain level is above −20 dB must agree within 1 dB.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

void compareMethods(const std::string& file) {
  test::TempDir dir("evo_methods");
  const auto r = test::runPolywear({"run", (test::modelsDir() / "experiments" / file).string(),
                                    "--out", (dir / "out").string(), "--quiet", "--jobs", "2"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const Json s = readJsonFile(dir / "out" / "summary.json");
  ASSERT_EQ(s["method"], "compare_methods");
  EXPECT_EQ(s["iterations_done"], 10);
  EXPECT_TRUE(fs::exists(dir / "out" / "figures" / "methods_levels.png"));
  const double floor_dB = s["compared_above_dB"];
  std::printf(
      "%s: wall time %.1f s time domain, %.1f s frequency domain (ratio %.1f); H derived "
      "in iterations %s\n",
      file.c_str(), s["wall_time_time_domain_s"].get<double>(),
      s["wall_time_frequency_domain_s"].get<double>(), s["speed_ratio"].get<double>(),
      s["refreshed_iterations"].dump().c_str());
  int compared = 0;
  for (const char* w : {"left", "right"}) {
    const Json& t = s[w]["level_time_domain_dB"];
    const Json& f = s[w]["level_frequency_domain_dB"];
    std::printf("%s wheel: order, time domain dB, frequency domain dB, difference dB\n", w);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double lt = t[i].is_number() ? t[i].get<double>() : -1e9;
      const double lf = f[i].is_number() ? f[i].get<double>() : -1e9;
      std::printf("  %2zu %8.2f %8.2f %+7.2f%s\n", i + 1, lt, lf, lf - lt,
                  lt > floor_dB ? "" : "  (not compared)");
      if (lt <= floor_dB) continue;
      ++compared;
      EXPECT_NEAR(lf, lt, 1.0) << file << ", " << w << " wheel, order " << i + 1;
    }
  }
  std::printf(
      "max |difference| over the compared orders: %.2f dB\n",
      s["max_abs_difference_dB"].is_number() ? s["max_abs_difference_dB"].get<double>() : -1.0);
  EXPECT_GT(compared, 0);
}

TEST(EvolutionMethods, DefaultCaseFrequencyDomainMatchesTimeDomainWithin1dB) {
  compareMethods("default_evolution_compare_methods.json");
}

TEST(EvolutionMethods, RailOrder13FrequencyDomainMatchesTimeDomainWithin1dB) {
  compareMethods("evolution_rail_order13_70kmh_compare_methods.json");
}

}  // namespace
}  // namespace polywear
