#include "polywear/mechanics/fastsim.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace polywear::mechanics {
namespace {

constexpr double kPi = 3.14159265358979323846;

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

/** A sink that wants nothing per element. **/
struct NoSink {
  void beginStrip(std::uint32_t, std::uint32_t, double, double, double) {}
  void element(std::uint32_t, double, double, double, double, double, double, double, double,
               bool) {}
  void endStrip(double, double, double, double) {}
};

/** The traction (qx, qy) of an element from the adhesion estimate (px, py): kept when it
lies within the traction bound, else scaled back onto it (sliding). True when sliding. **/
inline bool limitToBound(double px, double py, double bound, double& qx, double& qy) {
  const double m2 = px * px + py * py;
  if (m2 > bound * bound) {
    const double k = bound / std::sqrt(m2);
    qx = px * k;
    qy = py * k;
    return true;
  }
  qx = px;
  qy = py;
  return false;
}

/** One strip at y of width dy (Kalker 1982, subroutine SIM): traction at the element
centres, marching from the leading edge; the first step is half an element. The spin
term of qy is integrated exactly: ∫ fy x dx over a step is fy x̄ Δx, x̄ its midpoint. The
sink also gets the half step from the last centre to the trailing edge, where the bound
and so the traction vanish. **/
template <class Sink>
inline void solveStrip(const Terms& u, double y, double dy, std::uint32_t nx, std::uint32_t index,
                       Sums& s, Sink& sink) {
  const double xl2 = std::max(0.0, 1.0 - y * y);
  const double xl = std::sqrt(xl2);
  const double dx = 2.0 * xl / nx;
  const double sx = u.ux - u.fx * y;
  sink.beginStrip(index, nx, y, dx, dy);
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
    const bool slipping = limitToBound(px, py, bound, qx, qy);
    nslip += slipping;
    sink.element(i, x, xm, step, bound, px, py, qx, qy, slipping);
    tx += qx;
    ty += qy;
    xqy += x * qy;
    xo = x;
  }
  const double step = 0.5 * dx, xm = xo - 0.5 * step;
  sink.endStrip(xm, step, qx - sx * step, qy - (u.uy + u.fy * xm) * step);
  const double da = dx * dy;
  s.tx += tx * da;
  s.ty += ty * da;
  s.xqy += xqy * da;
  s.yqx += y * tx * da;
  s.slip_area += nslip * da;
  s.area += nx * da;
}

/** The strips at +y and −y together: they share their geometry and the lateral terms,
and solving them in one loop gives the processor two independent dependency chains
(the traction of an element depends on the one before it through a square root and a
division in the slip zone). Same arithmetic as solveStrip. **/
template <class Sink>
inline void solveStripPair(const Terms& u, double y, double dy, std::uint32_t nx,
                           std::uint32_t upper_index, std::uint32_t lower_index, Sums& s,
                           Sink& upper, Sink& lower) {
  const double xl2 = std::max(0.0, 1.0 - y * y);
  const double xl = std::sqrt(xl2);
  const double dx = 2.0 * xl / nx;
  const double sxu = u.ux - u.fx * y, sxl = u.ux + u.fx * y;
  upper.beginStrip(upper_index, nx, y, dx, dy);
  lower.beginStrip(lower_index, nx, -y, dx, dy);
  double qxu = 0.0, qyu = 0.0, qxl = 0.0, qyl = 0.0, xo = xl;
  double txu = 0.0, tyu = 0.0, xqyu = 0.0, txl = 0.0, tyl = 0.0, xqyl = 0.0;
  std::uint32_t nslip = 0;
  for (std::uint32_t i = 0; i < nx; ++i) {
    const double x = xl - (i + 0.5) * dx;
    const double step = xo - x;
    const double xm = 0.5 * (xo + x);
    const double sy = (u.uy + u.fy * xm) * step;
    const double bound = xl2 - x * x;
    const double pxu = qxu - sxu * step, pyu = qyu - sy;
    const double pxl = qxl - sxl * step, pyl = qyl - sy;
    const bool slipu = limitToBound(pxu, pyu, bound, qxu, qyu);
    const bool slipl = limitToBound(pxl, pyl, bound, qxl, qyl);
    nslip += slipu + slipl;
    upper.element(i, x, xm, step, bound, pxu, pyu, qxu, qyu, slipu);
    lower.element(i, x, xm, step, bound, pxl, pyl, qxl, qyl, slipl);
    txu += qxu;
    tyu += qyu;
    xqyu += x * qyu;
    txl += qxl;
    tyl += qyl;
    xqyl += x * qyl;
    xo = x;
  }
  const double step = 0.5 * dx, xm = xo - 0.5 * step;
  const double sy = (u.uy + u.fy * xm) * step;
  upper.endStrip(xm, step, qxu - sxu * step, qyu - sy);
  lower.endStrip(xm, step, qxl - sxl * step, qyl - sy);
  const double da = dx * dy;
  s.tx += (txu + txl) * da;
  s.ty += (tyu + tyl) * da;
  s.xqy += (xqyu + xqyl) * da;
  s.yqx += y * (txu - txl) * da;
  s.slip_area += nslip * da;
  s.area += 2.0 * nx * da;
}

