#include "polywear/mechanics/fastsim.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace polywear::mechanics {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The strip march below is written as small member functions; they must be inlined
// into the function that runs the march, so that it can be compiled for wider vectors.
#if defined(__GNUC__) || defined(__clang__)
#define FASTSIM_INLINE inline __attribute__((always_inline))
#else
#define FASTSIM_INLINE inline
#endif

/** Normalised creepage terms of Kalker (1982): see Fastsim1982Case. **/
struct Terms {
  double ux = 0.0;
  double uy = 0.0;
  double fx = 0.0;
  double fy = 0.0;
};

/** Normalised totals over the unit disc. **/
struct Sums {
  double tx = 0.0;   ///< Σ qx ΔA
  double ty = 0.0;   ///< Σ qy ΔA
  double xqy = 0.0;  ///< Σ x qy ΔA
  double yqx = 0.0;  ///< Σ y qx ΔA
  double slip_area = 0.0;
  double area = 0.0;
};

/** One strip at y of width dy (Kalker 1982, subroutine SIM): traction at the element
centres, marching from the leading edge; the first step is half an element. The spin
term of qy is integrated exactly: ∫ fy x dx over a step is fy x̄ Δx, x̄ its midpoint.
Used for the non-uniform strips of calcFastsimKalker1982; calcFastsim marches many
strips side by side (StripMarch) with the same arithmetic per element. **/
inline void solveStrip(const Terms& u, double y, double dy, std::uint32_t nx, Sums& s) {
  const double xl2 = std::max(0.0, 1.0 - y * y);
  const double xl = std::sqrt(xl2);
  const double dx = 2.0 * xl / nx;
  const double sx = u.ux - u.fx * y;
  double qx = 0.0, qy = 0.0, xo = xl;
  double tx = 0.0, ty = 0.0, xqy = 0.0;
  std::uint32_t nslip = 0;
  for (std::uint32_t i = 0; i < nx; ++i) {
    const double x = xl - (i + 0.5) * dx;
    const double step = xo - x;
    const double xm = 0.5 * (xo + x);
    const double px = qx - sx * step;
    const double py = qy - (u.uy + u.fy * xm) * step;
    const double bound = xl2 - x * x;
    const double m2 = px * px + py * py;
    qx = px;
    qy = py;
    if (m2 > bound * bound) {
      const double k = bound / std::sqrt(m2);
      qx = px * k;
      qy = py * k;
      ++nslip;
    }
    tx += qx;
    ty += qy;
    xqy += x * qy;
    xo = x;
  }
  const double da = dx * dy;
  s.tx += tx * da;
  s.ty += ty * da;
  s.xqy += xqy * da;
  s.yqx += y * tx * da;
  s.slip_area += nslip * da;
  s.area += nx * da;
}

/** The flexibility that maps the elastic slip back onto the rigid slip (fastsim.h),
from |w|² and |w_elastic|², kept within [l_min, l_max]; branch-free so that the loops
that call it vectorise. **/
FASTSIM_INLINE double flexibilityOf(double w2, double we2, double l_min, double l_max) {
  const double root = std::sqrt(w2 / we2);
  const double L = we2 > 0.0 ? root : l_max;
  return std::min(std::max(L, l_min), l_max);
}

