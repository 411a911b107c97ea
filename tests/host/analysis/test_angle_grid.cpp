#include <gtest/gtest.h>

#include <cmath>

#include "analysis/angle_grid.h"
#include "analysis/fourier.h"

namespace polywear::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

/** A wear pattern sampled at irregular angles (like integrator steps with a spin rate
that fluctuates) comes out of the angle mapping, averaging and filter as the known
series: orders ≤ max_order kept, higher orders and the mean removed. **/
TEST(AngleGrid, KnownHarmonicsSurviveMappingAveragingAndFiltering) {
  auto kept = [](double t) { return 2e-12 * std::sin(5 * t + 0.3) + 0.5e-12 * std::cos(37 * t); };
  auto removed = [](double t) {
    return 1e-12 * std::sin(53 * t) + 0.4e-12 * std::sin(90 * t + 1.0);
  };
  const double mean = 7e-12;
  const std::size_t M = 4096;
  const double start = 1.234;  // any angle: the window does not start at 0
  const int revolutions = 5;
  AngleAccumulator acc(M, start, revolutions);
  // ~3000 samples per revolution with ±20 % jitter of the step.
  double theta = start - 0.01;
  unsigned seed = 12345;
  while (!acc.complete()) {
    acc.add(theta, mean + kept(theta) + removed(theta));
    seed = seed * 1664525u + 1013904223u;
    const double jitter = 0.8 + 0.4 * (seed >> 8) / static_cast<double>(1u << 24);
    theta += 2 * kPi / 3000.0 * jitter;
  }
  for (std::size_t j = 0; j < M; ++j) ASSERT_EQ(acc.counts()[j], revolutions) << j;
  const auto avg = acc.average();
  const auto W = calcTruncatedSeries(avg, 40, false);
  // Interpolation error of a cubic at h·n = 2π/3000·90 ≈ 0.19 for the fastest order is
  // ~ (hn)^4/128 ≈ 1e-5 of its amplitude; the kept orders are far better resolved.
  for (std::size_t j = 0; j < M; ++j) {
    const double t = 2 * kPi * static_cast<double>(j) / static_cast<double>(M);
    EXPECT_NEAR(W[j], kept(t), 2e-17) << j;
  }
}

TEST(AngleGrid, MergeAddsSegments) {
  AngleAccumulator a(64, 0.0, 1), b(64, 2 * kPi, 1);
  for (double t = -0.2; !a.complete(); t += 0.01) a.add(t, 1.0);
  for (double t = 2 * kPi - 0.2; !b.complete(); t += 0.01) b.add(t, 3.0);
  a.merge(b);
  for (std::size_t j = 0; j < 64; ++j) {
    EXPECT_EQ(a.counts()[j], 2);
    EXPECT_NEAR(a.average()[j], 2.0, 1e-12);
  }
}

}  // namespace
}  // namespace polywear::analysis
