#include "model/track_inputs.h"

#include <cmath>

namespace polywear::model {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;

/** Catmull–Rom cubic through p1 (t = 0) and p2 (t = 1). **/
inline double catmullRom(double p0, double p1, double p2, double p3, double t) {
  return p1 + 0.5 * t *
                  (p2 - p0 +
                   t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)));
}
inline double catmullRomSlope(double p0, double p1, double p2, double p3, double t) {
  return 0.5 * (p2 - p0 +
                t * (2.0 * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) +
                     3.0 * t * (3.0 * (p1 - p2) + p3 - p0)));
}
}  // namespace

PeriodicGrid::PeriodicGrid(std::vector<double> values) : values_(std::move(values)) {
  inv_step_ = values_.empty() ? 0.0 : static_cast<double>(values_.size()) / kTwoPi;
}

double PeriodicGrid::value(double theta) const {
  const std::size_t n = values_.size();
  if (n == 0) return 0.0;
  const double u = theta * inv_step_;
  const double fl = std::floor(u);
  const double t = u - fl;
  const long long i = static_cast<long long>(fl);
  const long long N = static_cast<long long>(n);
  auto at = [&](long long k) { return values_[static_cast<std::size_t>(((k % N) + N) % N)]; };
  return catmullRom(at(i - 1), at(i), at(i + 1), at(i + 2), t);
}

void PeriodicGrid::evaluate(double theta, double& value, double& slope, double& second) const {
  const std::size_t n = values_.size();
  if (n == 0) {
    value = slope = second = 0.0;
    return;
  }
  const double u = theta * inv_step_;
  const double fl = std::floor(u);
  const double t = u - fl;
  const long long i = static_cast<long long>(fl);
  const long long N = static_cast<long long>(n);
  auto at = [&](long long k) { return values_[static_cast<std::size_t>(((k % N) + N) % N)]; };
  const double p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
  value = catmullRom(p0, p1, p2, p3, t);
  slope = catmullRomSlope(p0, p1, p2, p3, t) * inv_step_;
  const double d1 = p0 - 2.0 * p1 + p2, d2 = p1 - 2.0 * p2 + p3;
  second = (d1 + t * (d2 - d1)) * inv_step_ * inv_step_;
}

TrackGrid::TrackGrid(double x0, double dx, std::vector<double> values)
    : x0_(x0), dx_(dx), inv_dx_(1.0 / dx), values_(std::move(values)) {}

void TrackGrid::evaluate(double x, double& value, double& slope) const {
  const std::size_t n = values_.size();
  if (n == 0) {
    value = slope = 0.0;
    return;
  }
  const double u = (x - x0_) * inv_dx_;
  if (u <= 0.0 || n < 4) {
    value = values_.front();
    slope = 0.0;
    return;
  }
  if (u >= static_cast<double>(n - 1)) {
    value = values_.back();
    slope = 0.0;
    return;
  }
  const std::size_t i = static_cast<std::size_t>(u);
  const double t = u - static_cast<double>(i);
  const double p1 = values_[i], p2 = values_[i + 1];
  const double p0 = i > 0 ? values_[i - 1] : 2.0 * p1 - p2;
  const double p3 = i + 2 < n ? values_[i + 2] : 2.0 * p2 - p1;
  value = catmullRom(p0, p1, p2, p3, t);
  slope = catmullRomSlope(p0, p1, p2, p3, t) * inv_dx_;
}

void TrackGrid::evaluate(double x, double& value, double& slope, double& second) const {
  evaluate(x, value, slope);
  second = 0.0;
  const std::size_t n = values_.size();
  const double u = (x - x0_) * inv_dx_;
  if (n < 4 || u <= 0.0 || u >= static_cast<double>(n - 1)) return;
  const std::size_t i = static_cast<std::size_t>(u);
  const double t = u - static_cast<double>(i);
  // Central second differences at nodes i and i + 1 (zero at the ends, where the
  // Catmull–Rom extension is linear).
  auto diff2 = [&](std::size_t k) {
    return k == 0 || k + 1 >= n ? 0.0 : values_[k - 1] - 2.0 * values_[k] + values_[k + 1];
  };
  const double d1 = diff2(i), d2 = diff2(i + 1);
  second = (d1 + t * (d2 - d1)) * inv_dx_ * inv_dx_;
}

}  // namespace polywear::model