/** The strips of calcFastsim, marched side by side: the traction of an element depends
on the one before it in its strip through a square root and a division in the slip
zone, so one strip at a time is bound by the latency of that chain. Marching a block
of strips element column by element column gives the processor independent work in
every column, and the inner loops over the strips, written without branches (where
they are needed at all, the bound and the flexibility are evaluated in every strip and
selected), are vectorised; see column() for where they are not needed.
The arithmetic per element is that of solveStrip, in the same order, and the totals
are combined strip pair by strip pair as before, so the forces do not depend on how
the strips are blocked.

Strip layout: lane 2p is the strip at y = 1 − (p + ½)dy (strip index ny − 1 − p),
lane 2p + 1 the one at −y (index p); for odd ny the middle strip (y = 0) is the last
lane of the last block. Pairs share their geometry, as in Kalker's SIM loop.

Slip velocity and frictional power (fastsim.h). A step runs from one element centre to
the next (the first from the leading edge, the last to the trailing edge, both half an
element long). Its slip is s = V L τ0 (q − q*)/(a Δx) and its frictional power per unit
length −τ̄·s, τ̄ the mean of the tractions at its two ends: then Σ τ̄·Δq telescopes to
zero along a strip (the traction vanishes at both edges) and the total power obeys the
discrete energy balance of the simplified theory, −V(Fx ξ + Fy η + Mz φ) for a single
flexibility. Pairing the step slip with the end traction instead misses or doubles the
energy released where the traction falls to zero at the trailing edge. In adhesion
q = q*, so the step's slip and power vanish exactly.

Each element covers the second half of the step ending at its centre and the first
half of the next one, so its power density P is the mean of the two. The slip velocity
reported for it is opposite to its traction τ with magnitude P/|τ|: the slip that does
the element's frictional work, so that Σ −τ·s ΔA over the fields equals the frictional
power and, in the slip zone where |τ| = μp, p|s| is the work over μ (what an
Archard-type wear law integrates). Where τ = 0 it is the mean slip of the two steps. **/
class StripMarch {
 public:
  /** Strips marched together: the state of a block lives on the stack. **/
  static constexpr std::uint32_t kLanes = 64;

 private:
  /** The state of the march and the strip totals, per lane. **/
  struct LaneState {
    double qx[kLanes], qy[kLanes], xo[kLanes];
    double tx[kLanes], ty[kLanes], xqy[kLanes], nslip[kLanes];
    double step_power[kLanes], power[kLanes];
  };

 public:
  StripMarch(const FastsimInput& in, const FastsimFlexibilities& L, const Terms& u, double p0,
             double tau0, std::uint32_t nx, std::uint32_t ny, PatchBuffer* fields)
      : u_(u),
        a_(in.a_m),
        b_(in.b_m),
        xi_(in.creepage.longitudinal),
        eta_(in.creepage.lateral),
        phi_(in.creepage.spin_1_per_m),
        inv_l1_(1.0 / L.L1_m_per_Pa),
        inv_l2_(1.0 / L.L2_m_per_Pa),
        inv_l3_(1.0 / L.L3_m_per_Pa),
        l_min_(std::min({L.L1_m_per_Pa, L.L2_m_per_Pa, L.L3_m_per_Pa})),
        l_max_(std::max({L.L1_m_per_Pa, L.L2_m_per_Pa, L.L3_m_per_Pa})),
        p0_(p0),
        tau0_(tau0),
        speed_(in.speed_m_s),
        nx_(nx),
        ny_(ny),
        dy_(2.0 / ny),
        fields_(fields) {}

  /** Marches every strip; the totals go to `s`, the frictional power to power(). **/
  FASTSIM_INLINE void run(Sums& s) {
    const std::uint32_t pairs = ny_ / 2, pairs_per_block = kLanes / 2;
    for (std::uint32_t first = 0; first < pairs || (first == pairs && ny_ % 2 == 1);
         first += pairs_per_block) {
      const std::uint32_t count = std::min(pairs - std::min(first, pairs), pairs_per_block);
      const bool middle = first + count == pairs && ny_ % 2 == 1 && 2 * count < kLanes;
      setUp(first, count, middle);
      if (phi_ != 0.0)
        march<true>();
      else
        march<false>();
      collect(count, middle, s);
      if (middle) break;
    }
  }

  /** Σ −τ·s ΔA in W. **/
  double power() const { return power_upper_ * a_ * b_ + power_lower_ * a_ * b_; }

 private:
  /** Lays out the lanes of pairs first .. first + count − 1 (and the middle strip); the
  two strips of a pair share their geometry. **/
  FASTSIM_INLINE void setUp(std::uint32_t first, std::uint32_t count, bool middle) {
    lanes_ = 2 * count + (middle ? 1 : 0);
    sliding_ = 0;
    for (std::uint32_t p = 0; p < count; ++p) {
      const double y = 1.0 - (first + p + 0.5) * dy_;
      setPair(2 * p, y, ny_ - 1 - (first + p), first + p);
    }
    if (middle) setPair(2 * count, 0.0, ny_ / 2, ny_);
  }

