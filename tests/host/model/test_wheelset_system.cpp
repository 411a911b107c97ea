// Verification of the wheelset/track dynamics against closed forms and invariants.
// The contact model here is a test double (Hertz normal contact, linear creep); the
// contact plug-ins have their own tests.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/schema.h"
#include "model/simulation.h"
#include "model/vehicle_model.h"
#include "model/wheelset_system.h"
#include "plugins/plugin_host.h"
#include "reference_case.h"

namespace polywear::model {
namespace {

using fixture::harmonicOor;
using fixture::referenceModelJson;

constexpr double kPi = 3.14159265358979323846;

struct Fixture {
  PluginHost host{{MODEL_FIXTURE_DIR}};
  VehicleModel model = buildVehicleModel(referenceModelJson());
  ContactHandle contact() {
    return host.createContact(Json{{"plugin", "fixture_hertz_linear"}, {"params", Json::object()}});
  }
  std::unique_ptr<WheelsetSystem> system(double speed_m_s) {
    RunSettings run;
    run.speed_m_s = speed_m_s;
    return std::make_unique<WheelsetSystem>(model, run, contact(), contact());
  }
};

IntegratorSettings fixedStep(double h) {
  IntegratorSettings s = defaultIntegratorSettings();
  s.method = "rk3";
  s.fixed_step_s = h;
  return s;
}

/** Amplitude of the component of x(t) at frequency f (least squares on sin/cos). **/
double amplitudeAt(const std::vector<double>& t, const std::vector<double>& x, double f) {
  double ss = 0, sc = 0, cc = 0, xs = 0, xc = 0, xm = 0;
  for (double v : x) xm += v;
  xm /= static_cast<double>(x.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = std::sin(2 * kPi * f * t[i]), c = std::cos(2 * kPi * f * t[i]);
    ss += s * s;
    sc += s * c;
    cc += c * c;
    xs += (x[i] - xm) * s;
    xc += (x[i] - xm) * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (xs * cc - xc * sc) / det, b = (xc * ss - xs * sc) / det;
  return std::hypot(a, b);
}

TEST(WheelsetSystem, StaticWheelLoadIsPreloadPlusHalfTheWheelsetWeight) {
  Fixture f;
  auto sys = f.system(70.0 / 3.6);
  SimTK::State s = sys->initialState();
  StepRecord rec;
  sys->calcStepRecord(s, rec);
  const double Q = 105000.0 + 0.5 * 3562.0 * 9.81;
  EXPECT_DOUBLE_EQ(sys->staticWheelLoad(), Q);
  for (int side = 0; side < 2; ++side) {
    ASSERT_TRUE(rec.contact[side].in_contact);
    EXPECT_NEAR(rec.contact[side].force_G[2], Q, 1e-3 * Q)
        << "vertical contact force, side " << side;
  }
  // Equilibrium: no generalized acceleration to speak of (m/s², rad/s²).
  for (int i = 0; i < s.getNU(); ++i)
    EXPECT_LT(std::abs(s.getUDot()[i]), 1e-6) << "udot[" << i << "]";
}

TEST(WheelsetSystem, WithoutExcitationTheContactForcesStayConstant) {
  Fixture f;
  auto sys = f.system(70.0 / 3.6);
  Simulation sim(*sys, fixedStep(1e-4));
  sim.initialize(sys->initialState());
  double lo = 1e30, hi = -1e30, n0 = 0;
  sim.advanceTo(0.5, [&](const StepRecord& r, const SimTK::State&) {
    n0 = r.contact[0].output.normal_force_N;
    lo = std::min(lo, n0);
    hi = std::max(hi, n0);
  });
  // Round-off level of a 1.2e5 N force integrated over 5000 steps.
  EXPECT_LT(hi - lo, 1e-9 * n0) << "spread " << hi - lo << " N";
}

TEST(WheelsetSystem, SymmetricCaseGivesEqualLeftAndRightResponses) {
  Fixture f;
  auto sys = f.system(70.0 / 3.6);
  sys->setWheelOor(0, harmonicOor(7, 20e-6));
  sys->setWheelOor(1, harmonicOor(7, 20e-6));
  Simulation sim(*sys, fixedStep(1e-4));
  sim.initialize(sys->initialState());
  double worst = 0, scale = 0;
  sim.advanceTo(0.4, [&](const StepRecord& r, const SimTK::State&) {
    const ContactOutput &l = r.contact[0].output, &rr = r.contact[1].output;
    worst = std::max({worst, std::abs(l.normal_force_N - rr.normal_force_N),
                      std::abs(l.force_longitudinal_N - rr.force_longitudinal_N),
                      std::abs(l.force_lateral_N + rr.force_lateral_N)});  // lateral: mirror image
    scale = std::max(scale, std::abs(l.normal_force_N - 122467.0));
    EXPECT_NEAR(r.wheelset_y_m, 0.0, 1e-12);
    EXPECT_NEAR(r.wheelset_roll_rad, 0.0, 1e-12);
  });
  EXPECT_GT(scale, 1000.0) << "the OOR must excite a visible fluctuation";
  EXPECT_LT(worst, 1e-6 * scale);
}

TEST(WheelsetSystem, NoiseFloorIsFarBelowTheFluctuationOfA1umOor) {
  Fixture f;
  const double V = 70.0 / 3.6;
  auto quiet = f.system(V);
  Simulation simQuiet(*quiet, defaultIntegratorSettings());
  simQuiet.initialize(quiet->initialState());
  std::vector<double> t0, n0;
  simQuiet.advanceTo(0.6, [&](const StepRecord& r, const SimTK::State&) {
    t0.push_back(r.time_s);
    n0.push_back(r.contact[0].output.normal_force_N);
  });
  double mean = 0, var = 0;
  for (double v : n0) mean += v;
  mean /= static_cast<double>(n0.size());
  for (double v : n0) var += (v - mean) * (v - mean);
  const double noise = std::sqrt(var / static_cast<double>(n0.size()));

  auto excited = f.system(V);
  excited->setWheelOor(0, harmonicOor(10, 1e-6));
  excited->setWheelOor(1, harmonicOor(10, 1e-6));
  Simulation sim(*excited, defaultIntegratorSettings());
  sim.initialize(excited->initialState());
  std::vector<double> t, n;
  sim.advanceTo(0.6, [&](const StepRecord& r, const SimTK::State&) {
    if (r.time_s < 0.2) return;  // let the start transient of the OOR decay
    t.push_back(r.time_s);
    n.push_back(r.contact[0].output.normal_force_N);
  });
  const double f10 = 10.0 * V / (2 * kPi * 0.625);
  const double fluctuation = amplitudeAt(t, n, f10) / std::sqrt(2.0);  // RMS of the harmonic
  std::printf("noise floor %.3g N, 1 um order-10 fluctuation %.4g N (RMS) at %.2f Hz, ratio %.3g\n",
              noise, fluctuation, f10, fluctuation / std::max(noise, 1e-300));
  EXPECT_GT(fluctuation, 1000.0 * noise);
}

/** Lowest vertical mode of wheelset on the primary springs, contact springs (both
wheels, linearised Hertz k = 3N/(2δ)) and sleeper on ballast: the P2-like resonance. **/
double expectedP2Frequency(const WheelsetSystem& sys, const SimTK::State& s) {
  StepRecord rec;
  sys.calcStepRecord(s, rec);
  const double N = rec.contact[0].output.normal_force_N,
               delta = rec.contact[0].output.penetration_m;
  const double cg = std::cos(rec.contact[0].geometry.contact_angle_rad);
  const double kc = 2.0 * 1.5 * N / delta * cg * cg;  // vertical stiffness of both contacts
  const double kp = 2.0 * 2.9e6, kb = 5.4e8, mw = 3562, ms = 308;
  // det([kp+kc − mw ω², −kc; −kc, kc+kb − ms ω²]) = 0, lower root.
  const double a = mw * ms, b = -(mw * (kc + kb) + ms * (kp + kc)),
               c = (kp + kc) * (kc + kb) - kc * kc;
  const double w2 = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  return std::sqrt(w2) / (2 * kPi);
}

TEST(WheelsetSystem, SweptOorShowsTheWheelsetSleeperResonance) {
  Fixture f;
  const int order = 10;
  const double C = 2 * kPi * 0.625;
  std::vector<double> freq, amp;
  double f_expected = 0, f_simple = std::sqrt(5.4e8 / (3562.0 + 308.0)) / (2 * kPi);
  for (double fr = 44.0; fr <= 70.0; fr += 1.0) {
    const double V = fr * C / order;
    auto sys = f.system(V);
    sys->setWheelOor(0, harmonicOor(order, 5e-6));
    sys->setWheelOor(1, harmonicOor(order, 5e-6));
    const SimTK::State s0 = sys->initialState();
    if (f_expected == 0) f_expected = expectedP2Frequency(*sys, s0);
    Simulation sim(*sys, fixedStep(1e-4));
    sim.initialize(s0);
    std::vector<double> t, z;
    const double settle = 0.3, span = 20.0 / fr;  // twenty periods after the transient
    sim.advanceTo(settle + span, [&](const StepRecord& r, const SimTK::State&) {
      if (r.time_s < settle) return;
      t.push_back(r.time_s);
      z.push_back(r.sleeper_z_m);
    });
    freq.push_back(fr);
    amp.push_back(amplitudeAt(t, z, fr));
  }
  std::size_t k = 0;
  for (std::size_t i = 1; i < amp.size(); ++i)
    if (amp[i] > amp[k]) k = i;
  ASSERT_GT(k, 0u);
  ASSERT_LT(k + 1, amp.size());
  // Parabolic interpolation of the peak between the sweep points.
  const double y0 = amp[k - 1], y1 = amp[k], y2 = amp[k + 1];
  const double peak = freq[k] + 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2);
  std::printf(
      "P2: simulated peak %.2f Hz; two-mass estimate with contact stiffness %.2f Hz; "
      "rigid contact sqrt(kb/(mw+ms))/2pi %.2f Hz\n",
      peak, f_expected, f_simple);
  // The damped peak of the sleeper displacement sits a little below the undamped mode
  // (ballast damping ratio ≈ 0.05): 5 % covers that and the sweep resolution.
  EXPECT_NEAR(peak, f_expected, 0.05 * f_expected);
}

TEST(WheelsetSystem, LiftOffIsAContactLossErrorWithTimeAndPosition) {
  Fixture f;
  auto sys = f.system(70.0 / 3.6);
  // 0.5 mm of order 20 at 70 km/h (99 Hz) throws the wheels off the rails.
  sys->setWheelOor(0, harmonicOor(20, 5e-4));
  sys->setWheelOor(1, harmonicOor(20, 5e-4));
  Simulation sim(*sys, fixedStep(1e-4));
  sim.initialize(sys->initialState());
  int steps = 0;
  try {
    sim.advanceTo(0.5, [&](const StepRecord&, const SimTK::State&) { ++steps; });
    FAIL() << "expected contact loss";
  } catch (const ContactLossError& e) {
    EXPECT_EQ(e.side, 0u);
    EXPECT_GT(e.time_s, 0.0);
    EXPECT_NEAR(e.track_position_m, e.time_s * 70.0 / 3.6, 0.01);
    EXPECT_NE(std::string(e.what()).find("left wheel lost contact at t = "), std::string::npos)
        << e.what();
    EXPECT_GT(steps, 0);  // what came before was reported
  }
}

}  // namespace
}  // namespace polywear::model
