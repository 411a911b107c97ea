// Verification of the closed-form equations of motion (WheelsetSystem::
// calcClosedFormDerivatives) and of the fixed-step Runge–Kutta–Merson that steps them,
// against Simbody: the same model realised by Simbody's multibody algorithm gives the
// same accelerations in any state to round-off, and Simbody's RungeKuttaMersonIntegrator
// the same trajectory, step for step, report for report.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/schema.h"
#include "model/simulation.h"
#include "model/vehicle_model.h"
#include "model/wheelset_system.h"
#include "plugins/plugin_host.h"
#include "reference_case.h"

namespace polywear::model {
namespace {

constexpr double kPi = 3.14159265358979323846;

/** Rail irregularities (vertical and lateral, different per rail) and a varying support:
every term of the forces is exercised. **/
std::shared_ptr<TrackInputs> wavyTrack() {
  auto in = std::make_shared<TrackInputs>();
  const double dx = 0.01;
  std::vector<double> zl, zr, yl, yr, f;
  for (int i = 0; i <= 2000; ++i) {
    const double x = dx * i;
    zl.push_back(30e-6 * std::sin(2 * kPi * x / 0.9));
    zr.push_back(20e-6 * std::sin(2 * kPi * x / 0.7 + 1.0));
    yl.push_back(0.4e-3 * std::sin(2 * kPi * x / 6.0));
    yr.push_back(0.3e-3 * std::sin(2 * kPi * x / 5.0 + 0.5));
    f.push_back(1.0 + 0.2 * std::sin(2 * kPi * x / 0.6));
  }
  in->rail_vertical_m[0] = TrackGrid(-1.0, dx, zl);
  in->rail_vertical_m[1] = TrackGrid(-1.0, dx, zr);
  in->rail_lateral_m[0] = TrackGrid(-1.0, dx, yl);
  in->rail_lateral_m[1] = TrackGrid(-1.0, dx, yr);
  in->support_factor = TrackGrid(-1.0, dx, f);
  return in;
}

struct Fixture {
  PluginHost host{{MODEL_FIXTURE_DIR}};
  VehicleModel model = buildVehicleModel(fixture::referenceModelJson());
  ContactHandle contact() {
    return host.createContact(Json{{"plugin", "fixture_hertz_linear"}, {"params", Json::object()}});
  }
  std::unique_ptr<WheelsetSystem> system() {
    RunSettings run;
    run.speed_m_s = 70.0 / 3.6;
    run.traction.mode = TractionSettings::Mode::Torque;
    run.traction.torque_Nm = 2000.0;
    auto sys = std::make_unique<WheelsetSystem>(model, run, contact(), contact());
    sys->setTrackInputs(wavyTrack());
    sys->setWheelOor(0, fixture::harmonicOor(7, 20e-6));
    sys->setWheelOor(1, fixture::harmonicOor(5, 15e-6));
    return sys;
  }
};

TEST(ClosedFormDynamics, CoversTheSlidingSleeperOnly) {
  Fixture f;
  EXPECT_TRUE(f.system()->hasClosedFormDynamics());
  Fixture planar;
  planar.model.sleeper.lateral_dof = true;
  RunSettings run;
  run.speed_m_s = 20.0;
  WheelsetSystem sys(planar.model, run, planar.contact(), planar.contact());
  EXPECT_FALSE(sys.hasClosedFormDynamics());
}

/** In states away from equilibrium in every coordinate and speed, the closed form gives
Simbody's ẏ. **/
TEST(ClosedFormDynamics, GivesSimbodysAccelerationsInAnyState) {
  Fixture f;
  auto sys = f.system();
  ASSERT_TRUE(sys->hasClosedFormDynamics());
  const std::vector<WheelsetSystem::Coordinate> coords = sys->coordinates();
  ASSERT_EQ(coords.size(), 7u);
  // Offsets per coordinate (yaw, roll, spin, vertical, longitudinal, lateral, sleeper) and
  // per speed: large against the static state, small enough to keep both wheels on.
  const double dq[7] = {3e-3, 1.5e-3, 0.7, -4e-5, 2e-4, 1.2e-3, 3e-5};
  const double du[7] = {0.08, -0.03, 0.9, 0.02, 0.05, -0.04, 0.01};
  for (int trial = 0; trial < 4; ++trial) {
    SimTK::State s = sys->initialState(0.013 * trial, 0.4 * trial);
    const double scale = trial == 0 ? 0.0 : 1.0 / trial;  // trial 0: the static state
    for (std::size_t c = 0; c < coords.size(); ++c) {
      sys->addToCoordinate(s, coords[c], false, scale * dq[c] * (c % 2 ? -1.0 : 1.0));
      sys->addToCoordinate(s, coords[c], true, scale * du[c]);
    }
    sys->system().realize(s, SimTK::Stage::Acceleration);
    const SimTK::Vector& ydot_simbody = s.getYDot();
    const int n = sys->stateSize();
    ASSERT_EQ(n, s.getNY());
    std::vector<double> y(static_cast<std::size_t>(n)), ydot(y.size());
    for (int i = 0; i < n; ++i) y[static_cast<std::size_t>(i)] = s.getY()[i];
    sys->calcClosedFormDerivatives(s.getTime(), y.data(), ydot.data());
    ASSERT_TRUE(sys->failure().empty()) << sys->failure();
    double largest = 0.0, worst = 0.0;
    for (int i = 0; i < n; ++i) {
      largest = std::max(largest, std::abs(ydot_simbody[i]));
      worst = std::max(worst, std::abs(ydot[static_cast<std::size_t>(i)] - ydot_simbody[i]));
    }
    std::printf("trial %d: largest |ydot| %.3g, largest difference %.3g\n", trial, largest, worst);
    for (int i = 0; i < n; ++i)
      // Round-off: measured up to 5e-16 of the largest |ẏ| (GCC and clang alike); a wrong
      // term would show at 1e-6 and more.
      EXPECT_NEAR(ydot[static_cast<std::size_t>(i)], ydot_simbody[i], 1e-14 * largest + 1e-14)
          << "trial " << trial << ", ydot[" << i << "] (largest |ydot| " << largest << ")";
  }
}

/** The closed-form stepping and Simbody's RungeKuttaMersonIntegrator at the same fixed
step give the same reports: the same times (steps and the interpolated reports at the
ends of advanceTo), the same states and contact forces to round-off. **/
TEST(ClosedFormDynamics, StepsAsSimbodysRungeKuttaMerson) {
  Fixture f;
  auto sys_closed = f.system(), sys_simbody = f.system();
  IntegratorSettings closed = defaultIntegratorSettings(), simbody = closed;
  ASSERT_EQ(closed.method, "rk_merson");
  ASSERT_GT(closed.fixed_step_s, 0.0);
  simbody.equations_of_motion = "simbody";
  Simulation a(*sys_closed, closed), b(*sys_simbody, simbody);
  EXPECT_TRUE(a.usesClosedForm());
  EXPECT_FALSE(b.usesClosedForm());
  a.initialize(sys_closed->initialState(0.0, 0.0, 1e-3));
  b.initialize(sys_simbody->initialState(0.0, 0.0, 1e-3));
  std::vector<StepRecord> ra, rb;
  // Report times that fall inside steps, on a step's end and after a pending step.
  for (double t_end : {0.01, 0.0537, 0.1, 0.10005, 0.25}) {
    a.advanceTo(t_end, [&](const StepRecord& r, const SimTK::State&) { ra.push_back(r); });
    b.advanceTo(t_end, [&](const StepRecord& r, const SimTK::State&) { rb.push_back(r); });
  }
  ASSERT_EQ(ra.size(), rb.size());
  ASSERT_GT(ra.size(), 900u);
  EXPECT_EQ(a.stepsTaken(), b.stepsTaken());
  double n_spread = 0.0, y_spread = 0.0, worst_n = 0.0, worst_y = 0.0, worst_yaw = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    ASSERT_EQ(ra[i].time_s, rb[i].time_s) << "report " << i;
    n_spread = std::max(n_spread, std::abs(rb[i].contact[0].output.normal_force_N - 122467.0));
    y_spread = std::max(y_spread, std::abs(rb[i].wheelset_y_m));
    for (int w = 0; w < 2; ++w)
      worst_n = std::max(worst_n, std::abs(ra[i].contact[w].output.normal_force_N -
                                           rb[i].contact[w].output.normal_force_N));
    worst_y = std::max(worst_y, std::abs(ra[i].wheelset_y_m - rb[i].wheelset_y_m));
    worst_yaw = std::max(worst_yaw, std::abs(ra[i].wheelset_yaw_rad - rb[i].wheelset_yaw_rad));
  }
  std::printf(
      "%zu reports; largest difference: normal force %.3g N of a %.3g N fluctuation, "
      "lateral %.3g m of %.3g m, yaw %.3g rad\n",
      ra.size(), worst_n, n_spread, worst_y, y_spread, worst_yaw);
  EXPECT_GT(n_spread, 1000.0) << "the excitation must make the normal force fluctuate";
  EXPECT_GT(y_spread, 1e-4) << "the lateral release must move the wheelset";
  // Round-off carried through 1000 steps of a damped system: measured 3e-13 of the
  // normal-force fluctuation, 2e-15 of the lateral travel and 4e-18 rad of yaw.
  EXPECT_LT(worst_n, 1e-11 * n_spread) << "normal force, N";
  EXPECT_LT(worst_y, 1e-12 * y_spread) << "lateral displacement, m";
  EXPECT_LT(worst_yaw, 1e-15) << "yaw, rad";
  // The State handed to the callback carries the reported time and coordinates.
  EXPECT_DOUBLE_EQ(a.state().getTime(), b.state().getTime());
  for (int i = 0; i < a.state().getNY(); ++i)
    EXPECT_NEAR(a.state().getY()[i], b.state().getY()[i],
                1e-12 * (1.0 + std::abs(b.state().getY()[i])));
}

}  // namespace
}  // namespace polywear::model
