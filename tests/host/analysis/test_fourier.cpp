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

// The coefficients of all orders at once (four orders per pass over the grid) and of one
// order alone are the same sums: equal bit for bit, for every order and for a number of
// orders that is not a multiple of four; and the values are those of the sines (closed
// form c_n = A e^{i(ϕ − π/2)}).
TEST(Fourier, OneOrderAloneEqualsItsCoefficientAmongAllOrders) {
  const auto x = sampled(1000, [](double t) {
    return 0.2 + std::sin(3 * t + 0.4) + 0.25 * std::sin(37 * t - 1.0) + 0.1 * std::cos(41 * t);
  });
  for (int max_order : {0, 3, 41, 42}) {
    const auto all = calcOrderCoefficients(x, max_order);
    ASSERT_EQ(all.size(), static_cast<std::size_t>(max_order) + 1);
    for (int n = 0; n <= max_order; ++n) {
      const std::complex<double> one = calcOrderCoefficient(x, n);
      EXPECT_EQ(one.real(), all[static_cast<std::size_t>(n)].real()) << max_order << " " << n;
      EXPECT_EQ(one.imag(), all[static_cast<std::size_t>(n)].imag()) << max_order << " " << n;
    }
  }
  const auto c = calcOrderCoefficients(x, 42);
  EXPECT_NEAR(std::abs(c[3] - std::polar(1.0, 0.4 - kPi / 2)), 0.0, 1e-13);
  EXPECT_NEAR(std::abs(c[37] - std::polar(0.25, -1.0 - kPi / 2)), 0.0, 1e-13);
  EXPECT_NEAR(std::abs(c[41] - std::complex<double>(0.1, 0.0)), 0.0, 1e-13);
  EXPECT_NEAR(c[0].real(), 0.4, 1e-13);
  EXPECT_NEAR(std::abs(c[42]), 0.0, 1e-13);
}

// The synthesis of all orders (four per pass over the grid) adds each point's terms in
// the order of n, as one order per pass adds them: the same bits as that sum written out
// here, for numbers of orders around the multiples of four; and the values of the sines
// the coefficients stand for (closed form).
TEST(Fourier, SynthesisFourOrdersAtATimeIsTheSumOrderByOrder) {
  const std::size_t M = 1000;
  for (std::size_t orders : {1u, 3u, 4u, 5u, 41u, 44u}) {
    std::vector<std::complex<double>> c(orders + 1);
    for (std::size_t n = 0; n <= orders; ++n)
      c[n] = std::polar(1.0 / (1.0 + static_cast<double>(n)), 0.37 * static_cast<double>(n));
    const std::vector<double> y = synthesiseSeries(c, M);
    ASSERT_EQ(y.size(), M);
    for (std::size_t j = 0; j < M; ++j) {
      double sum = 0.0;
      for (std::size_t n = 1; n <= orders; ++n) {
        const double t = 2 * kPi * static_cast<double>((n * j) % M) / static_cast<double>(M);
        sum += c[n].real() * std::cos(t) - c[n].imag() * std::sin(t);
      }
      EXPECT_NEAR(y[j], sum, 1e-14) << orders << " orders, point " << j;
    }
  }
  // Bit for bit against the one-order-per-pass sum over the same angle table: the
  // coefficients of calcOrderCoefficients synthesised back through four orders per pass
  // and through orders one at a time (synthesiseSeries of a single order each, added in
  // order).
  const auto x = sampled(M, [](double t) { return std::sin(3 * t + 0.4) + 0.3 * std::cos(9 * t); });
  const auto c = calcOrderCoefficients(x, 10);
  const std::vector<double> all = synthesiseSeries(c, M);
  std::vector<double> one_by_one(M, 0.0);
  for (std::size_t n = 1; n < c.size(); ++n) {
    std::vector<std::complex<double>> only(n + 1, 0.0);
    only[n] = c[n];
    const std::vector<double> part = synthesiseSeries(only, M);
    for (std::size_t j = 0; j < M; ++j) one_by_one[j] += part[j];
  }
  for (std::size_t j = 0; j < M; ++j) EXPECT_EQ(all[j], one_by_one[j]) << j;
  for (std::size_t j = 0; j < M; ++j) EXPECT_NEAR(all[j], x[j], 1e-13) << j;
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
