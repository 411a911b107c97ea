// The FRA PSDs and their closed-form band variance (polywear/mechanics/track_psd.h),
// against the reference numbers of the convention and against quadrature.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "polywear/mechanics/track_psd.h"

namespace polywear::mechanics {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr TrackComponent kAll[4] = {TrackComponent::VerticalProfile, TrackComponent::Alignment,
                                    TrackComponent::CrossLevel, TrackComponent::Gauge};

/** Composite Simpson in u = ln Ω, where every FRA PSD is smooth and the 1/Ω² part flat. **/
double quadrature(const FraClass& fra, TrackComponent c, double w1, double w2) {
  const int n = 200000;
  const double a = std::log(w1), b = std::log(w2), h = (b - a) / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double u = a + i * h, w = std::exp(u);
    const double f = calcFraPsd(fra, c, w) * w;
    s += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return s * h / 3.0;
}

TEST(FraPsd, VerticalRmsOfTheConventionOverOneToFiftyMetres) {
  // The convention of polywear/mechanics/track_psd.h gives a vertical RMS over
  // wavelengths 1–50 m of 2.30 mm for class 6 and 5.71 mm for class 5, as the FRA source
  // quotes (three significant digits, so ± half a unit of the last).
  const double w1 = 2 * kPi / 50.0, w2 = 2 * kPi / 1.0;
  EXPECT_NEAR(
      std::sqrt(calcFraBandVariance(findFraClass(6), TrackComponent::VerticalProfile, w1, w2)) *
          1e3,
      2.30, 0.005);
  EXPECT_NEAR(
      std::sqrt(calcFraBandVariance(findFraClass(5), TrackComponent::VerticalProfile, w1, w2)) *
          1e3,
      5.71, 0.005);
}

TEST(FraPsd, PsdIsTheTabulatedFormulaInSi) {
  // At Ω = Ω_c: S_v = k A_v Ω_c² / (Ω_c² · 2Ω_c²) = k A_v / (2 Ω_c²), A in cm² → ·1e-4 m².
  const FraClass c6 = findFraClass(6);
  EXPECT_DOUBLE_EQ(calcFraPsd(c6, TrackComponent::VerticalProfile, 0.8245),
                   0.25 * 0.0339e-4 / (2.0 * 0.8245 * 0.8245));
  // Cross level at Ω = 0: 4 k A_v / Ω_s².
  EXPECT_DOUBLE_EQ(calcFraPsd(c6, TrackComponent::CrossLevel, 0.0),
                   4.0 * 0.25 * 0.0339e-4 / (0.4380 * 0.4380));
  EXPECT_DOUBLE_EQ(calcFraPsd(findFraClass(1), TrackComponent::Alignment, 0.8245),
                   0.25 * 3.3634e-4 / (2.0 * 0.8245 * 0.8245));
}

TEST(FraPsd, ClosedFormVarianceEqualsQuadratureForEveryClassAndComponent) {
  // Simpson's error with 2e5 intervals in ln Ω is far below 1e-10 relative.
  for (int cls = 1; cls <= 6; ++cls)
    for (TrackComponent c : kAll)
      for (const auto& [l1, l2] :
           {std::pair{50.0, 1.0}, std::pair{300.0, 0.1}, std::pair{7.0, 6.0}}) {
        const double w1 = 2 * kPi / l1, w2 = 2 * kPi / l2;
        const FraClass fra = findFraClass(cls);
        const double exact = calcFraBandVariance(fra, c, w1, w2);
        EXPECT_NEAR(exact, quadrature(fra, c, w1, w2), 1e-10 * exact)
            << "class " << cls << " " << trackComponentName(c) << " " << l1 << "-" << l2 << " m";
      }
}

TEST(FraPsd, NarrowCellsAddUpToTheBand) {
  // The generator gives every spectral line the variance of its cell; the cells must add
  // up to the band to round-off, also where the two partial fractions nearly cancel.
  const FraClass fra = findFraClass(5);
  for (TrackComponent c : kAll) {
    const double w1 = 2 * kPi / 50.0, w2 = 2 * kPi / 0.1;
    const int cells = 100000;
    double sum = 0.0;
    for (int i = 0; i < cells; ++i)
      sum +=
          calcFraBandVariance(fra, c, w1 + (w2 - w1) * i / cells, w1 + (w2 - w1) * (i + 1) / cells);
    const double whole = calcFraBandVariance(fra, c, w1, w2);
    EXPECT_NEAR(sum, whole, 1e-11 * whole) << trackComponentName(c);
  }
}

TEST(FraPsd, EqualBreakFrequenciesUseTheLimit) {
  FraClass fra = findFraClass(3);
  fra.omega_s_rad_per_m = fra.omega_c_rad_per_m;
  const double w1 = 0.01, w2 = 20.0;
  const double exact = calcFraBandVariance(fra, TrackComponent::Gauge, w1, w2);
  EXPECT_NEAR(exact, quadrature(fra, TrackComponent::Gauge, w1, w2), 1e-10 * exact);
  EXPECT_GT(calcFraBandVariance(fra, TrackComponent::CrossLevel, 0.0, 1.0), 0.0);
}

TEST(FraPsd, ClassOutsideOneToSixAndBadBandsAreRefused) {
  for (int bad : {0, 7, -1}) {
    try {
      findFraClass(bad);
      ADD_FAILURE() << "class " << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("[1, 6]"), std::string::npos) << e.what();
    }
  }
  const FraClass fra = findFraClass(4);
  EXPECT_THROW(calcFraBandVariance(fra, TrackComponent::VerticalProfile, 0.0, 1.0),
               std::invalid_argument);
  EXPECT_THROW(calcFraBandVariance(fra, TrackComponent::Alignment, 2.0, 1.0),
               std::invalid_argument);
  EXPECT_EQ(calcFraBandVariance(fra, TrackComponent::Gauge, 1.0, 1.0), 0.0);
  EXPECT_EQ(trackComponentFromName("cross_level"), TrackComponent::CrossLevel);
  EXPECT_THROW(trackComponentFromName("lateral"), std::invalid_argument);
}

}  // namespace
}  // namespace polywear::mechanics
