#include <gtest/gtest.h>

#include <cmath>

#include "analysis/fourier.h"

namespace polywear::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> sampled(std::size_t M, const std::function<double(double)>& f) {
  std::vector<double> x(M);
  for (std::size_t j = 0; j < M; ++j)
    x[j] = f(2 * kPi * static_cast<double>(j) / static_cast<double>(M));
  return x;
}

TEST(Fourier, OrderSpectrumReadsAmplitudeAndPhaseOfSines) {
  const auto x = sampled(4096, [](double t) {
    return 3.0 + 2.0 * std::sin(5 * t + 0.7) + 0.5 * std::sin(13 * t - 2.0);
  });
  const OrderSpectrum s = calcOrderSpectrum(x, 40);
  EXPECT_NEAR(s.amplitude[5], 2.0, 1e-12);
  EXPECT_NEAR(s.phase_rad[5], 0.7, 1e-12);
  EXPECT_NEAR(s.amplitude[13], 0.5, 1e-12);
  EXPECT_NEAR(s.phase_rad[13], -2.0, 1e-12);
  for (int n : {1, 2, 4, 6, 12, 14, 40})
    EXPECT_LT(s.amplitude[static_cast<std::size_t>(n)], 1e-12) << n;
}

TEST(Fourier, TruncatedSeriesKeepsLowOrdersRemovesHighOrdersAndTheMean) {
  auto low = [](double t) { return 1e-9 * (std::sin(3 * t) + 0.3 * std::cos(40 * t + 1.0)); };
  auto high = [](double t) { return 1e-9 * (0.7 * std::sin(41 * t) + 0.2 * std::cos(200 * t)); };
  const auto x = sampled(4096, [&](double t) { return 5e-9 + low(t) + high(t); });
  const auto y = calcTruncatedSeries(x, 40, false);
  const auto expected = sampled(4096, low);
  for (std::size_t j = 0; j < y.size(); ++j) EXPECT_NEAR(y[j], expected[j], 1e-22) << j;
}

TEST(Fourier, LanczosSigmaDampsTheHighestOrdersOnly) {
  EXPECT_DOUBLE_EQ(lanczosSigma(0, 40), 1.0);
  EXPECT_NEAR(lanczosSigma(1, 40), std::sin(kPi / 41) / (kPi / 41), 1e-15);
  EXPECT_GT(lanczosSigma(1, 40), 0.999);
  EXPECT_LT(lanczosSigma(40, 40), 0.03);
  const auto x = sampled(1024, [](double t) { return std::sin(40 * t); });
  const auto y = calcTruncatedSeries(x, 40, true);
  EXPECT_NEAR(calcOrderSpectrum(y, 40).amplitude[40], lanczosSigma(40, 40), 1e-12);
}

TEST(Fourier, RoughnessLevelIsDecibelsReOneMicrometre) {
  EXPECT_NEAR(roughnessLevel_dB(10e-6), 20.0, 1e-12);
  EXPECT_NEAR(roughnessLevel_dB(1e-6), 0.0, 1e-12);
  EXPECT_NEAR(roughnessLevel_dB(0.1e-6), -20.0, 1e-12);
}

/** METHOD §4: after OOR − W with OOR = A sin(nθ), W = B sin(nθ + ϕ), the amplitude is
√(A² − 2AB cos ϕ + B²) and the phase atan(−B sin ϕ / (A − B cos ϕ)). **/
TEST(Fourier, UpdateFollowsThePhaseRule) {
  const int n = 7;
  const double A = 10e-6, B = 1e-6;
  for (double phi_deg : {0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0}) {
    const double phi = phi_deg * kPi / 180.0;
    const auto oor = sampled(4096, [&](double t) { return A * std::sin(n * t); });
    // Wear per revolution with amplification 1: W = B sin(nθ + ϕ), plus a mean that is removed.
    const auto wear = sampled(4096, [&](double t) { return 3e-6 + B * std::sin(n * t + phi); });
    const auto next = updateOor(oor, wear, 1.0, 40, false);
    const OrderSpectrum s = calcOrderSpectrum(next, 40);
    const double amp = std::sqrt(A * A - 2 * A * B * std::cos(phi) + B * B);
    const double phase = std::atan2(-B * std::sin(phi), A - B * std::cos(phi));
    EXPECT_NEAR(s.amplitude[n], amp, 1e-15) << phi_deg;
    EXPECT_NEAR(s.phase_rad[n], phase, 1e-9) << phi_deg;
    const bool grows = s.amplitude[n] > A;
    if (std::abs(std::cos(phi)) > 1e-9 + B / (2 * A)) {
      EXPECT_EQ(grows, std::cos(phi) < 0)
          << "anti-phase wear grows the order, in-phase wear shrinks it; phi " << phi_deg;
    }
  }
}

}  // namespace
}  // namespace polywear::analysis
