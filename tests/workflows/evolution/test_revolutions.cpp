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

TEST(Revolutions, TheOorReadAtTheContactMapsBackOntoTheGridItWasGivenOn) {
  const PluginHost host({test::buildDir() / "bin" / "plugins"});
  const SimulationCase c = smoothTrackCase();
  auto system = makeWheelsetSystem(c, host);
  const std::size_t M = 512;
  const double amplitude_m = 5e-6;
  std::array<std::vector<double>, 2> oor;
  for (std::uint32_t w = 0; w < 2; ++w) {
    oor[w].resize(M);
    const int order = w == 0 ? 7 : 3;
    for (std::size_t j = 0; j < M; ++j)
      oor[w][j] = amplitude_m * std::cos(order * 2 * kPi * static_cast<double>(j) / M + 0.3 * w);
    system->setWheelOor(w, model::PeriodicGrid(oor[w]));
  }
  const double x_span = 4.0 * c.circumference_m() + 5.0;
  model::ExcitationSet none(host, Json::array());
  const ExcitationSetup setup =
      excitationSetup(c, 0, 0, c.run.track_start_m - 1.0, c.run.track_start_m + x_span);
  none.prepare(setup);
  system->setTrackInputs(none.sampleTrack(setup, c.rail_sample_step_m));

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

}  // namespace
}  // namespace polywear
