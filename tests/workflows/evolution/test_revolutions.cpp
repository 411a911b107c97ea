// The one routine that runs a wheelset for revolutions and maps each step onto the
// wheel's angle grid (workflows/revolutions.h), checked against what is known without
// it: the OOR read at the contact, mapped back onto the angle grid and averaged over the
// revolutions, is the OOR the wheel was given (the contact's material angle is the
// angle the OOR is a function of), to the accuracy of the interpolations; every grid
// point is filled once per revolution, and each single revolution gives the same.
// Verification of the mapping, not of physics.
#include <gtest/gtest.h>

#include <cmath>

#include "core/schema.h"
#include "model/linearisation.h"
#include "model/simulation.h"
#include "support/test_support.h"
#include "workflows/revolutions.h"
#include "workflows/simulation_case.h"

namespace polywear {
namespace {

constexpr double kPi = 3.14159265358979323846;

SimulationCase smoothTrackCase() {
  Json config = {{"type", "simulate"}, {"excitations", Json::array()}};
  Diagnostics d;
  SchemaContext ctx;
  ctx.search_dirs = {test::modelsDir()};
  validateSchema(experimentSchema(Json::object()), config, "", d, ctx);
  EXPECT_TRUE(d.empty());
  return simulationCaseFrom(config);
}

/** The smooth-track system of smoothTrackCase with harmonic OOR of amplitude_m: order
7 on the left wheel, order 3 (phase 0.3 rad) on the right, on grids of M points. **/
struct OorSystem {
  SimulationCase c;
  std::unique_ptr<model::WheelsetSystem> system;
  std::array<std::vector<double>, 2> oor;
};
OorSystem oorSystem(const PluginHost& host, std::size_t M, double amplitude_m) {
  OorSystem o;
  o.c = smoothTrackCase();
  o.system = makeWheelsetSystem(o.c, host);
  for (std::uint32_t w = 0; w < 2; ++w) {
    o.oor[w].resize(M);
    const int order = w == 0 ? 7 : 3;
    for (std::size_t j = 0; j < M; ++j)
      o.oor[w][j] =
          amplitude_m *
          std::cos(order * 2 * kPi * static_cast<double>(j) / static_cast<double>(M) + 0.3 * w);
    o.system->setWheelOor(w, model::PeriodicGrid(o.oor[w]));
  }
  const double x_span = 4.0 * o.c.circumference_m() + 5.0;
  model::ExcitationSet none(host, Json::array());
  const ExcitationSetup setup =
      excitationSetup(o.c, 0, 0, o.c.run.track_start_m - 1.0, o.c.run.track_start_m + x_span);
  none.prepare(setup);
  o.system->setTrackInputs(none.sampleTrack(setup, o.c.rail_sample_step_m));
  return o;
}

TEST(Revolutions, TheOorReadAtTheContactMapsBackOntoTheGridItWasGivenOn) {
  const PluginHost host({test::buildDir() / "bin" / "plugins"});
  const std::size_t M = 512;
  const double amplitude_m = 5e-6;
  OorSystem o = oorSystem(host, M, amplitude_m);
  const SimulationCase& c = o.c;
  model::WheelsetSystem* system = o.system.get();
  const std::array<std::vector<double>, 2>& oor = o.oor;

  // Two cubic interpolations stand between the grid given and the grid mapped: the
  // wheel's OOR between its grid points, and the mapping between the integrator's steps
  // (shorter than the grid spacing). Each errs by O((n Δθ)⁴) of the amplitude for order
  // n and grid spacing Δθ = 2π/M: 5e-5 for order 7, 2e-6 for order 3 (measured: 8e-6 and
  // 6e-7). A sample mapped to the wrong angle errs by n Δθ, ~0.1.
  auto tolerance = [&](std::uint32_t w) {
    const double n_dtheta = (w == 0 ? 7.0 : 3.0) * 2 * kPi / static_cast<double>(M);
    return std::pow(n_dtheta, 4) * amplitude_m;
  };

  RevolutionWindow window;
  window.start_angle_rad = 1.0;  // any angle: the grid is the wheel's, not the run's
  window.settling_revolutions = 0.5;
  window.revolutions = 2;
  window.points_per_revolution = M;
  window.channels = 2;
  window.per_revolution_channel = 0;
  double last_progress = 0.0;
  const RevolutionGrids g = runRevolutions(
      *system, c.integrator, window,
      [](std::uint32_t, const model::ContactRecord& r, double* v) {
        v[0] = r.oor_m;
        v[1] = 1.0;
      },
      [&](double done) { last_progress = done; });

  EXPECT_GT(g.steps, 100);
  EXPECT_GE(last_progress, 2.5);  // settling and the recorded revolutions turned
  for (std::uint32_t w = 0; w < 2; ++w) {
    const std::vector<double> mapped = g.average(w, 0);
    ASSERT_EQ(mapped.size(), M);
    double worst = 0.0;
    for (std::size_t j = 0; j < M; ++j) worst = std::max(worst, std::abs(mapped[j] - oor[w][j]));
    EXPECT_LT(worst, tolerance(w)) << "wheel " << w;
    for (std::size_t j = 0; j < M; ++j) {
      EXPECT_EQ(g.window[w][0].counts()[j], 2) << "grid point " << j;
      EXPECT_DOUBLE_EQ(g.average(w, 1)[j], 1.0);
    }
    ASSERT_EQ(g.per_revolution[w].size(), 2u);
    for (const analysis::AngleAccumulator& a : g.per_revolution[w]) {
      const std::vector<double> one = a.average();
      double worst_one = 0.0;
      for (std::size_t j = 0; j < M; ++j)
        worst_one = std::max(worst_one, std::abs(one[j] - oor[w][j]));
      EXPECT_LT(worst_one, tolerance(w)) << "wheel " << w;
    }
  }
}

// A window that opens at once (no settling): the grid points between the start and the
// end of the first step are interpolated from the initial state's sample and the first
// steps', so every point is filled once per revolution and the OOR maps back as well as
// after settling (before, those points were left empty and averaged as zero wear).
TEST(Revolutions, AWindowThatOpensAtOnceFillsEveryGridPoint) {
  const PluginHost host({test::buildDir() / "bin" / "plugins"});
  const std::size_t M = 512;
  const double amplitude_m = 5e-6;
  OorSystem o = oorSystem(host, M, amplitude_m);
  RevolutionWindow window;
  window.start_angle_rad = 1.0;
  window.settling_revolutions = 0.0;
  window.revolutions = 1;
  window.points_per_revolution = M;
  const RevolutionGrids g = runRevolutions(
      *o.system, o.c.integrator, window,
      [](std::uint32_t, const model::ContactRecord& r, double* v) { v[0] = r.oor_m; });
  for (std::uint32_t w = 0; w < 2; ++w) {
    const double n_dtheta = (w == 0 ? 7.0 : 3.0) * 2 * kPi / static_cast<double>(M);
    const std::vector<double> mapped = g.average(w, 0);
    for (std::size_t j = 0; j < M; ++j) {
      ASSERT_EQ(g.window[w][0].counts()[j], 1) << "wheel " << w << ", grid point " << j;
      EXPECT_NEAR(mapped[j], o.oor[w][j], std::pow(n_dtheta, 4) * amplitude_m)
          << "wheel " << w << ", grid point " << j;
    }
  }
}

// model::calcPeriodicState against the definition of a periodic orbit: run for one
// period of the OOR's forcing (one turn of the wheel, 2π/Ω), the system comes back to the
// state it started from, to what the first-order picture leaves out. From the static
// equilibrium it does not: the OOR sets off the free modes, above all the lightly damped
// fore-and-aft and spin mode (about 20 Hz, damping ratio 0.005), and a turn later they are
// still there. Measured as the mismatch after one turn over the swing of the periodic
// response during it, for the wheelset's height, its fore-and-aft position and its spin
// rate (5 µm of orders 7 and 3): periodic start 0.22 %, 0.34 %, 0.42 %; from rest 8 %,
// 17 %, 16 %.
TEST(Revolutions, APeriodicStartComesBackToItselfAfterOneTurn) {
  const PluginHost host({test::buildDir() / "bin" / "plugins"});
  OorSystem o = oorSystem(host, 4096, 5e-6);
  model::WheelsetSystem& system = *o.system;
  const double theta0 = 1.0;
  struct Signal {
    double first = 0.0, last = 0.0, lo = 1e300, hi = -1e300;
    void add(double v) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  auto runOneTurn = [&](const SimTK::State& start) {
    std::array<Signal, 3> sig;  // height, fore-and-aft, spin rate
    auto values = [](const model::StepRecord& r) {
      return std::array<double, 3>{r.wheelset_z_m, r.wheelset_x_m, r.spin_rate_rad_s};
    };
    auto recordOf = [&](const SimTK::State& s) {
      SimTK::State v = s;
      system.system().realize(v, SimTK::Stage::Velocity);
      model::StepRecord r;
      system.calcStepRecord(v, r);
      return r;
    };
    const std::array<double, 3> v0 = values(recordOf(start));
    for (int i = 0; i < 3; ++i) {
      sig[i].first = v0[i];
      sig[i].add(v0[i]);
    }
    model::Simulation sim(system, o.c.integrator);
    sim.initialize(start);
    const double omega = start.getU()[system.coordinates()[2].u_index];
    sim.advanceTo(2 * kPi / omega, [&](const model::StepRecord& r, const SimTK::State&) {
      const std::array<double, 3> v = values(r);
      for (int i = 0; i < 3; ++i) sig[i].add(v[i]);
    });
    const std::array<double, 3> v1 = values(recordOf(sim.state()));
    for (int i = 0; i < 3; ++i) sig[i].last = v1[i];
    return sig;
  };
  ASSERT_EQ(system.coordinates()[2].direction, "spin");
  const std::array<Signal, 3> periodic = runOneTurn(model::calcPeriodicState(system, theta0, 7));
  const std::array<Signal, 3> from_rest = runOneTurn(system.initialState(0.0, theta0));
  const char* names[3] = {"height", "fore-and-aft position", "spin rate"};
  for (int i = 0; i < 3; ++i) {
    const double swing = periodic[i].hi - periodic[i].lo;
    ASSERT_GT(swing, 0.0) << names[i];
    const double p = std::abs(periodic[i].last - periodic[i].first) / swing;
    const double r = std::abs(from_rest[i].last - from_rest[i].first) / swing;
    std::printf("%s: mismatch after one turn / swing: periodic start %.2g, from rest %.2g\n",
                names[i], p, r);
    EXPECT_LT(p, 0.01) << names[i];
    EXPECT_GT(r, 0.04) << names[i];
  }
}

}  // namespace
}  // namespace polywear
