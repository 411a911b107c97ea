/** @file
Mapping of a quantity sampled at the integrator's steps (against the unwrapped wheel
material angle at the contact) onto a uniform angle grid of M points per revolution,
accumulated over revolutions (METHOD §3 step 3). Streaming: samples arrive in
increasing angle, each grid crossing is filled by cubic Lagrange interpolation through
the four surrounding samples, so the 0/2π wrap needs no special case. **/
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace polywear::analysis {

class AngleAccumulator {
 public:
  /** Accumulates over the unwrapped angle window [start, start + 2π·revolutions). **/
  AngleAccumulator(std::size_t points_per_revolution, double start_rad, double revolutions);

  /** Adds a sample; angles must increase. **/
  void add(double angle_rad, double value);

  /** True once the whole window has been filled. **/
  bool complete() const;
  /** Angle up to which grid points have been filled. **/
  double filledTo() const { return filled_to_; }

  /** Per grid point j (angle 2π j / M modulo 2π), the mean over the revolutions. **/
  std::vector<double> average() const;
  /** Per grid point, the sum over revolutions and how many values went into it. **/
  const std::vector<double>& sums() const { return sums_; }
  const std::vector<int>& counts() const { return counts_; }
  std::size_t points() const { return sums_.size(); }

  /** Adds another accumulator of the same grid (segments of one iteration). **/
  void merge(const AngleAccumulator& other);

 private:
  void fill(double a0, double a1);
  std::size_t M_;
  double step_, start_, end_;
  std::vector<double> sums_;
  std::vector<int> counts_;
  std::array<double, 4> t_{}, v_{};
  std::size_t n_ = 0;
  double filled_to_;
  long long next_index_;  ///< next unwrapped grid index to fill
};

}  // namespace polywear::analysis
