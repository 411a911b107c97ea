#include "workflows/revolutions.h"

#include "core/errors.h"
#include "model/linearisation.h"

namespace polywear {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;
}

RevolutionGrids runRevolutions(model::WheelsetSystem& system,
                               const model::IntegratorSettings& integrator,
                               const RevolutionWindow& w, const ChannelSampler& sample,
                               const RevolutionProgress& progress) {
  const double theta0 = w.start_angle_rad;
  const double window_start = theta0 + kTwoPi * w.settling_revolutions;
  const std::size_t M = w.points_per_revolution;
  RevolutionGrids g;
  const bool per_rev = w.per_revolution_channel >= 0;
  const std::size_t pc = per_rev ? static_cast<std::size_t>(w.per_revolution_channel) : 0;
  for (int side = 0; side < 2; ++side) {
    for (std::size_t q = 0; q < w.channels; ++q)
      g.window[side].emplace_back(M, window_start, w.revolutions);
    if (per_rev)
      for (int k = 0; k < static_cast<int>(w.revolutions); ++k)
        g.per_revolution[side].emplace_back(M, window_start + kTwoPi * k, 1.0);
  }
  auto complete = [&] { return g.window[0].front().complete() && g.window[1].front().complete(); };

  model::Simulation sim(system, integrator);
  const SimTK::State start = w.periodic_start_orders > 0
                                 ? model::calcPeriodicState(system, theta0, w.periodic_start_orders)
                                 : system.initialState(0.0, theta0);
  sim.initialize(start);
  const double omega = system.nominalSpinRate();
  // The nominal end of the window; the wheel turns at about the nominal rate, so a few
  // short extensions fill the last grid points.
  double t_target = (w.settling_revolutions + w.revolutions) * kTwoPi / omega;
  std::vector<double> values(w.channels);
  // A revolution accumulator takes samples from shortly before its window on, so that its
  // four interpolation samples are the same as the whole window's.
  const double lead = 8.0 * kTwoPi / static_cast<double>(M) + 1.0;
  auto record = [&](const model::StepRecord& r) {
    const double theta = r.contact[0].wheel_angle_rad;
    if (theta >= window_start - 0.1) {  // before: settling, nothing needed
      for (std::uint32_t side = 0; side < 2; ++side) {
        sample(side, r.contact[side], values.data());
        for (std::size_t q = 0; q < w.channels; ++q) g.window[side][q].add(theta, values[q]);
        if (per_rev)
          for (analysis::AngleAccumulator& a : g.per_revolution[side])
            if (!a.complete() && theta > a.filledTo() - lead) a.add(theta, values[pc]);
      }
    }
    if (progress) progress((theta - theta0) / kTwoPi);
  };
  // A window that opens (almost) at once also takes the initial state, so that the grid
  // points before the first step's end are interpolated too.
  if (theta0 >= window_start - 0.1) {
    SimTK::State s = start;
    system.system().realize(s, SimTK::Stage::Velocity);
    model::StepRecord r;
    system.calcStepRecord(s, r);
    record(r);
  }
  for (int guard = 0; guard < 1000 && !complete(); ++guard) {
    sim.advanceTo(t_target, [&](const model::StepRecord& r, const SimTK::State&) { record(r); });
    t_target += 0.05 * kTwoPi / omega;  // the last samples past the window's end
  }
  if (!complete())
    throw RunError((w.what.empty() ? "" : w.what + ": ") +
                   "the wheel did not turn through its revolutions");
  g.steps = sim.stepsTaken();
  return g;
}

}  // namespace polywear