/** Everything the SI solution needs per element: the slip velocity, the frictional
power and, when asked for, the patch fields.

A step runs from one element centre to the next (the first from the leading edge, the
last to the trailing edge, both half an element long). Its slip is
s = V L τ0 (q − q*)/(a Δx) (fastsim.h) and its frictional power per unit length
−τ̄·s, τ̄ the mean of the tractions at its two ends: then Σ τ̄·Δq telescopes to zero
along a strip (the traction vanishes at both edges) and the total power obeys the
discrete energy balance of the simplified theory, −V(Fx ξ + Fy η + Mz φ) for a single
flexibility. Pairing the step slip with the end traction instead misses or doubles
the energy released where the traction falls to zero at the trailing edge.

Each element covers the second half of the step ending at its centre and the first
half of the next one, so its power density P is the mean of the two. The slip velocity
reported for the element is opposite to its traction τ with magnitude P/|τ|: the slip
that does the element's frictional work, so that Σ −τ·s ΔA over the fields equals the
frictional power and, in the slip zone where |τ| = μp, p|s| is the work over μ (what an
Archard-type wear law integrates). Where τ = 0 it is the mean slip of the two steps. **/
class PhysicalSink {
 public:
  PhysicalSink(const FastsimInput& in, const FastsimFlexibilities& L, double p0,
               PatchBuffer* fields)
      : a_(in.a_m),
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
        tau0_(in.material.friction_coefficient * p0),
        speed_(in.speed_m_s),
        fields_(fields) {}

  void beginStrip(std::uint32_t index, std::uint32_t nx, double y, double dx, double dy) {
    y_ = y;
    dx_ = dx;
    dxdy_ = dx * dy;
    slip_scale_ = speed_ * tau0_ / (a_ * dx);
    wx_ = xi_ - phi_ * b_ * y;
    wx_elastic_ = xi_ * inv_l1_ - phi_ * b_ * y * inv_l3_;
    if (phi_ == 0.0)
      strip_flexibility_ = flexibilityOf(
          wx_ * wx_ + eta_ * eta_, wx_elastic_ * wx_elastic_ + eta_ * inv_l2_ * eta_ * inv_l2_);
    if (fields_) strip_ = fields_->elements + static_cast<std::size_t>(index) * nx;
    have_previous_ = false;
    qx_before_ = qy_before_ = 0.0;
  }

  void element(std::uint32_t i, double x, double xm, double step, double bound, double px,
               double py, double qx, double qy, bool slipping) {
    Step s = stepOf(xm, step, qx, qy, px, py);
    if (have_previous_) finishPrevious(s);
    prev_ = {i, x, bound, qx, qy, s, slipping};
    have_previous_ = true;
    qx_before_ = qx;
    qy_before_ = qy;
  }

  void endStrip(double xm, double step, double px, double py) {
    const Step s = stepOf(xm, step, 0.0, 0.0, px, py);
    if (have_previous_) finishPrevious(s);
  }

  /** Σ −τ·s ΔA in W. **/
  double power() const { return power_ * a_ * b_; }

 private:
  struct Step {
    double sx = 0.0, sy = 0.0;  ///< slip velocity
    double power = 0.0;         ///< −τ̄·s per unit traction scale τ0
  };
  struct Pending {
    std::uint32_t i;
    double x, bound, qx, qy;
    Step step;  ///< the step ending at the centre
    bool slipping;
  };

  /** The step ending at traction (qx, qy) whose predictor was (px, py). **/
  Step stepOf(double xm, double step, double qx, double qy, double px, double py) const {
    Step s;
    const double dqx = qx - px, dqy = qy - py;
    if (dqx == 0.0 && dqy == 0.0) return s;
    double L = strip_flexibility_;
    if (phi_ != 0.0) {
      // Flexibility that maps the elastic slip back onto the rigid slip (fastsim.h).
      const double wy = eta_ + phi_ * a_ * xm;
      const double wy_elastic = eta_ * inv_l2_ + phi_ * a_ * xm * inv_l3_;
      L = flexibilityOf(wx_ * wx_ + wy * wy, wx_elastic_ * wx_elastic_ + wy_elastic * wy_elastic);
    }
    // Steps are a full element long but for the first and the last, half an element.
    const double scale = step < 0.75 * dx_ ? 2.0 * L * slip_scale_ : L * slip_scale_;
    s.sx = scale * dqx;
    s.sy = scale * dqy;
    s.power = -0.5 * ((qx_before_ + qx) * s.sx + (qy_before_ + qy) * s.sy);
    return s;
  }