  /** Lanes l (the strip at y, index `upper`) and l + 1 (the strip at −y, index `lower`;
  none when lower = ny). **/
  FASTSIM_INLINE void setPair(std::uint32_t l, double y, std::uint32_t upper, std::uint32_t lower) {
    const double xl2 = std::max(0.0, 1.0 - y * y);
    const double xl = std::sqrt(xl2);
    const double dx = 2.0 * xl / nx_;
    const double dxdy = dx * dy_, slip_scale = speed_ * tau0_ / (a_ * dx);
    for (std::uint32_t m = l; m < l + (lower < ny_ ? 2 : 1); ++m) {
      const double y_strip = m == l ? y : -y;
      y_[m] = y_strip;
      xl_[m] = xl;
      xl2_[m] = xl2;
      dx_[m] = dx;
      sx_[m] = u_.ux - u_.fx * y_strip;
      LaneState& st = state_[0];
      st.qx[m] = st.qy[m] = 0.0;
      st.xo[m] = xl;
      st.tx[m] = st.ty[m] = st.xqy[m] = st.nslip[m] = 0.0;
      st.step_power[m] = st.power[m] = 0.0;
      dxdy_[m] = dxdy;
      slip_scale_[m] = slip_scale;
      const double wx = xi_ - phi_ * b_ * y_strip;
      const double wx_elastic = xi_ * inv_l1_ - phi_ * b_ * y_strip * inv_l3_;
      wx2_[m] = wx * wx;
      wx_elastic2_[m] = wx_elastic * wx_elastic;
      if (phi_ == 0.0)
        strip_flexibility_[m] =
            flexibilityOf(wx2_[m] + eta_ * eta_, wx_elastic2_[m] + eta_ * inv_l2_ * eta_ * inv_l2_,
                          l_min_, l_max_);
      strip_[m] = m == l ? upper : lower;
    }
  }

  template <bool Spin>
  FASTSIM_INLINE void march() {
    if (fields_)
      marchColumns<Spin, true>();
    else
      marchColumns<Spin, false>();
  }

  /** Column i reads the state of the lanes from state_[i % 2] and writes the next one
  to the other, so that the two never alias. **/
  template <bool Spin, bool Fields>
  FASTSIM_INLINE void marchColumns() {
    column<true, Spin, Fields, 0>(0);
    std::uint32_t i = 1;
    for (; i + 1 < nx_; i += 2) {
      column<false, Spin, Fields, 1>(i);
      column<false, Spin, Fields, 0>(i + 1);
    }
    if (i < nx_) column<false, Spin, Fields, 1>(i);
    trailingEdge<Spin, Fields>(state_[nx_ % 2]);
  }

  /** Element i of every lane. The step into the first element is half an element long,
  and no element is finished by it.

  The slip zone covers a few elements at the trailing end of most strips, and more of
  the outer ones (the lanes of the first pairs). Every lane is first advanced as if it
  adhered: the traction is the predictor and the step dissipates nothing, exactly what
  the full arithmetic gives there. Then the lanes up to the last one that slips are
  advanced again with the traction bound, the flexibility and the step power, a square
  root and a division each, from the same state. **/
  template <bool First, bool Spin, bool Fields, unsigned From>
  FASTSIM_INLINE void column(std::uint32_t i) {
    const LaneState& o = state_[From];
    LaneState& w = state_[1 - From];
    const double centre = i + 0.5;
    const double uy = u_.uy, fy = u_.fy, tau0 = tau0_;
    const std::uint32_t n = lanes_;
    if (2 * sliding_ > n) {
      // Most of the previous column slid: so will this one, and the adhesion pass
      // would mostly be done again.
      sliding_ = slipZone<First, Spin, Fields>(i, n, o, w);
      return;
    }
    for (std::uint32_t l = 0; l < n; ++l) {
      const double x = xl_[l] - centre * dx_[l];
      const double step = o.xo[l] - x;
      const double xm = 0.5 * (o.xo[l] + x);
      const double px = o.qx[l] - sx_[l] * step;
      const double py = o.qy[l] - (uy + fy * xm) * step;
      const double bound = xl2_[l] - x * x;
      slipping_[l] = px * px + py * py > bound * bound ? 1.0 : 0.0;
      w.power[l] =
          First ? o.power[l] : o.power[l] + tau0 * (0.5 * (o.step_power[l] + 0.0)) * dxdy_[l];
      w.step_power[l] = 0.0;
      w.qx[l] = px;
      w.qy[l] = py;
      w.tx[l] = o.tx[l] + px;
      w.ty[l] = o.ty[l] + py;
      w.xqy[l] = o.xqy[l] + x * py;
      w.nslip[l] = o.nslip[l];
      w.xo[l] = x;
      if (Fields) keep(l, i, x, bound, px, py, 0.0, 0.0, 0.0, false);
    }
    std::uint32_t sliding = n;  // 1 + the last lane that slips
    while (sliding > 0 && slipping_[sliding - 1] == 0.0) --sliding;
    sliding_ = sliding;
    // Whole vectors of lanes: the loop then ends where the compiler expects it to.
    sliding = std::min(n, (sliding + 3) & ~3u);
    if (sliding > 0) slipZone<First, Spin, Fields>(i, sliding, o, w);
  }

