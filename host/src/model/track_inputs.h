/** @file
Excitation as the dynamics reads it: the wheel radius deviation versus the wheel's
material angle, and rail displacement and support stiffness versus track position,
sampled once per realisation onto uniform grids and interpolated with C1 cubics
(Catmull–Rom), so that the contact forces stay smooth for the integrator.

The contact also needs the second derivative (the surface's own curvature along the
rolling direction). The second derivative of the Catmull–Rom cubic is only first-order
accurate at the nodes (error h·f‴), so it is taken instead from the central second
differences at the nodes, interpolated linearly (error h²·f⁗/12: 0.03 % for a 40th-order
harmonic on 4096 points). **/
#pragma once

#include <cstddef>
#include <vector>

namespace polywear::model {

/** A 2π-periodic function on n uniform points θ_i = 2π i / n. **/
class PeriodicGrid {
 public:
  PeriodicGrid() = default;
  explicit PeriodicGrid(std::vector<double> values);
  /** Value at any angle (unwrapped angles welcome). **/
  double value(double theta_rad) const;
  /** Value and its first and second derivatives with respect to the angle (per rad and
  per rad²), see the file comment. **/
  void evaluate(double theta_rad, double& value, double& slope, double& second) const;
  const std::vector<double>& values() const { return values_; }
  bool empty() const { return values_.empty(); }

 private:
  std::vector<double> values_;
  double inv_step_ = 0.0;
};

/** Samples x0 + i·dx, i < n, of a function of track position. **/
class TrackGrid {
 public:
  TrackGrid() = default;
  TrackGrid(double x0_m, double dx_m, std::vector<double> values);
  /** Value and slope d/dx at x; outside the sampled range the end values hold. **/
  void evaluate(double x_m, double& value, double& slope) const;
  /** Value, slope and second derivative d²/dx² (see the file comment); outside the
  sampled range the end values hold with zero slope and curvature. **/
  void evaluate(double x_m, double& value, double& slope, double& second) const;
  double value(double x_m) const {
    double v, s;
    evaluate(x_m, v, s);
    return v;
  }
  bool empty() const { return values_.empty(); }
  double start() const { return x0_; }
  double end() const {
    return values_.empty() ? x0_ : x0_ + dx_ * static_cast<double>(values_.size() - 1);
  }
  const std::vector<double>& values() const { return values_; }

 private:
  double x0_ = 0.0, dx_ = 1.0, inv_dx_ = 1.0;
  std::vector<double> values_;
};

/** Track excitation of one realisation. Empty grids mean "none". **/
struct TrackInputs {
  TrackGrid rail_vertical_m[2];  ///< per rail, positive up
  TrackGrid rail_lateral_m[2];   ///< per rail, positive to the left
  TrackGrid support_factor;      ///< relative ballast stiffness (1 = nominal)
};

}  // namespace polywear::model
