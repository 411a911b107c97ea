/** @file
The one routine that runs a wheelset for revolutions and maps what happens at the
contacts onto the wheel's angle grid (METHOD §3 steps 2–3): settle for a number of
revolutions, then record, at every accepted integrator step, one or more quantities per
wheel against the wheel's material angle at the contact, accumulated over the recorded
revolutions (analysis/angle_grid.h). The evolution loop, compare_wear and the wheelset
probes of the analyses all run through it. **/
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analysis/angle_grid.h"
#include "model/simulation.h"
#include "model/wheelset_system.h"

namespace polywear {

/** What a run of revolutions records. **/
struct RevolutionWindow {
  double start_angle_rad = 0.0;       ///< wheel angle at t = 0 (the initial state's)
  double settling_revolutions = 0.0;  ///< run first and discarded
  double revolutions = 1.0;           ///< recorded and averaged
  std::size_t points_per_revolution = 4096;
  std::size_t channels = 1;  ///< quantities recorded per wheel
  /** A channel also kept revolution by revolution (< 0: none). **/
  int per_revolution_channel = -1;
  /** > 0: the run starts on the periodic orbit of the wheels' OOR up to this order
  (model::calcPeriodicState) instead of at the static equilibrium. **/
  int periodic_start_orders = 0;
  /** Named in the error when the wheel does not turn through ("iteration 3"). **/
  std::string what;
};

/** The accumulators of a run: [wheel][channel] over the whole window, and, with
per_revolution_channel, [wheel][revolution] of that channel. **/
struct RevolutionGrids {
  std::array<std::vector<analysis::AngleAccumulator>, 2> window;
  std::array<std::vector<analysis::AngleAccumulator>, 2> per_revolution;
  long long steps = 0;
  /** Per wheel and channel, the mean over the recorded revolutions. **/
  std::vector<double> average(std::uint32_t wheel, std::size_t channel) const {
    return window[wheel][channel].average();
  }
};

/** Writes the `channels` values of one wheel at a step inside the window into `values`. **/
using ChannelSampler =
    std::function<void(std::uint32_t wheel, const model::ContactRecord& contact, double* values)>;
/** Called after every step with the revolutions turned since t = 0, settling included. **/
using RevolutionProgress = std::function<void(double revolutions_done)>;

/** Runs `system`, already given its track and wheels, from its initial state at the
window's start angle until both wheels' windows are filled. Throws RunError when the
wheel does not turn through its revolutions, and what model::Simulation throws. **/
RevolutionGrids runRevolutions(model::WheelsetSystem& system,
                               const model::IntegratorSettings& integrator,
                               const RevolutionWindow& window, const ChannelSampler& sample,
                               const RevolutionProgress& progress = {});

}  // namespace polywear