  /** Lanes [0, end) of column i from the state o to w, with the full arithmetic. **/
  template <bool First, bool Spin, bool Fields>
  FASTSIM_INLINE std::uint32_t slipZone(std::uint32_t i, std::uint32_t end, const LaneState& o,
                                        LaneState& w) {
    double slipping_lanes = 0.0;
    const double centre = i + 0.5;
    const double uy = u_.uy, fy = u_.fy, l_min = l_min_, l_max = l_max_;
    const double eta = eta_, phia = phi_ * a_, eta_l2 = eta_ * inv_l2_, inv_l3 = inv_l3_;
    const double tau0 = tau0_;
    for (std::uint32_t l = 0; l < end; ++l) {
      const double x = xl_[l] - centre * dx_[l];
      const double step = o.xo[l] - x;
      const double xm = 0.5 * (o.xo[l] + x);
      const double px = o.qx[l] - sx_[l] * step;
      const double py = o.qy[l] - (uy + fy * xm) * step;
      const double bound = xl2_[l] - x * x;
      const double m2 = px * px + py * py;
      const bool slipping = m2 > bound * bound;
      const double limit = bound / std::sqrt(m2);
      const double k = slipping ? limit : 1.0;
      const double qx = px * k, qy = py * k;
      const double wy = eta + phia * xm;
      const double wy_elastic = eta_l2 + phia * xm * inv_l3;
      const double L = Spin ? flexibilityOf(wx2_[l] + wy * wy,
                                            wx_elastic2_[l] + wy_elastic * wy_elastic, l_min, l_max)
                            : strip_flexibility_[l];
      const double scale = First ? 2.0 * L * slip_scale_[l] : L * slip_scale_[l];
      const double ssx = scale * (qx - px), ssy = scale * (qy - py);
      const double p = -0.5 * ((o.qx[l] + qx) * ssx + (o.qy[l] + qy) * ssy);
      w.power[l] =
          First ? o.power[l] : o.power[l] + tau0 * (0.5 * (o.step_power[l] + p)) * dxdy_[l];
      w.step_power[l] = p;
      w.qx[l] = qx;
      w.qy[l] = qy;
      w.tx[l] = o.tx[l] + qx;
      w.ty[l] = o.ty[l] + qy;
      w.xqy[l] = o.xqy[l] + x * qy;
      w.nslip[l] = o.nslip[l] + (slipping ? 1.0 : 0.0);
      w.xo[l] = x;
      slipping_lanes += slipping ? 1.0 : 0.0;
      if (Fields) keep(l, i, x, bound, qx, qy, ssx, ssy, p, slipping);
    }
    return static_cast<std::uint32_t>(slipping_lanes);
  }