  double flexibilityOf(double w2, double we2) const {
    const double L = we2 > 0.0 ? std::sqrt(w2 / we2) : l_max_;
    return std::min(std::max(L, l_min_), l_max_);
  }

  void finishPrevious(const Step& next) {
    const Pending& e = prev_;
    const double power = 0.5 * (e.step.power + next.power);  // per unit τ0
    power_ += tau0_ * power * dxdy_;
    if (!fields_) return;
    double sx = 0.5 * (e.step.sx + next.sx), sy = 0.5 * (e.step.sy + next.sy);
    const double q2 = e.qx * e.qx + e.qy * e.qy;
    if (q2 > 0.0 && (sx != 0.0 || sy != 0.0)) {
      const double k = -power / q2;  // s = −τ̂ P/|τ|, in units of τ0 q
      sx = k * e.qx;
      sy = k * e.qy;
    }
    PatchElement& f = strip_[e.i];
    f.x_m = a_ * e.x;
    f.y_m = b_ * y_;
    f.area_m2 = a_ * b_ * dxdy_;
    f.pressure_Pa = p0_ * e.bound;
    f.traction_x_Pa = tau0_ * e.qx;
    f.traction_y_Pa = tau0_ * e.qy;
    f.slip_velocity_x_m_s = sx;
    f.slip_velocity_y_m_s = sy;
    f.slipping = e.slipping ? 1u : 0u;
  }

  double a_, b_, xi_, eta_, phi_;
  double inv_l1_, inv_l2_, inv_l3_, l_min_, l_max_;
  double p0_, tau0_, speed_;
  PatchBuffer* fields_;
  PatchElement* strip_ = nullptr;
  double y_ = 0.0, dx_ = 0.0, dxdy_ = 0.0, slip_scale_ = 0.0, strip_flexibility_ = 0.0;
  double wx_ = 0.0, wx_elastic_ = 0.0;
  double qx_before_ = 0.0, qy_before_ = 0.0;
  double power_ = 0.0;
  Pending prev_{};
  bool have_previous_ = false;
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
                        ? N / (a * b * gridPressureIntegral(nx, ny))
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
  PhysicalSink upper(in, L, p0, fields), lower(in, L, p0, fields);
  const double dy = 2.0 / ny;
  for (std::uint32_t j = 0; j < ny / 2; ++j)
    solveStripPair(u, 1.0 - (j + 0.5) * dy, dy, nx, ny - 1 - j, j, s, upper, lower);
  if (ny % 2 == 1) solveStrip(u, 0.0, dy, nx, ny / 2, s, upper);
  if (fields) fields->count = static_cast<std::size_t>(nx) * ny;

  const double scale = tau0 * a * b;
  r.force_longitudinal_N = scale * s.tx;
  r.force_lateral_N = scale * s.ty;
  r.spin_moment_Nm = scale * (a * s.xqy - b * s.yqx);
  r.slip_area_fraction = s.area > 0.0 ? s.slip_area / s.area : 0.0;
  r.frictional_power_W = upper.power() + lower.power();
  return r;
}

Fastsim1982Result calcFastsimKalker1982(const Fastsim1982Case& c) {
  if (c.mx < 1 || c.my < 1) throw std::invalid_argument("mx and my must be >= 1");
  if (!(c.tol > 0.0)) throw std::invalid_argument("tol must be > 0");
  const Terms u{c.ux, c.uy, c.fx, c.fy};
  Sums s;
  NoSink sink;
  if (std::abs(c.ux) > std::abs(c.fx) || std::abs(c.uy) > std::abs(c.fy)) {
    const double dy = 2.0 / c.my;
    for (std::uint32_t j = 0; j < c.my; ++j)
      solveStrip(u, -1.0 + (j + 0.5) * dy, dy, c.mx, j, s, sink);
  } else {
    // The longitudinal slip ux − fx y changes sign at y = ux/fx: strips end on that line
    // from both sides, and the one next to it is refined (Kalker 1982).
    const double yc = c.fx != 0.0 ? c.ux / c.fx : 0.0;
    for (const double side : {1.0, -1.0}) {
      const double width = 1.0 - yc * side;
      const int n = static_cast<int>(std::floor(width * c.my / 2.0)) + 1;
      double dy = width / n;
      for (int j = 0; j + 1 < n; ++j)
        solveStrip(u, side * (1.0 - (j + 0.5) * dy), dy, c.mx, 0, s, sink);
      const double near = yc * side;
      while (c.tol < dy / 2.0) {
        dy /= 2.0;
        solveStrip(u, side * (near + 1.5 * dy), dy, c.mx, 0, s, sink);
      }
      solveStrip(u, side * (near + 0.5 * dy), dy, c.mx, 0, s, sink);
    }
  }
  return {2.0 * s.tx / kPi, 2.0 * s.ty / kPi};
}

}  // namespace polywear::mechanics
