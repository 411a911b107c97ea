// Regression guard for the FASTSIM implementation (not a verification: the reference
// below is the same algorithm, so it knows no answer of its own). calcFastsim marches
// many strips side by side in vectorised loops and takes shortcuts where a strip
// adheres; here the algorithm of fastsim.h is written out plainly, one strip and one
// element at a time with every quantity computed everywhere, and the two must agree to
// 1e-12 (relative, with a floor of 1e-12 of the natural scale for the values that vanish
// by symmetry) on a grid of creepages, spins, semi-axes and grids, with and without the
// patch fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "polywear/mechanics/fastsim.h"
#include "polywear/mechanics/kalker.h"

namespace polywear::mechanics {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Vec2 {
  double x = 0.0, y = 0.0;
};

struct Reference {
  FastsimResult result;
  std::vector<PatchElement> fields;  ///< strip by strip, leading edge first
};

/** FASTSIM as fastsim.h states it (Kalker 1982, subroutine SIM), with the slip
velocity and frictional power of the header: straightforward loops over the strips
j = 0 .. ny − 1 (y = −1 + (j + ½)dy) and their elements, in normalised coordinates. **/
Reference referenceFastsim(const FastsimInput& in, const KalkerCoefficients& k,
                           const FastsimOptions& o) {
  const double a = in.a_m, b = in.b_m, N = in.normal_force_N;
  const double G = in.material.shear_modulus_Pa, mu = in.material.friction_coefficient;
  const double xi = in.creepage.longitudinal, eta = in.creepage.lateral;
  const double phi = in.creepage.spin_1_per_m, V = in.speed_m_s;
  const std::uint32_t nx = o.nx, ny = o.ny;
  const double dy = 2.0 / ny;

  // Peak pressure: the element pressures sum to N, or the continuous parabola.
  double grid_integral = 0.0;
  for (std::uint32_t j = 0; j < ny; ++j) {
    const double y = -1.0 + (j + 0.5) * dy, xl = std::sqrt(1.0 - y * y), dx = 2.0 * xl / nx;
    for (std::uint32_t i = 0; i < nx; ++i) {
      const double x = xl - (i + 0.5) * dx;
      grid_integral += (1.0 - x * x - y * y) * dx * dy;
    }
  }
  const double p0 =
      o.pressure == FastsimPressure::Grid ? N / (a * b * grid_integral) : 2.0 * N / (kPi * a * b);
  const double tau0 = mu * p0;
  const double L1 = 8.0 * a / (3.0 * k.c11 * G), L2 = 8.0 * a / (3.0 * k.c22 * G);
  const double L3 = kPi * a * std::sqrt(a / b) / (4.0 * k.c23 * G);
  const double l_min = std::min({L1, L2, L3}), l_max = std::max({L1, L2, L3});
  const double ux = a * xi / (L1 * tau0), uy = a * eta / (L2 * tau0);
  const double fx = a * b * phi / (L3 * tau0), fy = a * a * phi / (L3 * tau0);

  // The flexibility that turns the elastic slip into the rigid one, at (y, x).
  auto flexibility = [&](double y, double x) {
    const double wx = xi - phi * b * y, wy = eta + phi * a * x;
    const double ex = xi / L1 - phi * b * y / L3, ey = eta / L2 + phi * a * x / L3;
    const double we = std::hypot(ex, ey);
    const double L = we > 0.0 ? std::hypot(wx, wy) / we : l_max;
    return std::clamp(L, l_min, l_max);
  };

  Reference ref;
  ref.fields.resize(static_cast<std::size_t>(nx) * ny);
  double fx_sum = 0.0, fy_sum = 0.0, mz_sum = 0.0, power = 0.0, slip_area = 0.0, area = 0.0;
  for (std::uint32_t j = 0; j < ny; ++j) {
    const double y = -1.0 + (j + 0.5) * dy;
    const double xl2 = 1.0 - y * y, xl = std::sqrt(xl2), dx = 2.0 * xl / nx, dA = dx * dy;
    // Element tractions, and per step (into element i; the last one to the trailing
    // edge) its slip velocity and its power −τ̄·s per unit τ0.
    std::vector<Vec2> q(nx), slip(nx + 1);
    std::vector<double> step_power(nx + 1);
    std::vector<bool> slipping(nx);
    Vec2 previous;
    double x_previous = xl;
    for (std::uint32_t i = 0; i <= nx; ++i) {
      const bool edge = i == nx;
      const double x = edge ? x_previous - 0.5 * dx : xl - (i + 0.5) * dx;
      const double length = edge || i == 0 ? 0.5 * dx : dx;
      const double xm = edge ? x_previous - 0.25 * dx : 0.5 * (x_previous + x);
      const Vec2 predictor{previous.x - (ux - fx * y) * length,
                           previous.y - (uy + fy * xm) * length};
      Vec2 traction = predictor;
      if (!edge) {
        const double bound = xl2 - x * x;
        const double m2 = predictor.x * predictor.x + predictor.y * predictor.y;
        slipping[i] = m2 > bound * bound;
        if (slipping[i]) {
          const double m = std::sqrt(m2);
          traction = {predictor.x * bound / m, predictor.y * bound / m};
        }
        q[i] = traction;
      } else {
        traction = {0.0, 0.0};  // the bound vanishes at the trailing edge
      }
      const double scale = V * tau0 * flexibility(y, xm) / (a * length);
      slip[i] = {scale * (traction.x - predictor.x), scale * (traction.y - predictor.y)};
      step_power[i] =
          -0.5 * ((previous.x + traction.x) * slip[i].x + (previous.y + traction.y) * slip[i].y);
      previous = traction;
      x_previous = x;
    }
    for (std::uint32_t i = 0; i < nx; ++i) {
      const double x = xl - (i + 0.5) * dx;
      const double element_power = 0.5 * (step_power[i] + step_power[i + 1]);
      power += tau0 * element_power * dA;
      fx_sum += q[i].x * dA;
      fy_sum += q[i].y * dA;
      mz_sum += (a * x * q[i].y - b * y * q[i].x) * dA;
      area += dA;
      if (slipping[i]) slip_area += dA;
      Vec2 s{0.5 * (slip[i].x + slip[i + 1].x), 0.5 * (slip[i].y + slip[i + 1].y)};
      const double q2 = q[i].x * q[i].x + q[i].y * q[i].y;
      if (q2 > 0.0 && (s.x != 0.0 || s.y != 0.0))
        s = {-element_power * q[i].x / q2, -element_power * q[i].y / q2};
      PatchElement& e = ref.fields[static_cast<std::size_t>(j) * nx + i];
      e.x_m = a * x;
      e.y_m = b * y;
      e.area_m2 = a * b * dA;
      e.pressure_Pa = p0 * (xl2 - x * x);
      e.traction_x_Pa = tau0 * q[i].x;
      e.traction_y_Pa = tau0 * q[i].y;
      e.slip_velocity_x_m_s = s.x;
      e.slip_velocity_y_m_s = s.y;
      e.slipping = slipping[i] ? 1u : 0u;
    }
  }
  FastsimResult& r = ref.result;
  r.force_longitudinal_N = tau0 * a * b * fx_sum;
  r.force_lateral_N = tau0 * a * b * fy_sum;
  r.spin_moment_Nm = tau0 * a * b * mz_sum;
  r.slip_area_fraction = slip_area / area;
  r.frictional_power_W = power * a * b;
  r.max_pressure_Pa = p0;
  r.c11 = k.c11;
  r.c22 = k.c22;
  r.c23 = k.c23;
  return ref;
}

/** |actual − expected| ≤ 1e-12 max(|expected|, scale). **/
::testing::AssertionResult agrees(double actual, double expected, double scale) {
  const double tolerance = 1e-12 * std::max(std::abs(expected), scale);
  if (std::abs(actual - expected) <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << actual << " against the reference's " << expected << " (difference "
         << actual - expected << ", tolerance " << tolerance << ")";
}

struct Axes {
  double a_m, b_m;
};
struct Grid {
  std::uint32_t nx, ny;
};

TEST(FastsimReference, SameResultsAsTheStraightforwardAlgorithm) {
  const Creepage creepages[] = {
      {1e-7, 0.0, 0.0},     // linear theory: no slip but at the trailing edge
      {1e-3, 5e-4, 0.2},    // the dynamics' typical contact: partial slip with spin
      {1e-3, -6e-4, 0.3},   //
      {0.0, 3e-3, 0.0},     // lateral only, no spin
      {0.0, 0.0, 2.0},      // pure spin: Fx and the power of symmetric strips cancel
      {-4e-3, 2e-3, -1.5},  //
      {2e-2, 1e-2, 0.2},    // full sliding
      {0.1, 0.0, 0.0}};     // full sliding, longitudinal
  const Axes axes[] = {{6.4e-3, 4.9e-3}, {3e-3, 9e-3}, {10e-3, 2e-3}};
  // 10, 20, 40 square; odd ny (a middle strip); more strips than one block of the
  // march holds (64); a single element.
  const Grid grids[] = {{10, 10}, {20, 20}, {40, 40}, {24, 18}, {7, 3}, {17, 65}, {5, 130}, {1, 1}};
  int full_sliding = 0, partial = 0;
  for (const Creepage& c : creepages)
    for (const Axes& ax : axes)
      for (const Grid& g : grids)
        for (const FastsimPressure pressure : {FastsimPressure::Grid, FastsimPressure::Continuous})
          for (const bool with_fields : {false, true}) {
            FastsimInput in;
            in.a_m = ax.a_m;
            in.b_m = ax.b_m;
            in.normal_force_N = 1.1e5;
            in.material = {8.2e10, 0.28, 0.3};
            in.creepage = c;
            in.speed_m_s = 19.4;
            FastsimOptions o;
            o.nx = g.nx;
            o.ny = g.ny;
            o.pressure = pressure;
            const KalkerCoefficients k = calcKalkerCoefficients(in.a_m, in.b_m, 0.28);
            std::vector<PatchElement> storage(static_cast<std::size_t>(g.nx) * g.ny);
            PatchBuffer buffer{storage.data(), storage.size(), 0, 0, 0};
            const FastsimResult r = calcFastsim(in, k, o, with_fields ? &buffer : nullptr);
            const Reference ref = referenceFastsim(in, k, o);
            SCOPED_TRACE(::testing::Message()
                         << "creepage (" << c.longitudinal << ", " << c.lateral << ", "
                         << c.spin_1_per_m << " 1/m), a = " << ax.a_m << " m, b = " << ax.b_m
                         << " m, grid " << g.nx << "x" << g.ny << ", pressure "
                         << static_cast<int>(pressure) << ", fields " << with_fields);
            const double muN = 0.3 * in.normal_force_N, ab = in.a_m * in.b_m;
            const double rigid_slip = std::abs(c.longitudinal) + std::abs(c.lateral) +
                                      std::abs(c.spin_1_per_m) * std::max(in.a_m, in.b_m);
            const FastsimResult& e = ref.result;
            EXPECT_TRUE(agrees(r.force_longitudinal_N, e.force_longitudinal_N, muN));
            EXPECT_TRUE(agrees(r.force_lateral_N, e.force_lateral_N, muN));
            EXPECT_TRUE(agrees(r.spin_moment_Nm, e.spin_moment_Nm, muN * std::sqrt(ab)));
            EXPECT_TRUE(agrees(r.slip_area_fraction, e.slip_area_fraction, 1.0));
            EXPECT_TRUE(agrees(r.frictional_power_W, e.frictional_power_W,
                               muN * in.speed_m_s * rigid_slip));
            EXPECT_TRUE(agrees(r.max_pressure_Pa, e.max_pressure_Pa, 0.0));
            if (e.slip_area_fraction == 1.0) ++full_sliding;
            if (e.slip_area_fraction > 0.05 && e.slip_area_fraction < 0.95) ++partial;
            if (!with_fields) continue;
            ASSERT_EQ(buffer.count, storage.size());
            const double p0 = e.max_pressure_Pa, v = in.speed_m_s * rigid_slip;
            for (std::size_t n = 0; n < storage.size(); ++n) {
              const PatchElement &f = storage[n], &x = ref.fields[n];
              SCOPED_TRACE(::testing::Message() << "element " << n);
              ASSERT_TRUE(agrees(f.x_m, x.x_m, in.a_m));
              ASSERT_TRUE(agrees(f.y_m, x.y_m, in.b_m));
              ASSERT_TRUE(agrees(f.area_m2, x.area_m2, 0.0));
              ASSERT_TRUE(agrees(f.pressure_Pa, x.pressure_Pa, p0));
              ASSERT_TRUE(agrees(f.traction_x_Pa, x.traction_x_Pa, 0.3 * p0));
              ASSERT_TRUE(agrees(f.traction_y_Pa, x.traction_y_Pa, 0.3 * p0));
              ASSERT_TRUE(agrees(f.slip_velocity_x_m_s, x.slip_velocity_x_m_s, v));
              ASSERT_TRUE(agrees(f.slip_velocity_y_m_s, x.slip_velocity_y_m_s, v));
              ASSERT_EQ(f.slipping, x.slipping);
            }
          }
  // The grid covers both regimes, not only one of them.
  EXPECT_GT(full_sliding, 20);
  EXPECT_GT(partial, 100);
}

}  // namespace
}  // namespace polywear::mechanics
