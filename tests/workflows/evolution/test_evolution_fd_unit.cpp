// The arithmetic of the frequency-domain evolution loop (wheelset_transfer.h), without a
// simulation. Verification: every expected value is a closed form — the per-order
// recursion X_{m+1} = (1 − kH) X_m solved as a power, and the in-/anti-phase separation
// of a 2×2 transfer that a synthetic linear wheelset is built from.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/fourier.h"
#include "workflows/wheelset_transfer.h"

namespace polywear {
namespace {

using frf::Complex;
constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kM = 256;
constexpr int kN = 8;

std::vector<double> harmonic(int n, double amplitude, double phase) {
  std::vector<double> x(kM);
  for (std::size_t j = 0; j < kM; ++j)
    x[j] = amplitude * std::sin(n * 2.0 * kPi * static_cast<double>(j) / kM + phase);
  return x;
}

std::vector<double> plus(std::vector<double> a, const std::vector<double>& b) {
  for (std::size_t j = 0; j < a.size(); ++j) a[j] += b[j];
  return a;
}

WheelsetTransfer uniformTransfer(Complex ll, Complex lr, Complex rl, Complex rr) {
  WheelsetTransfer t;
  t.per_order.assign(kN + 1, {ll, lr, rl, rr});
  return t;
}

TEST(FrequencyDomainEvolution, EachOrderScalesByOneMinusKHPerIteration) {
  // Orders 3 and 5 inside the kept range, order 20 above it and a mean: those two stay.
  const std::array<std::vector<double>, 2> x0 = {
      plus(plus(harmonic(3, 2e-6, 0.4), harmonic(5, 1e-6, -1.0)), harmonic(20, 0.5e-6, 0.0)),
      plus(harmonic(3, 1.5e-6, 2.0), std::vector<double>(kM, 3e-6))};
  const Complex h(0.3e-6, -0.5e-6);
  const double k = 1e6;
  const WheelsetTransfer t = uniformTransfer(h, 0.0, 0.0, h);
  std::array<std::vector<double>, 2> x = x0;
  const int m = 10;
  for (int i = 0; i < m; ++i) x = updateOorFrequencyDomain(x, t, {}, k, false);
  const Complex factor = std::pow(Complex(1.0) - k * h, m);
  for (int w = 0; w < 2; ++w) {
    const auto c0 = analysis::calcOrderCoefficients(x0[w], 20),
               c = analysis::calcOrderCoefficients(x[w], 20);
    for (int n = 1; n <= kN; ++n)
      EXPECT_NEAR(std::abs(c[n] - factor * c0[n]), 0.0, 1e-12 * (1e-6 + std::abs(c0[n])))
          << "wheel " << w << " order " << n;
    EXPECT_NEAR(std::abs(c[20] - c0[20]), 0.0, 1e-18);  // above max_order: not worn
    EXPECT_NEAR(c[0].real(), c0[0].real(), 1e-18);      // the mean is not worn either
  }
}

TEST(FrequencyDomainEvolution, CrossTermsGiveThePowersOfTheInAndAntiPhaseEigenvalues) {
  // A symmetric wheelset: H = [[a, b], [b, a]] has the eigenvectors (1, 1) and (1, −1)
  // with the eigenvalues a + b and a − b.
  const Complex a(0.2e-6, 0.1e-6), b(-0.05e-6, 0.3e-6);
  const double k = 1e6;
  const WheelsetTransfer t = uniformTransfer(a, b, b, a);
  const std::vector<double> s = harmonic(4, 1e-6, 0.3), d = harmonic(4, 0.5e-6, 1.1);
  std::vector<double> minus_d = d;
  for (double& v : minus_d) v = -v;
  std::array<std::vector<double>, 2> x = {plus(s, d), plus(s, minus_d)};
  const auto cs = analysis::calcOrderCoefficients(s, kN)[4],
             cd = analysis::calcOrderCoefficients(d, kN)[4];
  const int m = 7;
  for (int i = 0; i < m; ++i) x = updateOorFrequencyDomain(x, t, {}, k, false);
  const Complex gs = std::pow(Complex(1.0) - k * (a + b), m),
                gd = std::pow(Complex(1.0) - k * (a - b), m);
  const Complex left = analysis::calcOrderCoefficients(x[0], kN)[4],
                right = analysis::calcOrderCoefficients(x[1], kN)[4];
  EXPECT_NEAR(std::abs(left - (gs * cs + gd * cd)), 0.0, 1e-18);
  EXPECT_NEAR(std::abs(right - (gs * cs - gd * cd)), 0.0, 1e-18);
}

TEST(FrequencyDomainEvolution, TrackWearAloneIsRemovedKTimesPerIteration) {
  const std::array<std::vector<double>, 2> x0 = {std::vector<double>(kM, 0.0),
                                                 std::vector<double>(kM, 0.0)};
  std::array<std::vector<Complex>, 2> e = {std::vector<Complex>(kN + 1, 0.0),
                                           std::vector<Complex>(kN + 1, 0.0)};
  e[0][6] = Complex(1e-12, -2e-12);
  e[1][2] = Complex(-3e-12, 0.0);
  const double k = 1e6;
  std::array<std::vector<double>, 2> x = x0;
  for (int i = 0; i < 5; ++i)
    x = updateOorFrequencyDomain(x, uniformTransfer(0.0, 0.0, 0.0, 0.0), e, k, false);
  EXPECT_NEAR(std::abs(analysis::calcOrderCoefficients(x[0], kN)[6] + 5.0 * k * e[0][6]), 0.0,
              1e-18);
  EXPECT_NEAR(std::abs(analysis::calcOrderCoefficients(x[1], kN)[2] + 5.0 * k * e[1][2]), 0.0,
              1e-18);
}

/** A linear wheelset of known transfer H(n), probed as makeWearProbe does it. **/
frf::Probe syntheticProbe(const std::function<std::array<Complex, 4>(int)>& H, bool anti_phase) {
  return [H, anti_phase](const frf::HarmonicExcitation& e) {
    std::vector<Complex> xl(kN + 1, 0.0), xr(kN + 1, 0.0);
    for (std::size_t i = 0; i < e.orders.size(); ++i) {
      // A sin(nθ + φ) has c_n = A e^{i(φ − π/2)} (fourier.h).
      const Complex c = std::polar(e.amplitudes_m[i], e.phases_rad[i] - kPi / 2.0);
      xl[e.orders[i]] = c;
      xr[e.orders[i]] = anti_phase ? -c : c;
    }
    std::vector<Complex> wl(kN + 1, 0.0), wr(kN + 1, 0.0);
    for (int n = 1; n <= kN; ++n) {
      const auto h = H(n);
      wl[n] = h[0] * xl[n] + h[1] * xr[n];
      wr[n] = h[2] * xl[n] + h[3] * xr[n];
    }
    const std::vector<double> gl = analysis::synthesiseSeries(wl, kM),
                              gr = analysis::synthesiseSeries(wr, kM),
                              ol = analysis::synthesiseSeries(xl, kM),
                              orr = analysis::synthesiseSeries(xr, kM);
    std::vector<double> mean(kM), half_diff(kM), exc(kM);
    for (std::size_t j = 0; j < kM; ++j) {
      mean[j] = 0.5 * (gl[j] + gr[j]);
      half_diff[j] = 0.5 * (gl[j] - gr[j]);
      exc[j] = 0.5 * (ol[j] + (anti_phase ? -orr[j] : orr[j]));
    }
    frf::ProbeGrids g;
    g.excitation = exc;
    g.responses = anti_phase ? std::vector<std::vector<double>>{half_diff, mean}
                             : std::vector<std::vector<double>>{mean, half_diff};
    return g;
  };
}

/** An asymmetric wheelset (H_LR ≠ H_RL, H_LL ≠ H_RR), different at every order. **/
std::array<Complex, 4> asymmetricTransfer(int n) {
  return {Complex(1e-7 * n, -2e-8), Complex(-3e-8, 1e-8 * n), Complex(5e-9 * n, 4e-8),
          Complex(2e-8, -1e-7 / n)};
}

/** Multi-order probe settings of orders 1..kN with the phases of `seed`. **/
frf::MultiOrderSettings multiOrderSettings(std::uint64_t seed) {
  frf::MultiOrderSettings ms;
  ms.speed_m_s = 20.0;
  ms.first_order = 1;
  ms.last_order = kN;
  ms.amplitude_m = 1e-6;
  ms.seed = seed;
  ms.circumference_m = 3.0;
  return ms;
}

TEST(FrequencyDomainEvolution, InAndAntiPhaseProbesSeparateAllFourEntries) {
  const auto H = asymmetricTransfer;
  frf::MultiOrderSettings ms = multiOrderSettings(7);
  for (int n = 1; n <= kN; ++n) ms.amplitudes_m.push_back(1e-7 * n);  // per-order amplitudes
  const WheelsetTransfer t =
      wheelsetTransferFrom(frf::calcMultiOrderFrf(ms, syntheticProbe(H, false)),
                           frf::calcMultiOrderFrf(ms, syntheticProbe(H, true)));
  ASSERT_EQ(t.maxOrder(), kN);
  for (int n = 1; n <= kN; ++n)
    for (int e = 0; e < 4; ++e)
      EXPECT_NEAR(std::abs(t.per_order[n][e] - H(n)[e]), 0.0, 1e-12 * std::abs(H(n)[e]))
          << "order " << n << " entry " << e;
}

// Wheels with the same OOR: the in-phase probe alone gives their wear exactly, whatever
// the anti-phase transfer is (it multiplies a zero difference). Closed form: the recursion
// of the first test with H = H_LL + H_LR.
TEST(FrequencyDomainEvolution, TheInPhaseProbeAloneEvolvesWheelsWithTheSameOor) {
  const auto H = asymmetricTransfer;
  const frf::MultiOrderSettings ms = multiOrderSettings(3);
  const WheelsetTransfer t =
      wheelsetTransferInPhase(frf::calcMultiOrderFrf(ms, syntheticProbe(H, false)));
  EXPECT_FALSE(t.has_anti_phase);
  ASSERT_EQ(t.maxOrder(), kN);
  for (int n = 1; n <= kN; ++n) {
    EXPECT_NEAR(std::abs(t.inPhase(n, 0) - (H(n)[0] + H(n)[1])), 0.0, 1e-12 * std::abs(H(n)[0]));
    EXPECT_NEAR(std::abs(t.inPhase(n, 1) - (H(n)[2] + H(n)[3])), 0.0, 1e-12 * std::abs(H(n)[2]));
    EXPECT_EQ(t.antiPhase(n, 0), Complex(0.0, 0.0));
    EXPECT_EQ(t.antiPhase(n, 1), Complex(0.0, 0.0));
  }
  const std::vector<double> x0 = plus(harmonic(2, 2e-6, 0.4), harmonic(7, 1e-6, -1.0));
  std::array<std::vector<double>, 2> x = {x0, x0};
  const double k = 1e6;
  x = updateOorFrequencyDomain(x, t, {}, k, false);
  const auto c0 = analysis::calcOrderCoefficients(x0, kN);
  for (int w = 0; w < 2; ++w) {
    const auto c = analysis::calcOrderCoefficients(x[w], kN);
    for (int n : {2, 7}) {
      const Complex h = w == 0 ? H(n)[0] + H(n)[1] : H(n)[2] + H(n)[3];
      EXPECT_NEAR(std::abs(c[n] - (1.0 - k * h) * c0[n]), 0.0, 1e-12 * std::abs(c0[n]))
          << "wheel " << w << " order " << n;
    }
  }
}

// The test that decides whether the anti-phase probe is needed: identical wheels and
// round-off far below the tolerance count as the same OOR; a difference of 1e-6 of an
// order (or of the floor, for an order that is absent) does not.
TEST(FrequencyDomainEvolution, WheelsDifferOnlyBeyondRoundOff) {
  const std::vector<double> x = plus(harmonic(3, 2e-6, 0.4), harmonic(5, 1e-6, -1.0));
  auto coeffs = [](const std::vector<double>& l, const std::vector<double>& r) {
    return std::array<std::vector<Complex>, 2>{analysis::calcOrderCoefficients(l, kN),
                                               analysis::calcOrderCoefficients(r, kN)};
  };
  const double floor_m = 0.1e-6;
  EXPECT_FALSE(wheelsDiffer(coeffs(x, x), floor_m));
  std::vector<double> rounded = x;
  for (std::size_t j = 0; j < kM; ++j)
    rounded[j] *= 1.0 + 1e-15 * std::sin(0.37 * static_cast<double>(j));
  EXPECT_FALSE(wheelsDiffer(coeffs(x, rounded), floor_m));
  EXPECT_TRUE(wheelsDiffer(coeffs(x, plus(x, harmonic(5, 1e-12, 0.0))), floor_m));
  EXPECT_TRUE(wheelsDiffer(coeffs(x, plus(x, harmonic(8, 1e-15, 0.0))), floor_m));
  EXPECT_FALSE(wheelsDiffer(coeffs(x, plus(x, harmonic(8, 1e-18, 0.0))), floor_m));
}

}  // namespace
}  // namespace polywear