  /** What finishFields() needs of element i of lane l, kept in its patch element until
  the step out of it is known. **/
  FASTSIM_INLINE void keep(std::uint32_t l, std::uint32_t i, double x, double bound, double qx,
                           double qy, double ssx, double ssy, double p, bool slipping) {
    PatchElement& f = fields_->elements[static_cast<std::size_t>(strip_[l]) * nx_ + i];
    f.x_m = x;
    f.pressure_Pa = bound;
    f.traction_x_Pa = qx;
    f.traction_y_Pa = qy;
    f.slip_velocity_x_m_s = ssx;
    f.slip_velocity_y_m_s = ssy;
    f.area_m2 = p;
    f.slipping = slipping ? 1u : 0u;
  }

  /** The half step from the last centre to the trailing edge, where the bound and so
  the traction vanish: it finishes the last element. **/
  template <bool Spin, bool Fields>
  FASTSIM_INLINE void trailingEdge(LaneState& st) {
    const double uy = u_.uy, fy = u_.fy, l_min = l_min_, l_max = l_max_;
    const double eta = eta_, phia = phi_ * a_, eta_l2 = eta_ * inv_l2_, inv_l3 = inv_l3_;
    const double tau0 = tau0_;
    for (std::uint32_t l = 0; l < lanes_; ++l) {
      const double step = 0.5 * dx_[l], xm = st.xo[l] - 0.5 * step;
      const double px = st.qx[l] - sx_[l] * step;
      const double py = st.qy[l] - (uy + fy * xm) * step;
      const double wy = eta + phia * xm;
      const double wy_elastic = eta_l2 + phia * xm * inv_l3;
      const double L = Spin ? flexibilityOf(wx2_[l] + wy * wy,
                                            wx_elastic2_[l] + wy_elastic * wy_elastic, l_min, l_max)
                            : strip_flexibility_[l];
      const double scale = 2.0 * L * slip_scale_[l];
      const double ssx = scale * (0.0 - px), ssy = scale * (0.0 - py);
      const double p = -0.5 * ((st.qx[l] + 0.0) * ssx + (st.qy[l] + 0.0) * ssy);
      st.power[l] += tau0 * (0.5 * (st.step_power[l] + p)) * dxdy_[l];
      if (Fields) finishFields(l, ssx, ssy, p);
    }
  }

  /** Turns what column() kept of lane l into the patch fields, the step out of the
  last element being (sx, sy, power). **/
  FASTSIM_INLINE void finishFields(std::uint32_t l, double sx_end, double sy_end,
                                   double power_end) {
    PatchElement* strip = fields_->elements + static_cast<std::size_t>(strip_[l]) * nx_;
    const double y = b_ * y_[l], area = a_ * b_ * dxdy_[l];
    for (std::uint32_t i = 0; i < nx_; ++i) {
      PatchElement& e = strip[i];
      const bool last = i + 1 == nx_;
      const double next_sx = last ? sx_end : strip[i + 1].slip_velocity_x_m_s;
      const double next_sy = last ? sy_end : strip[i + 1].slip_velocity_y_m_s;
      const double next_power = last ? power_end : strip[i + 1].area_m2;
      const double power = 0.5 * (e.area_m2 + next_power);  // per unit τ0
      double sx = 0.5 * (e.slip_velocity_x_m_s + next_sx);
      double sy = 0.5 * (e.slip_velocity_y_m_s + next_sy);
      const double qx = e.traction_x_Pa, qy = e.traction_y_Pa;
      const double q2 = qx * qx + qy * qy;
      if (q2 > 0.0 && (sx != 0.0 || sy != 0.0)) {
        const double k = -power / q2;  // s = −τ̂ P/|τ|, in units of τ0 q
        sx = k * qx;
        sy = k * qy;
      }
      e.x_m = a_ * e.x_m;
      e.y_m = y;
      e.area_m2 = area;
      e.pressure_Pa = p0_ * e.pressure_Pa;
      e.traction_x_Pa = tau0_ * qx;
      e.traction_y_Pa = tau0_ * qy;
      e.slip_velocity_x_m_s = sx;
      e.slip_velocity_y_m_s = sy;
    }
  }

