#include "workflows/wheelset_transfer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/fourier.h"

namespace polywear {

WheelsetTransfer wheelsetTransferFrom(const std::vector<frf::FrfPoint>& in_phase,
                                      const std::vector<frf::FrfPoint>& anti_phase) {
  if (in_phase.size() != anti_phase.size())
    throw std::invalid_argument("in-phase and anti-phase probes cover different orders");
  WheelsetTransfer t;
  t.per_order.assign(in_phase.size() + 1, {0.0, 0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < in_phase.size(); ++i) {
    const frf::FrfPoint &p = in_phase[i], &q = anti_phase[i];
    if (p.order != static_cast<int>(i) + 1 || q.order != p.order || p.transfer.size() < 2 ||
        q.transfer.size() < 2)
      throw std::invalid_argument("the probes must give both wear parts of orders 1..max_order");
    // In phase: [0] = (W_L + W_R)/2X, [1] = (W_L − W_R)/2X; anti-phase the other way round.
    const frf::Complex left_in = p.transfer[0] + p.transfer[1],
                       right_in = p.transfer[0] - p.transfer[1],
                       left_anti = q.transfer[1] + q.transfer[0],
                       right_anti = q.transfer[1] - q.transfer[0];
    auto& h = t.per_order[i + 1];
    h[WheelsetTransfer::LeftLeft] = 0.5 * (left_in + left_anti);
    h[WheelsetTransfer::LeftRight] = 0.5 * (left_in - left_anti);
    h[WheelsetTransfer::RightLeft] = 0.5 * (right_in + right_anti);
    h[WheelsetTransfer::RightRight] = 0.5 * (right_in - right_anti);
  }
  return t;
}

WheelsetTransfer wheelsetTransferInPhase(const std::vector<frf::FrfPoint>& in_phase) {
  WheelsetTransfer t;
  t.has_anti_phase = false;
  t.per_order.assign(in_phase.size() + 1, {0.0, 0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < in_phase.size(); ++i) {
    const frf::FrfPoint& p = in_phase[i];
    if (p.order != static_cast<int>(i) + 1 || p.transfer.size() < 2)
      throw std::invalid_argument("the probe must give both wear parts of orders 1..max_order");
    const frf::Complex left_in = p.transfer[0] + p.transfer[1],
                       right_in = p.transfer[0] - p.transfer[1];
    auto& h = t.per_order[i + 1];
    h[WheelsetTransfer::LeftLeft] = h[WheelsetTransfer::LeftRight] = 0.5 * left_in;
    h[WheelsetTransfer::RightLeft] = h[WheelsetTransfer::RightRight] = 0.5 * right_in;
  }
  return t;
}

frf::Complex WheelsetTransfer::inPhase(std::size_t n, int w) const {
  const auto& h = per_order.at(n);
  return w == 0 ? h[LeftLeft] + h[LeftRight] : h[RightLeft] + h[RightRight];
}

frf::Complex WheelsetTransfer::antiPhase(std::size_t n, int w) const {
  const auto& h = per_order.at(n);
  return w == 0 ? h[LeftLeft] - h[LeftRight] : h[RightLeft] - h[RightRight];
}

bool wheelsDiffer(const std::array<std::vector<frf::Complex>, 2>& c, double floor_m) {
  const std::vector<frf::Complex>&l = c[0], &r = c[1];
  for (std::size_t n = 1; n < l.size() && n < r.size(); ++n) {
    const double half_sum = 0.5 * std::abs(l[n] + r[n]), half_diff = 0.5 * std::abs(l[n] - r[n]);
    if (half_diff > kSameOorTolerance * std::max(half_sum, floor_m)) return true;
  }
  return false;
}

std::array<std::vector<frf::Complex>, 2> calcModelWear(
    const std::array<std::vector<frf::Complex>, 2>& c, const WheelsetTransfer& transfer,
    const std::array<std::vector<frf::Complex>, 2>& track_wear) {
  const int N = transfer.maxOrder();
  if (c[0].size() <= static_cast<std::size_t>(N) || c[1].size() <= static_cast<std::size_t>(N))
    throw std::invalid_argument("the OOR coefficients do not reach the transfer's orders");
  const std::vector<frf::Complex>&xl = c[0], &xr = c[1];
  std::array<std::vector<frf::Complex>, 2> w;
  for (int s = 0; s < 2; ++s) w[s].assign(static_cast<std::size_t>(N) + 1, 0.0);
  for (std::size_t n = 1; n <= static_cast<std::size_t>(N); ++n) {
    const auto& h = transfer.per_order[n];
    w[0][n] = h[WheelsetTransfer::LeftLeft] * xl[n] + h[WheelsetTransfer::LeftRight] * xr[n];
    w[1][n] = h[WheelsetTransfer::RightLeft] * xl[n] + h[WheelsetTransfer::RightRight] * xr[n];
    for (int s = 0; s < 2; ++s)
      if (n < track_wear[s].size()) w[s][n] += track_wear[s][n];
  }
  return w;
}

std::array<std::vector<double>, 2> updateOorFrequencyDomain(
    const std::array<std::vector<double>, 2>& oor, const WheelsetTransfer& transfer,
    const std::array<std::vector<frf::Complex>, 2>& track_wear, double k, bool lanczos,
    std::array<std::vector<double>, 2>* wear, std::array<std::vector<double>, 2>* filtered_wear,
    const std::array<std::vector<frf::Complex>, 2>* oor_coefficients) {
  const int N = transfer.maxOrder();
  const auto w = calcModelWear(
      oor_coefficients
          ? *oor_coefficients
          : std::array<std::vector<frf::Complex>, 2>{analysis::calcOrderCoefficients(oor[0], N),
                                                     analysis::calcOrderCoefficients(oor[1], N)},
      transfer, track_wear);
  std::array<std::vector<double>, 2> next;
  for (int s = 0; s < 2; ++s) {
    const std::size_t M = oor[s].size();
    std::vector<double> grid = analysis::synthesiseSeries(w[s], M);
    // The model wear has no order above N and no mean: the loop's Fourier filter
    // (analysis::updateOor) leaves it as it is, but for the Lanczos weights.
    std::vector<double> filtered;
    if (lanczos) {
      std::vector<frf::Complex> c = w[s];
      analysis::applyLanczosSigma(c, N);
      filtered = analysis::synthesiseSeries(c, M);
    } else {
      filtered = grid;
    }
    next[s].resize(M);
    for (std::size_t j = 0; j < M; ++j) next[s][j] = oor[s][j] - k * filtered[j];
    if (filtered_wear) (*filtered_wear)[s] = std::move(filtered);
    if (wear) (*wear)[s] = std::move(grid);
  }
  return next;
}

}  // namespace polywear
