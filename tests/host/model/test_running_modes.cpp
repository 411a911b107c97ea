// Verification of the modes of the running system (model/linearisation.h, described by
// workflows/running_modes.h) against hand calculations: with the dampers taken out, the
// vertical motion of the model is the two-mass system of METHOD §5 and §12 — wheelset
// (m_w) on the primary springs k_p above and on the two contact springs k_c below, sleeper
// (m_s) between the contacts and the ballast k_b — whose two modes are the roots of a
// quadratic in ω². The contact stiffness is the Hertzian one of the running state,
// k = 3N/(2δ) per wheel, projected on the vertical. These tests know their answers
// independently of the code (closed forms); the linearisation runs in well under a
// second.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model/linearisation.h"
#include "model/vehicle_model.h"
#include "model/wheelset_system.h"
#include "plugins/plugin_host.h"
#include "reference_case.h"
#include "workflows/running_modes.h"

namespace polywear {
namespace {

constexpr double kPi = 3.14159265358979323846;

/** The reference model without its dampers, on ballast of the given stiffness (the
contact geometry table is built once). **/
model::VehicleModel undampedModel(double ballast_stiffness) {
  static const model::VehicleModel base = [] {
    Json m = model::fixture::referenceModelJson();
    m["primary_suspension"]["damping_vertical_N_s_per_m"] = 0.0;
    m["sleeper"]["ballast_damping_vertical_N_s_per_m"] = 0.0;
    return model::buildVehicleModel(m);
  }();
  model::VehicleModel m = base;
  m.sleeper.ballast_stiffness_vertical_N_per_m = ballast_stiffness;
  return m;
}

struct TwoMass {
  double lower_Hz, upper_Hz;
};

/** det([k_p + k_c − m_w ω², −k_c; −k_c, k_c + k_b − m_s ω²]) = 0. **/
TwoMass twoMassModes(double kp, double kc, double kb, double mw, double ms) {
  const double a = mw * ms, b = -(mw * (kc + kb) + ms * (kp + kc)),
               c = (kp + kc) * (kc + kb) - kc * kc;
  const double d = std::sqrt(b * b - 4 * a * c);
  return {std::sqrt((-b - d) / (2 * a)) / (2 * kPi), std::sqrt((-b + d) / (2 * a)) / (2 * kPi)};
}

struct Case {
  std::vector<RunningMode> modes;
  double kc = 0;  ///< vertical stiffness of both contacts
};

Case linearise(const model::VehicleModel& m, double speed_m_s) {
  static PluginHost host{{MODEL_FIXTURE_DIR}};
  auto contact = [] {
    return host.createContact(Json{{"plugin", "fixture_hertz_linear"}, {"params", Json::object()}});
  };
  model::RunSettings run;
  run.speed_m_s = speed_m_s;
  model::WheelsetSystem sys(m, run, contact(), contact());
  const SimTK::State s = sys.initialState();
  model::StepRecord rec;
  sys.calcStepRecord(s, rec);
  const double N = rec.contact[0].output.normal_force_N,
               delta = rec.contact[0].output.penetration_m;
  const double cg = std::cos(rec.contact[0].geometry.contact_angle_rad);
  Case c;
  c.kc = 2.0 * 1.5 * N / delta * cg * cg;
  c.modes = describeModes(model::calcLinearisation(sys, s), m);
  return c;
}

/** The symmetric oscillatory mode nearest to f. **/
RunningMode nearest(const std::vector<RunningMode>& modes, double f) {
  const std::optional<RunningMode> m = findModeNear(modes, f, false);
  EXPECT_TRUE(m.has_value());
  return m ? *m : RunningMode{};
}

TEST(RunningModes, VerticalModesOfTheReferenceTrackAreThoseOfTheTwoMassSystem) {
  const model::VehicleModel m = undampedModel(5.4e8);
  const Case c = linearise(m, 70.0 / 3.6);
  const TwoMass t = twoMassModes(2 * 2.9e6, c.kc, 5.4e8, 3562, 308);
  const RunningMode p2 = nearest(c.modes, t.lower_Hz), up = nearest(c.modes, t.upper_Hz);
  const double rigid = std::sqrt(5.4e8 / (3562.0 + 308.0)) / (2 * kPi);
  std::printf(
      "contact stiffness %.4g N/m; P2 %.3f Hz (two-mass %.3f Hz, METHOD §5 rigid contact %.3f "
      "Hz), '%s'; upper %.2f Hz (two-mass %.2f Hz), '%s'\n",
      c.kc, p2.mode.undamped_frequency_Hz, t.lower_Hz, rigid, p2.name.c_str(),
      up.mode.undamped_frequency_Hz, t.upper_Hz, up.name.c_str());
  EXPECT_NEAR(p2.mode.undamped_frequency_Hz, t.lower_Hz, 0.005 * t.lower_Hz);
  EXPECT_NEAR(up.mode.undamped_frequency_Hz, t.upper_Hz, 0.005 * t.upper_Hz);
  // The rigid-contact estimate of METHOD §5 is an upper bound: the contact springs in
  // series soften the support.
  EXPECT_GT(rigid, p2.mode.undamped_frequency_Hz);
  EXPECT_LT(rigid, 1.06 * p2.mode.undamped_frequency_Hz);
  // Named for what moves: wheelset and sleeper in phase, then against each other.
  EXPECT_EQ(p2.name.rfind("P2", 0), 0u) << p2.name;
  EXPECT_NE(up.name.find("against the sleeper"), std::string::npos) << up.name;
  EXPECT_FALSE(p2.antisymmetric);
  // With the dampers out, only the creep forces damp the vertical motion (through the
  // contact angle): a lightly damped mode.
  EXPECT_LT(p2.mode.damping_ratio, 0.02);
}

TEST(RunningModes, TheWheelsetRollsForeAndAftOnItsLongitudinalPrimarySprings) {
  // Rolling without slip ties the spin to the longitudinal motion (the creep stiffness is
  // far above the springs'), so the wheelset's spin inertia adds I/r0² to its mass:
  // f = √(2 k_x / (m_w + I_spin / r0²)) / 2π (hand calculation), lightly damped by creep.
  const model::VehicleModel m = undampedModel(5.4e8);
  const Case c = linearise(m, 70.0 / 3.6);
  const double r0 = m.geometry->centredRollingRadius();
  const double hand =
      std::sqrt(2 * 3.6e7 / (3562.0 + m.wheelset.spin_inertia_kg_m2 / (r0 * r0))) / (2 * kPi);
  const RunningMode x = nearest(c.modes, hand);
  std::printf("longitudinal %.4f Hz (hand %.4f Hz), damping ratio %.4f, '%s'\n",
              x.mode.undamped_frequency_Hz, hand, x.mode.damping_ratio, x.name.c_str());
  EXPECT_NEAR(x.mode.undamped_frequency_Hz, hand, 0.005 * hand);
  EXPECT_NE(x.name.find("longitudinal and spin"), std::string::npos) << x.name;
  EXPECT_LT(x.mode.damping_ratio, 0.05);
}

TEST(RunningModes, OnASoftTrackTheLowestModeIsTheBounceOnThePrimarySuspension) {
  // Ballast as soft as one primary spring: the contact (~1e9 N/m) is rigid against both,
  // and wheelset and sleeper bounce together on the primary springs and the ballast in
  // parallel, f = √((k_p + k_b)/(m_w + m_s)) / 2π (hand calculation).
  const double kb = 2.9e6, kp = 2 * 2.9e6;
  const model::VehicleModel m = undampedModel(kb);
  const Case c = linearise(m, 70.0 / 3.6);
  const double hand = std::sqrt((kp + kb) / (3562.0 + 308.0)) / (2 * kPi);
  const TwoMass t = twoMassModes(kp, c.kc, kb, 3562, 308);
  const RunningMode b = nearest(c.modes, hand);
  std::printf("bounce %.4f Hz (hand %.4f Hz, two-mass %.4f Hz), '%s'\n",
              b.mode.undamped_frequency_Hz, hand, t.lower_Hz, b.name.c_str());
  EXPECT_NEAR(b.mode.undamped_frequency_Hz, hand, 0.005 * hand);
  EXPECT_NEAR(b.mode.undamped_frequency_Hz, t.lower_Hz, 0.005 * t.lower_Hz);
  EXPECT_NE(b.name.find("in phase"), std::string::npos) << b.name;
}

}  // namespace
}  // namespace polywear
