// Verification of the creep curves of compare_contact (workflows/creep_curves.h) with the
// contact plug-ins as the program loads them: at small creepage each model's slope is
// Kalker's linear coefficient on the same ellipse (Kalker 1990) within the accuracy the
// model claims, and at large creepage each one saturates at μN within 1 %. The answers
// come from closed forms, not from the code under test:
// - hertz_linear: Kalker's linear theory itself, to round-off.
// - hertz_fastsim: in adhesion the traction of a strip is linear in x, which the
//   midpoint march integrates exactly; the strips sample the force per strip, ∝ a(y)² ∝
//   1 − y²/b², at their centres, and the midpoint rule on a parabola over 2b in ny strips
//   overestimates its integral 4b/3 by dy²/(6b), dy = 2b/ny: C11 and C22 are Kalker's times
//   1 + 1/(2 ny²) exactly, whatever nx. Spin makes the traction of a strip quadratic in
//   x, (a² − x²) φ/(2 L3), whose midpoint sum over nx elements exceeds its integral by
//   1/(2 nx²); the strips then sample a(y)³, not a polynomial (its derivative is singular
//   at y = ±b, so the error falls as ny^−2.5): the lateral force of spin is Kalker's times
//   1 + 1/(2 nx²) within 0.2/ny².
// - hertz_she: the cubic F/μN = β − β²/3 + β³/27 (Shen, Hedrick & Elkins 1983) at
//   β = 1e-3, the load of the slope test: the ratio is 1 − β/3 + β²/27 for every
//   coefficient.
// - hertz_polach: (kA + kS)/2 of Kalker's for one creepage at a time, since
//   kA ε/(1 + (kA ε)²) + arctan(kS ε) → (kA + kS) ε where Kalker's line is 2ε (Polach
//   2005); the lateral force of spin is Kalker's (Polach 1999, not reduced); no spin
//   moment. In full slip Polach's friction falls with the slip velocity w,
//   μ = μ0 ((1 − A) e^(−B w) + A) (Polach 2005): the force saturates at that μ times N.
// - a user's own plug-in from a plug-in path, F = μN tanh(|F_lin|/μN): Kalker's slope
//   times tanh(β)/β, and μN.
#include <gtest/gtest.h>

#include <cmath>

#include "plugins/plugin_host.h"
#include "polywear/mechanics/hertz.h"
#include "polywear/mechanics/kalker.h"
#include "support/test_support.h"
#include "workflows/creep_curves.h"

