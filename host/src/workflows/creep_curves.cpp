#include "workflows/creep_curves.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "polywear/mechanics/hertz.h"

namespace polywear::creep {

Creepage LinearReference::saturationScale() const {
  const double G = shear_modulus_Pa, ab = a_m * b_m;
  return {muN() / (G * ab * kalker.c11), muN() / (G * ab * kalker.c22),
          muN() / (G * std::pow(ab, 1.5) * kalker.c23)};
}

LinearReference calcLinearReference(const ContactInput& in, double a_m, double b_m,
                                    double normal_force_N) {
  LinearReference r;
  r.normal_force_N = normal_force_N;
  r.a_m = a_m;
  r.b_m = b_m;
  r.shear_modulus_Pa = in.material.shear_modulus_Pa;
  r.poisson_ratio = in.material.poisson_ratio;
  r.friction_coefficient = in.material.friction_coefficient;
  r.kalker = mechanics::calcKalkerCoefficients(a_m, b_m, in.material.poisson_ratio);
  return r;
}

LinearReference calcLinearReference(const ContactInput& in) {
  mechanics::HertzSolver hertz;
  const mechanics::HertzContact h = hertz.calcContact(in);
  return calcLinearReference(in, h.a_m, h.b_m, h.normal_force_N);
}

std::vector<CreepPoint> calcCreepCurve(const ContactHandle& model, ContactInput in,
                                       const Creepage& end, int points) {
  std::vector<CreepPoint> curve;
  for (int i = 0; i < points; ++i) {
    CreepPoint p;
    p.s = points > 1 ? static_cast<double>(i) / (points - 1) : 1.0;
    p.creepage = {p.s * end.longitudinal, p.s * end.lateral, p.s * end.spin_1_per_m};
    in.creepage = p.creepage;
    model.check(model->solve(in, p.out, nullptr), "solve");
    curve.push_back(p);
  }
  return curve;
}

double resultantOverMuN(const ContactOutput& out, double mu) {
  return std::hypot(out.force_longitudinal_N, out.force_lateral_N) / (mu * out.normal_force_N);
}

InitialSlopes calcInitialSlopes(const ContactHandle& model, const ContactInput& in,
                                double fraction) {
  // The scale of the host's Hertz ellipse sets the small creepages; the coefficients are
  // then read on the ellipse the model reports (the same for the shipped models).
  const Creepage scale = calcLinearReference(in).saturationScale();
  auto solveAt = [&](const Creepage& c) {
    ContactInput i = in;
    i.creepage = c;
    ContactOutput out;
    model.check(model->solve(i, out, nullptr), "solve");
    return out;
  };
  const double xi = fraction * scale.longitudinal, eta = fraction * scale.lateral,
               phi = fraction * scale.spin_1_per_m;
  const ContactOutput ox = solveAt({xi, 0.0, 0.0}), oy = solveAt({0.0, eta, 0.0}),
                      os = solveAt({0.0, 0.0, phi});
  InitialSlopes s;
  const bool own = std::isfinite(ox.semi_axis_a_m) && ox.semi_axis_a_m > 0.0 &&
                   std::isfinite(ox.semi_axis_b_m) && ox.semi_axis_b_m > 0.0 &&
                   std::isfinite(ox.normal_force_N) && ox.normal_force_N > 0.0;
  s.reference = own ? calcLinearReference(in, ox.semi_axis_a_m, ox.semi_axis_b_m, ox.normal_force_N)
                    : calcLinearReference(in);
  const double G = s.reference.shear_modulus_Pa, ab = s.reference.a_m * s.reference.b_m;
  // Kalker's sign convention (values.h): a positive creepage gives a negative force, and
  // lateral creepage a positive spin moment (kalker.h).
  s.c11 = -ox.force_longitudinal_N / (G * ab * xi);
  s.c22 = -oy.force_lateral_N / (G * ab * eta);
  s.c23_lateral_force = -os.force_lateral_N / (G * std::pow(ab, 1.5) * phi);
  s.c23_spin_moment = oy.spin_moment_Nm / (G * std::pow(ab, 1.5) * eta);
  s.c33 = -os.spin_moment_Nm / (G * ab * ab * phi);
  return s;
}

double calcSolveTime_s(const ContactHandle& model, const ContactInput& in, int batches,
                       double batch_s) {
  using Clock = std::chrono::steady_clock;
  ContactOutput out;
  model.check(model->solve(in, out, nullptr), "solve");
  // Enough solves per batch that the clock's resolution and the call overhead of one
  // solve do not count.
  long long n = 1;
  for (;;) {
    const auto t0 = Clock::now();
    for (long long i = 0; i < n; ++i) model->solve(in, out, nullptr);
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    if (dt >= batch_s || n >= (1LL << 30)) break;
    n *= 2;
  }
  std::vector<double> per_solve;
  for (int b = 0; b < batches; ++b) {
    const auto t0 = Clock::now();
    for (long long i = 0; i < n; ++i) model->solve(in, out, nullptr);
    per_solve.push_back(std::chrono::duration<double>(Clock::now() - t0).count() /
                        static_cast<double>(n));
  }
  std::sort(per_solve.begin(), per_solve.end());
  return per_solve[per_solve.size() / 2];
}

}  // namespace polywear::creep