  /** Adds the block's strip totals to `s` pair by pair, as Kalker's SIM loop does. **/
  FASTSIM_INLINE void collect(std::uint32_t count, bool middle, Sums& s) {
    const LaneState& st = state_[nx_ % 2];
    for (std::uint32_t p = 0; p < count; ++p) {
      const std::uint32_t up = 2 * p, lo = 2 * p + 1;
      const double da = dx_[up] * dy_;
      s.tx += (st.tx[up] + st.tx[lo]) * da;
      s.ty += (st.ty[up] + st.ty[lo]) * da;
      s.xqy += (st.xqy[up] + st.xqy[lo]) * da;
      s.yqx += y_[up] * (st.tx[up] - st.tx[lo]) * da;
      s.slip_area += (st.nslip[up] + st.nslip[lo]) * da;
      s.area += 2.0 * nx_ * da;
      power_upper_ += st.power[up];
      power_lower_ += st.power[lo];
    }
    if (middle) {
      const std::uint32_t m = 2 * count;
      const double da = dx_[m] * dy_;
      s.tx += st.tx[m] * da;
      s.ty += st.ty[m] * da;
      s.xqy += st.xqy[m] * da;
      s.yqx += y_[m] * st.tx[m] * da;
      s.slip_area += st.nslip[m] * da;
      s.area += nx_ * da;
      power_upper_ += st.power[m];
    }
  }

  const Terms u_;
  const double a_, b_, xi_, eta_, phi_;
  const double inv_l1_, inv_l2_, inv_l3_, l_min_, l_max_;
  const double p0_, tau0_, speed_;
  const std::uint32_t nx_, ny_;
  const double dy_;
  PatchBuffer* const fields_;
  std::uint32_t lanes_ = 0;
  std::uint32_t sliding_ = 0;  ///< slipping lanes (or 1 + the last) in the last column
  double power_upper_ = 0.0, power_lower_ = 0.0;
  // Per lane: geometry, slip and power terms.
  double y_[kLanes], xl_[kLanes], xl2_[kLanes], dx_[kLanes], sx_[kLanes];
  double dxdy_[kLanes], slip_scale_[kLanes], wx2_[kLanes], wx_elastic2_[kLanes];
  double strip_flexibility_[kLanes], slipping_[kLanes];
  LaneState state_[2];
  std::uint32_t strip_[kLanes];
};

/** Σ over the grid of (1 − x² − y²) ΔA in closed form: per strip the midpoint sum of
the parabola is 2 xl³ (2/3 + 1/(3 nx²)). **/
double gridPressureIntegral(std::uint32_t nx, std::uint32_t ny) {
  const double dy = 2.0 / ny;
  double sum = 0.0;
  for (std::uint32_t j = 0; j < ny; ++j) {
    const double y = -1.0 + (j + 0.5) * dy;
    const double xl2 = 1.0 - y * y;
    sum += xl2 * std::sqrt(xl2);
  }
  return 2.0 * sum * dy * (2.0 / 3.0 + 1.0 / (3.0 * double(nx) * nx));
}

/** gridPressureIntegral of the grid last used on this thread: the dynamics solves every
contact on the same grid. **/
double cachedGridPressureIntegral(std::uint32_t nx, std::uint32_t ny) {
  struct Cached {
    std::uint32_t nx = 0, ny = 0;
    double value = 0.0;
  };
  thread_local Cached cached;
  if (cached.nx != nx || cached.ny != ny) cached = {nx, ny, gridPressureIntegral(nx, ny)};
  return cached.value;
}

// On x86-64 the march is compiled again for AVX2 (four strips per instruction instead of
// two) and for AVX-512 (eight), and the widest the processor has is chosen at run time.
// The file is compiled without contraction into fused multiply-adds (which AVX-512F brings
// along), so every operation rounds as in SSE2 and all three give the same bits.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FASTSIM_AVX2 1
__attribute__((target("avx2"))) void runStripMarchAvx2(StripMarch& march, Sums& s) {
  march.run(s);
}
__attribute__((target("avx512f,avx512dq,avx512vl"))) void runStripMarchAvx512(StripMarch& march,
                                                                              Sums& s) {
  march.run(s);
}
#endif