namespace polywear {
namespace {

const PluginHost& host() {
  static const PluginHost h({test::buildDir() / "bin" / "plugins", FIXTURE_PLUGIN_DIR});
  return h;
}

ContactHandle make(const std::string& name, Json params = Json::object()) {
  Json section = {{"plugin", name}, {"params", params}};
  Diagnostics diag;
  host().validateSection(PluginKind::Contact, section, "/contact", diag, SchemaContext{});
  diag.throwIfAny();
  return host().createContact(section);
}

/** A wheel tread on a rail crown: rolling radius 0.625 m, crown R300, 122 kN (a/b ≈ 0.9). **/
ContactInput treadContact() {
  ContactInput in;
  in.material = {8.2e10, 0.28, 0.3};
  in.speed_m_s = 70.0 / 3.6;
  in.normal_force_N = 122.5e3;
  in.curvatures.wheel_rolling_1_per_m = 1.0 / 0.625;
  in.curvatures.rail_transverse_1_per_m = 1.0 / 0.3;
  return in;
}

/** A narrow ellipse (a/b ≈ 0.4): a flange-root-like contact, 60 kN. **/
ContactInput narrowContact() {
  ContactInput in = treadContact();
  in.normal_force_N = 60e3;
  in.curvatures.rail_transverse_1_per_m = 1.0 / 0.04;
  return in;
}

struct Ratios {
  double c11, c22, c23_force, c23_moment, c33;
};

Ratios ratiosOf(const creep::InitialSlopes& s) {
  const mechanics::KalkerCoefficients& k = s.reference.kalker;
  return {s.c11 / k.c11, s.c22 / k.c22, s.c23_lateral_force / k.c23, s.c23_spin_moment / k.c23,
          s.c33 / k.c33};
}

TEST(CreepCurves, TheReferenceIsKalkerOnTheHertzEllipse) {
  const ContactInput in = treadContact();
  const creep::LinearReference r = creep::calcLinearReference(in);
  const mechanics::HertzContact h = mechanics::calcHertzFromForce(
      in.curvatures, in.normal_force_N, mechanics::youngsModulus(in.material), 0.28);
  EXPECT_DOUBLE_EQ(r.a_m, h.a_m);
  EXPECT_DOUBLE_EQ(r.b_m, h.b_m);
  const mechanics::KalkerCoefficients k = mechanics::calcKalkerCoefficients(h.a_m, h.b_m, 0.28);
  EXPECT_EQ(r.kalker.c11, k.c11);
  EXPECT_EQ(r.kalker.c33, k.c33);
  // ξ* is where −Fx = G a b C11 ξ reaches μN.
  const Creepage s = r.saturationScale();
  EXPECT_NEAR(8.2e10 * h.a_m * h.b_m * k.c11 * s.longitudinal, 0.3 * 122.5e3, 1e-9);
  EXPECT_NEAR(8.2e10 * std::pow(h.a_m * h.b_m, 1.5) * k.c23 * s.spin_1_per_m, 0.3 * 122.5e3, 1e-9);
}

TEST(CreepCurves, LinearTheoryHasKalkersSlopes) {
  for (const ContactInput& in : {treadContact(), narrowContact()}) {
    const Ratios r = ratiosOf(creep::calcInitialSlopes(make("hertz_linear"), in));
    for (double v : {r.c11, r.c22, r.c23_force, r.c23_moment, r.c33}) EXPECT_NEAR(v, 1.0, 1e-12);
  }
}

TEST(CreepCurves, FastsimSlopesCarryTheMidpointErrorOfItsStrips) {
  struct Grid {
    int nx, ny;
  };
  for (const ContactInput& in : {treadContact(), narrowContact()})
    for (const Grid g : {Grid{10, 10}, Grid{20, 20}, Grid{40, 40}, Grid{20, 10}, Grid{10, 40}}) {
      const Ratios r = ratiosOf(
          creep::calcInitialSlopes(make("hertz_fastsim", {{"nx", g.nx}, {"ny", g.ny}}), in));
      const double strips = 1.0 + 1.0 / (2.0 * g.ny * g.ny);
      EXPECT_NEAR(r.c11, strips, 1e-9) << g.nx << "x" << g.ny;
      EXPECT_NEAR(r.c22, strips, 1e-9) << g.nx << "x" << g.ny;
      EXPECT_NEAR(r.c23_force / (1.0 + 1.0 / (2.0 * g.nx * g.nx)), 1.0, 0.2 / (g.ny * g.ny))
          << g.nx << "x" << g.ny;
      // The spin moment is not Kalker's: the simplified theory has one spin flexibility
      // for both spin terms (fastsim.h), which FASTSIM does not claim to match C33 with;
      // it is reported, not asserted, beyond its sign.
      EXPECT_GT(r.c33, 0.0);
      EXPECT_GT(r.c23_moment, 0.0);
    }
}

TEST(CreepCurves, SheFollowsItsCubicAtSmallCreepage) {
  const double beta = 1e-3;  // the default fraction of the scale: β = |F_lin| / μN
  for (const ContactInput& in : {treadContact(), narrowContact()}) {
    const Ratios r = ratiosOf(creep::calcInitialSlopes(make("hertz_she"), in, beta));
    for (double v : {r.c11, r.c22, r.c23_force, r.c23_moment, r.c33})
      EXPECT_NEAR(v, 1.0 - beta / 3.0 + beta * beta / 27.0, 1e-12);
  }
}

TEST(CreepCurves, PolachReducesTheSlopeByTheMeanOfItsFactors) {
  for (const ContactInput& in : {treadContact(), narrowContact()}) {
    const Ratios d = ratiosOf(creep::calcInitialSlopes(make("hertz_polach"), in));
    // Defaults kA = 1, kS = 0.4; the next term is of order ε² ~ 1e-6.
    EXPECT_NEAR(d.c11, 0.7, 1e-5);
    EXPECT_NEAR(d.c22, 0.7, 1e-5);
    EXPECT_NEAR(d.c23_force, 1.0, 1e-5);
    EXPECT_TRUE(std::isnan(d.c23_moment)) << "Polach's method has no spin moment";
    EXPECT_TRUE(std::isnan(d.c33));
    const Ratios one = ratiosOf(creep::calcInitialSlopes(
        make("hertz_polach", {{"k_A", 1.0}, {"k_S", 1.0}, {"friction_decay_B_s_per_m", 0.0}}), in));
    EXPECT_NEAR(one.c11, 1.0, 1e-5);
    EXPECT_NEAR(one.c22, 1.0, 1e-5);
  }
}

TEST(CreepCurves, AUsersOwnPluginFromAPluginPathHasItsClosedFormSlope) {
  const double beta = 1e-3;
  const Ratios r =
      ratiosOf(creep::calcInitialSlopes(make("fixture_tanh_creep"), treadContact(), beta));
  for (double v : {r.c11, r.c22, r.c23_force, r.c23_moment, r.c33})
    EXPECT_NEAR(v, std::tanh(beta) / beta, 1e-12);
}

/** |F| / μN at `factor` times the saturation creepage of one direction (or of all). **/
double fullSlip(const ContactHandle& m, const ContactInput& base, const Creepage& direction,
                double factor) {
  const Creepage s = creep::calcLinearReference(base).saturationScale();
  const Creepage end = {factor * direction.longitudinal * s.longitudinal,
                        factor * direction.lateral * s.lateral,
                        factor * direction.spin_1_per_m * s.spin_1_per_m};
  const std::vector<creep::CreepPoint> c = creep::calcCreepCurve(m, base, end, 2);
  EXPECT_EQ(c.front().out.force_longitudinal_N, 0.0);
  EXPECT_EQ(c.front().out.force_lateral_N, 0.0);
  return creep::resultantOverMuN(c.back().out, base.material.friction_coefficient);
}

TEST(CreepCurves, EveryModelSaturatesAtMuNWithinOnePercent) {
  const std::vector<Creepage> directions = {
      {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {1.0 / std::sqrt(2.0), 1.0 / std::sqrt(2.0), 0.0}};
  const double factor = 200.0;  // the experiment's default saturation_factor
  for (const ContactInput& in : {treadContact(), narrowContact()})
    for (const Creepage& d : directions) {
      for (const char* name : {"hertz_fastsim", "hertz_linear", "hertz_she", "fixture_tanh_creep"})
        EXPECT_NEAR(fullSlip(make(name), in, d, factor), 1.0, 0.01) << name;
      EXPECT_NEAR(fullSlip(make("hertz_fastsim", {{"nx", 10}, {"ny", 10}}), in, d, factor), 1.0,
                  0.01);
      // Polach with constant friction approaches μ0 N as 1 − 2(1/kS − 1/kA)/(π ε); at 200
      // times the scale ε = 50π, a deficit of 0.6 %.
      EXPECT_NEAR(
          fullSlip(make("hertz_polach", {{"friction_decay_B_s_per_m", 0.0}}), in, d, factor), 1.0,
          0.01);
      // With its falling friction, at μ(w) N, w = V |(ξ, η)|.
      const Creepage s = creep::calcLinearReference(in).saturationScale();
      const double w = in.speed_m_s * factor *
                       std::hypot(d.longitudinal * s.longitudinal, d.lateral * s.lateral);
      const double mu_ratio = (1.0 - 0.4) * std::exp(-0.6 * w) + 0.4;
      EXPECT_NEAR(fullSlip(make("hertz_polach"), in, d, factor) / mu_ratio, 1.0, 0.01);
    }
}

TEST(CreepCurves, TheCurveRunsFromZeroToItsEnd) {
  const ContactInput in = treadContact();
  const Creepage end = {2e-3, -1e-3, 0.3};
  const std::vector<creep::CreepPoint> c = creep::calcCreepCurve(make("hertz_she"), in, end, 5);
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].s, 0.0);
  EXPECT_EQ(c[4].s, 1.0);
  EXPECT_EQ(c[2].creepage.longitudinal, 1e-3);
  EXPECT_EQ(c[4].creepage.spin_1_per_m, 0.3);
  for (std::size_t i = 1; i < c.size(); ++i)
    EXPECT_GT(creep::resultantOverMuN(c[i].out, 0.3), creep::resultantOverMuN(c[i - 1].out, 0.3));
}

TEST(CreepCurves, SolveTimeIsPositiveAndSmall) {
  // Regression guard of the timing helper: one linear solve takes well under a millisecond.
  ContactInput in = treadContact();
  in.creepage = {1e-3, 0.0, 0.1};
  const double t = creep::calcSolveTime_s(make("hertz_linear"), in, 3, 0.005);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 1e-3);
}

}  // namespace
}  // namespace polywear
