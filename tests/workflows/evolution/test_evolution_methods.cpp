// The frequency-domain evolution loop (METHOD §3.1) against the time-domain loop of
// METHOD §3 on the same experiment: 10 iterations of the built-in default (measured-like
// OOR, no track excitation) and of the 13th-order rail irregularity, compared by the
// levels per order after the last iteration. Validation of the linear picture behind the
// frequency-domain loop, with the time-domain loop as reference: every order whose
// time-domain level is above −20 dB must agree within 1 dB. And the wear transfer the
// frequency-domain loop derives from a short probe run started on the periodic orbit,
// against the same probe run after a long settling from rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <cstdio>
#include <map>
#include <sstream>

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

/** The in-phase wear transfer of the left wheel per order, as the first iteration of the
default case by the frequency-domain loop derives it with these probe settings. **/
std::map<int, std::complex<double>> firstTransfer(const std::string& start, double settle,
                                                  int revolutions) {
  test::TempDir dir("evo_probe_start");
  const auto r = test::runPolywear(
      {"run",
       (test::modelsDir() / "experiments" / "default_evolution_compare_methods.json").string(),
       "--out", (dir / "out").string(), "--quiet", "--set", "evolution.method=frequency_domain",
       "--set", "evolution.iterations=1", "--set",
       "evolution.frequency_domain.probe_start=" + start, "--set",
       "evolution.frequency_domain.probe_settling_revolutions=" + std::to_string(settle), "--set",
       "evolution.frequency_domain.probe_revolutions=" + std::to_string(revolutions)});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  std::map<int, std::complex<double>> h;
  std::istringstream csv(test::readFile(dir / "out" / "wear_transfer.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("iteration,order,entry,probe_amplitude_um,transfer_real,transfer_imag", 0),
            0u)
      << line;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    if (f.size() < 6 || f[2] != "left_in_phase") continue;
    h[std::stoi(f[1])] = {std::stod(f[4]), std::stod(f[5])};
  }
  return h;
}

double largestDifference(const std::map<int, std::complex<double>>& a,
                         const std::map<int, std::complex<double>>& ref) {
  double d = 0.0, largest = 0.0;
  for (const auto& [n, h] : ref) {
    largest = std::max(largest, std::abs(h));
    d = std::max(d, std::abs(a.at(n) - h));
  }
  return d / largest;
}

// A probe run started on the periodic orbit (model::calcPeriodicState) gives after 0.1
// revolutions of settling the transfer that a run from rest gives only after a long
// settling (40 revolutions, recorded over 2: the spin mode's transient, 13 % smaller
// each revolution, is then 4e-3 of its start). Measured: 0.8 % of the largest |H_n|
// (2.1 % for a run from rest with the 1 revolution of settling that was the default
// before); from rest with 0.1 revolutions it is tens of per cent off.
TEST(EvolutionMethods, ATransferProbedFromThePeriodicOrbitIsThatOfALongSettledRun) {
  const auto reference = firstTransfer("static_equilibrium", 40, 2);
  ASSERT_EQ(reference.size(), 40u);
  const double periodic = largestDifference(firstTransfer("periodic", 0.1, 1), reference);
  const double from_rest =
      largestDifference(firstTransfer("static_equilibrium", 0.1, 1), reference);
  const double from_rest_1 =
      largestDifference(firstTransfer("static_equilibrium", 1, 1), reference);
  std::printf(
      "largest |H_n - H_n(40 revolutions from rest)| / largest |H_n|, 1 revolution recorded: "
      "periodic start, 0.1 revolutions of settling %.2f %%; from rest, 0.1 revolutions %.1f %%, "
      "1 revolution %.2f %%\n",
      100 * periodic, 100 * from_rest, 100 * from_rest_1);
  EXPECT_LT(periodic, 0.015);
  EXPECT_GT(from_rest, 0.1);
}

}  // namespace
}  // namespace polywear
