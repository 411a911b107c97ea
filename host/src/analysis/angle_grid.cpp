#include "analysis/angle_grid.h"

#include <cmath>

namespace polywear::analysis {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;

double lagrange4(const std::array<double, 4>& t, const std::array<double, 4>& v, double x) {
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    double w = 1.0;
    for (int j = 0; j < 4; ++j)
      if (j != i) w *= (x - t[j]) / (t[i] - t[j]);
    sum += w * v[i];
  }
  return sum;
}
}  // namespace

AngleAccumulator::AngleAccumulator(std::size_t M, double start, double revolutions)
    : M_(M),
      step_(kTwoPi / static_cast<double>(M)),
      start_(start),
      end_(start + kTwoPi * revolutions),
      sums_(M, 0.0),
      counts_(M, 0),
      filled_to_(start) {
  next_index_ = static_cast<long long>(std::ceil(start_ / step_ - 1e-9));
}

void AngleAccumulator::fill(double a0, double a1) {
  // Grid points in [a0, a1) from the current four samples.
  for (;;) {
    const double a = static_cast<double>(next_index_) * step_;
    if (a >= a1 || a >= end_ - 1e-12 * step_) break;
    if (a >= a0) {
      const long long m = static_cast<long long>(M_);
      const std::size_t j = static_cast<std::size_t>(((next_index_ % m) + m) % m);
      sums_[j] += lagrange4(t_, v_, a);
      counts_[j] += 1;
    }
    ++next_index_;
  }
  filled_to_ = std::min(std::max(filled_to_, a1), end_);
}

void AngleAccumulator::add(double angle, double value) {
  if (n_ < 4) {
    t_[n_] = angle;
    v_[n_] = value;
    ++n_;
    // The first interval [t0, t1) uses the first four samples too.
    if (n_ == 4) fill(t_[0], t_[2]);
    return;
  }
  for (int i = 0; i < 3; ++i) {
    t_[i] = t_[i + 1];
    v_[i] = v_[i + 1];
  }
  t_[3] = angle;
  v_[3] = value;
  fill(t_[1], t_[2]);
}

bool AngleAccumulator::complete() const {
  return filled_to_ >= end_ - 1e-12 * step_;
}

std::vector<double> AngleAccumulator::average() const {
  std::vector<double> a(M_, 0.0);
  for (std::size_t j = 0; j < M_; ++j) a[j] = counts_[j] > 0 ? sums_[j] / counts_[j] : 0.0;
  return a;
}

void AngleAccumulator::merge(const AngleAccumulator& o) {
  for (std::size_t j = 0; j < M_ && j < o.M_; ++j) {
    sums_[j] += o.sums_[j];
    counts_[j] += o.counts_[j];
  }
}

}  // namespace polywear::analysis