void runStripMarch(StripMarch& march, Sums& s) {
#ifdef FASTSIM_AVX2
  static const bool avx512 = __builtin_cpu_supports("avx512f") &&
                             __builtin_cpu_supports("avx512dq") &&
                             __builtin_cpu_supports("avx512vl");
  if (avx512) {
    runStripMarchAvx512(march, s);
    return;
  }
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) {
    runStripMarchAvx2(march, s);
    return;
  }
#endif
  march.run(s);
}

void requireGrid(const FastsimOptions& o, PatchBuffer* fields) {
  if (o.nx < 1 || o.ny < 1) {
    std::ostringstream os;
    os << "FASTSIM grid must have nx, ny >= 1, got nx = " << o.nx << ", ny = " << o.ny;
    throw std::invalid_argument(os.str());
  }
  if (fields &&
      (fields->elements == nullptr || fields->capacity < static_cast<std::size_t>(o.nx) * o.ny)) {
    std::ostringstream os;
    os << "patch buffer holds " << fields->capacity << " elements, the FASTSIM grid needs "
       << static_cast<std::size_t>(o.nx) * o.ny;
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

FastsimFlexibilities calcFastsimFlexibilities(double a, double b, double G,
                                              const KalkerCoefficients& c) {
  FastsimFlexibilities L;
  L.L1_m_per_Pa = 8.0 * a / (3.0 * c.c11 * G);
  L.L2_m_per_Pa = 8.0 * a / (3.0 * c.c22 * G);
  L.L3_m_per_Pa = kPi * a * std::sqrt(a / b) / (4.0 * c.c23 * G);
  return L;
}

FastsimResult calcFastsim(const FastsimInput& in, const FastsimOptions& options,
                          PatchBuffer* fields) {
  if (!(in.a_m > 0.0) || !(in.b_m > 0.0)) {
    if (in.normal_force_N == 0.0) return calcFastsim(in, KalkerCoefficients{}, options, fields);
  }
  return calcFastsim(in, calcKalkerCoefficients(in.a_m, in.b_m, in.material.poisson_ratio), options,
                     fields);
}

FastsimResult calcFastsim(const FastsimInput& in, const KalkerCoefficients& k,
                          const FastsimOptions& options, PatchBuffer* fields) {
  requireGrid(options, fields);
  const double N = in.normal_force_N, mu = in.material.friction_coefficient;
  if (!(N >= 0.0) || !std::isfinite(N)) {
    std::ostringstream os;
    os << "normal force must be >= 0 N, got " << N;
    throw std::invalid_argument(os.str());
  }
  if (!(mu >= 0.0) || !std::isfinite(mu)) {
    std::ostringstream os;
    os << "friction coefficient must be >= 0, got " << mu;
    throw std::invalid_argument(os.str());
  }
  FastsimResult r;
  r.c11 = k.c11;
  r.c22 = k.c22;
  r.c23 = k.c23;
  if (fields) {
    fields->nx = options.nx;
    fields->ny = options.ny;
    fields->count = 0;
  }
  if (N == 0.0) return r;  // no contact, no patch
  const double a = in.a_m, b = in.b_m, G = in.material.shear_modulus_Pa;
  if (!(a > 0.0) || !(b > 0.0) || !std::isfinite(a) || !std::isfinite(b)) {
    std::ostringstream os;
    os << "semi-axes must be > 0 m for a loaded contact, got a = " << a << ", b = " << b;
    throw std::invalid_argument(os.str());
  }
  if (!(G > 0.0) || !(k.c11 > 0.0) || !(k.c22 > 0.0) || !(k.c23 > 0.0))
    throw std::invalid_argument("FASTSIM needs G > 0 and positive Kalker coefficients");

  const std::uint32_t nx = options.nx, ny = options.ny;
  const double p0 = options.pressure == FastsimPressure::Grid
                        ? N / (a * b * cachedGridPressureIntegral(nx, ny))
                        : 2.0 * N / (kPi * a * b);
  r.max_pressure_Pa = p0;
  const FastsimFlexibilities L = calcFastsimFlexibilities(a, b, G, k);
  const Creepage& c = in.creepage;
  const double tau0 = mu * p0;

  if (tau0 == 0.0) {
    // Frictionless: no traction; every element slides with the rigid slip.
    const bool moving = c.longitudinal != 0.0 || c.lateral != 0.0 || c.spin_1_per_m != 0.0;
    r.slip_area_fraction = moving ? 1.0 : 0.0;
    if (fields) {
      const double dy = 2.0 / ny;
      for (std::uint32_t j = 0; j < ny; ++j) {
        const double y = -1.0 + (j + 0.5) * dy;
        const double xl2 = 1.0 - y * y, xl = std::sqrt(xl2), dx = 2.0 * xl / nx;
        for (std::uint32_t i = 0; i < nx; ++i) {
          const double x = xl - (i + 0.5) * dx;
          PatchElement& e = fields->elements[fields->count++];
          e = PatchElement{};
          e.x_m = a * x;
          e.y_m = b * y;
          e.area_m2 = a * b * dx * dy;
          e.pressure_Pa = p0 * (xl2 - x * x);
          e.slip_velocity_x_m_s = in.speed_m_s * (c.longitudinal - c.spin_1_per_m * b * y);
          e.slip_velocity_y_m_s = in.speed_m_s * (c.lateral + c.spin_1_per_m * a * x);
          e.slipping = moving ? 1u : 0u;
        }
      }
    }
    return r;
  }

  Terms u;
  u.ux = a * c.longitudinal / (L.L1_m_per_Pa * tau0);
  u.uy = a * c.lateral / (L.L2_m_per_Pa * tau0);
  u.fx = a * b * c.spin_1_per_m / (L.L3_m_per_Pa * tau0);
  u.fy = a * a * c.spin_1_per_m / (L.L3_m_per_Pa * tau0);

  Sums s;
  StripMarch march(in, L, u, p0, tau0, nx, ny, fields);
  runStripMarch(march, s);
  if (fields) fields->count = static_cast<std::size_t>(nx) * ny;

  const double scale = tau0 * a * b;
  r.force_longitudinal_N = scale * s.tx;
  r.force_lateral_N = scale * s.ty;
  r.spin_moment_Nm = scale * (a * s.xqy - b * s.yqx);
  r.slip_area_fraction = s.area > 0.0 ? s.slip_area / s.area : 0.0;
  r.frictional_power_W = march.power();
  return r;
}

Fastsim1982Result calcFastsimKalker1982(const Fastsim1982Case& c) {
  if (c.mx < 1 || c.my < 1) throw std::invalid_argument("mx and my must be >= 1");
  if (!(c.tol > 0.0)) throw std::invalid_argument("tol must be > 0");
  const Terms u{c.ux, c.uy, c.fx, c.fy};
  Sums s;
  if (std::abs(c.ux) > std::abs(c.fx) || std::abs(c.uy) > std::abs(c.fy)) {
    const double dy = 2.0 / c.my;
    for (std::uint32_t j = 0; j < c.my; ++j) solveStrip(u, -1.0 + (j + 0.5) * dy, dy, c.mx, s);
  } else {
    // The longitudinal slip ux − fx y changes sign at y = ux/fx: strips end on that line
    // from both sides, and the one next to it is refined (Kalker 1982).
    const double yc = c.fx != 0.0 ? c.ux / c.fx : 0.0;
    for (const double side : {1.0, -1.0}) {
      const double width = 1.0 - yc * side;
      const int n = static_cast<int>(std::floor(width * c.my / 2.0)) + 1;
      double dy = width / n;
      for (int j = 0; j + 1 < n; ++j) solveStrip(u, side * (1.0 - (j + 0.5) * dy), dy, c.mx, s);
      const double near = yc * side;
      while (c.tol < dy / 2.0) {
        dy /= 2.0;
        solveStrip(u, side * (near + 1.5 * dy), dy, c.mx, s);
      }
      solveStrip(u, side * (near + 0.5 * dy), dy, c.mx, s);
    }
  }
  return {2.0 * s.tx / kPi, 2.0 * s.ty / kPi};
}

}  // namespace polywear::mechanics

#undef FASTSIM_INLINE
#undef FASTSIM_AVX2
