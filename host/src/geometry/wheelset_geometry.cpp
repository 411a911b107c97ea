#include "geometry/wheelset_geometry.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

namespace polywear::geometry {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/** Depth of the valley that separates two contact candidates: shallower dips of the
vertical gap are one (conformal) contact zone, not two contacts. **/
constexpr double kProminence = 1e-6;
constexpr std::size_t kNone = static_cast<std::size_t>(-1);
/** A contact point that moves farther than this along the wheel between neighbouring
table nodes (a sweep through the flange root, say) is treated like a jump: z_touch has
a near-kink there that a cubic through both nodes would round off. **/
constexpr double kSweep = 2e-3;

enum Field : std::size_t {
  kYWheel = 0,
  kYRail,
  kRadius,
  kAngle,
  kCurvWheel,
  kCurvRail,
  kSecondGap
};

/** The local maximum reached from sample k by climbing without descending more than
kProminence below the best value found so far. **/
std::size_t climb(const std::vector<double>& q, std::size_t k) {
  std::size_t best = k, lo = k, hi = k;
  const std::size_t n = q.size();
  for (bool grown = true; grown;) {
    grown = false;
    while (lo > 0 && q[lo - 1] >= q[best] - kProminence) {
      --lo;
      if (q[lo] > q[best]) best = lo;
      grown = true;
    }
    while (hi + 1 < n && q[hi + 1] >= q[best] - kProminence) {
      ++hi;
      if (q[hi] > q[best]) best = hi;
      grown = true;
    }
  }
  return best;
}

double lerp(double a, double b, double t) {
  return a + (b - a) * t;
}

double lerpGap(double a, double b, double t) {
  if (std::isinf(a) || std::isinf(b)) return t < 0.5 ? a : b;
  return lerp(a, b, t);
}

}  // namespace

/** One search: the sampled q, the two best separate maxima, refined. **/
struct WheelsetGeometry::Search {
  std::vector<double> q;
  std::size_t k1 = 0, k2 = kNone;
  double y_loc = 0.0, phi_loc = 0.0;
  double u1 = 0.0, q1 = -kInf;
  double u2 = 0.0, q2 = -kInf;
};

struct WheelsetGeometry::RowValue {
  double z = 0.0, zy = 0.0, zphi = 0.0;
  std::array<double, 7> f{};
  std::size_t based = 0;  // node index (i or i+1) whose branch this is
};

/** What a contact point needs at each sample of a gap profile (local frame: η outward
from the track centre). **/
struct WheelsetGeometry::GapSamples {
  std::vector<double> u, eta, radius, angle, k_wheel, k_rail;
};

namespace {

/** q and its derivatives along the wheel profile at u (see the file comment). **/
struct QPoint {
  double q = 0.0, dq = 0.0, d2q = 0.0;
  double eta = 0.0;  // lateral position of the wheel point (local: outward from the track centre)
};

}  // namespace

WheelsetGeometry::WheelsetGeometry(const WheelsetGeometrySetup& setup) : setup_(setup) {
  const WheelsetGeometrySetup& S = setup_;
  if (!(S.search_step_m > 0.0 && S.search_step_m <= 1e-3))
    throw std::invalid_argument("search step must be in (0, 1] mm");
  if (S.table.roll_points < 2)
    throw std::invalid_argument("the table needs at least 2 roll points");
  if (!(S.table.lateral_shift_step_m > 0.0) ||
      !(S.table.lateral_shift_max_m >= S.table.lateral_shift_step_m))
    throw std::invalid_argument("table lateral shift range must hold at least one step");
  if (!(S.table.roll_max_rad > 0.0)) throw std::invalid_argument("table roll range must be > 0");
  if (!(S.elastic.table_normal_load_N > 0.0))
    throw std::invalid_argument("table normal load must be > 0");
  const VirtualPenetrationOptions& vo = S.elastic.options;
  if (!(vo.reduction_factor > 0.0 && vo.reduction_factor <= 1.0))
    throw std::invalid_argument("virtual penetration factor must be in (0, 1]");
  if (!(vo.youngs_modulus_Pa > 0.0) || !(vo.poisson_ratio >= 0.0 && vo.poisson_ratio < 0.5))
    throw std::invalid_argument("elastic contact needs E > 0 and 0 <= nu < 0.5");

  for (std::uint32_t side = 0; side < 2; ++side) {
    Side& s = sides_[side];
    s.sign = side == 0 ? 1.0 : -1.0;
    const Profile& wheel_full = S.wheels[side];
    const Profile& rail_full = S.rails[side];
    if (wheel_full.kind() != ProfileKind::Wheel || rail_full.kind() != ProfileKind::Rail)
      throw std::invalid_argument("wheel and rail profiles are swapped");
    if (!(wheel_full.yMin() < 0.0 && wheel_full.yMax() > 0.0))
      throw std::invalid_argument("wheel profile '" + wheel_full.name() +
                                  "' must contain its origin (the taping line, y = 0)");
    s.wheel = wheel_full.calcCropped(S.max_surface_slope, 0.0);
    s.wheel_origin_z = s.wheel.calcZ(0.0);
    s.b_wheel = 0.5 * S.flange_back_spacing_m + S.flange_back_to_taping_line_m[side];

    // Highest point of the laid rail: smallest depth, refined on the spline.
    const std::vector<double>& ry = rail_full.y();
    const std::vector<double>& rz = rail_full.z();
    const std::size_t kt =
        static_cast<std::size_t>(std::min_element(rz.begin(), rz.end()) - rz.begin());
    double a = ry[kt > 0 ? kt - 1 : 0], b = ry[std::min(kt + 1, ry.size() - 1)];
    for (int it = 0; it < 200 && b - a > 1e-12; ++it) {
      const double m = 0.5 * (a + b);
      if (rail_full.calcPoint(m).slope > 0.0)
        b = m;
      else
        a = m;
    }
    const double y_top = 0.5 * (a + b);
    s.rail_top_depth = rail_full.calcZ(y_top);
    // Gauge point: the gauge-side (−y_P) point `gauge_depth` below the top.
    const double target = s.rail_top_depth + S.gauge_depth_m;
    std::size_t kg = kt;
    while (kg > 0 && rz[kg] < target) --kg;
    if (rz[kg] < target)
      throw std::invalid_argument(
          "rail profile '" + rail_full.name() + "' does not reach " +
          std::to_string(S.gauge_depth_m * 1e3) +
          " mm below its top on the gauge side, so the gauge cannot be placed");
    a = ry[kg];
    b = ry[kg + 1];
    for (int it = 0; it < 200 && b - a > 1e-13; ++it) {
      const double m = 0.5 * (a + b);
      if (rail_full.calcZ(m) > target)
        a = m;
      else
        b = m;
    }
    const double y_gauge = 0.5 * (a + b);
    s.b_rail = 0.5 * S.gauge_m - y_gauge;
    s.rail = rail_full.calcCropped(S.max_surface_slope, y_top);

    const double u0 = s.wheel.yMin(), u1 = s.wheel.yMax();
    const std::size_t n = static_cast<std::size_t>(std::ceil((u1 - u0) / S.search_step_m)) + 1;
    s.u.resize(n);
    for (std::size_t k = 0; k < n; ++k)
      s.u[k] =
          k + 1 == n ? u1 : u0 + (u1 - u0) * static_cast<double>(k) / static_cast<double>(n - 1);
  }

  Search c0, c1;
  searchLocal(sides_[0], 0.0, 0.0, c0);
  searchLocal(sides_[1], 0.0, 0.0, c1);
  z_ref_ = 0.5 * (c0.q1 + c1.q1);
  const ContactPoint l = makeContact(sides_[0], c0), r = makeContact(sides_[1], c1);
  centred_radius_ = 0.5 * (l.contact.rolling_radius_m + r.contact.rolling_radius_m);
  contact_spacing_ = l.contact.y_rail_m - r.contact.y_rail_m;
  buildTable();
  // The dynamics rolls on the table's contact (elastic or rigid): the centred radius and
  // spacing it reports must be that contact's, or a centred wheelset would creep.
  WheelRailContact tl, tr;
  find(0, 0.0, 0.0, tl);
  find(1, 0.0, 0.0, tr);
  centred_radius_ = 0.5 * (tl.rolling_radius_m + tr.rolling_radius_m);
  contact_spacing_ = tl.y_rail_m - tr.y_rail_m;
}

namespace {

QPoint evalQ(const Profile& wheel, const Profile& rail, double b_wheel, double b_rail, double top,
             double origin_z, double r0, double y, double c, double s, double u) {
  const CurvePoint w = wheel.calcPoint(u);
  const double r = r0 + w.value - origin_z;
  const double bu = b_wheel + u;
  QPoint p;
  p.eta = y + bu * c + r * s;
  const CurvePoint h = rail.calcPoint(p.eta - b_rail);
  const double H = top - h.value, H1 = -h.slope, H2 = -h.second;
  const double deta = c + w.slope * s;
  p.q = H - bu * s + r * c;
  p.dq = H1 * deta - s + w.slope * c;
  p.d2q = H2 * deta * deta + H1 * w.second * s + w.second * c;
  return p;
}

}  // namespace

void WheelsetGeometry::searchLocal(const Side& s, double y, double phi, Search& out) const {
  const double c = std::cos(phi), sn = std::sin(phi);
  const double r0 = setup_.nominal_radius_m;
  const std::size_t n = s.u.size();
  out.y_loc = y;
  out.phi_loc = phi;
  out.q.resize(n);
  std::size_t hw = 0, hr = 0;
  const CubicSpline& ws = s.wheel.spline();
  const CubicSpline& rs = s.rail.spline();
  std::size_t k1 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double u = s.u[k];
    const double r = r0 + ws.calcPoint(u, hw).value - s.wheel_origin_z;
    const double bu = s.b_wheel + u;
    const double eta = y + bu * c + r * sn;
    const double H = s.rail_top_depth - rs.calcPoint(eta - s.b_rail, hr).value;
    out.q[k] = H - bu * sn + r * c;
    if (out.q[k] > out.q[k1]) k1 = k;
  }
  const std::vector<double>& q = out.q;
  auto isMax = [&](std::size_t k) {
    return (k == 0 || q[k] >= q[k - 1]) && (k + 1 == n || q[k] > q[k + 1]);
  };
  // The highest other maximum separated from k1 by a valley deeper than kProminence.
  std::size_t k2 = kNone;
  double run = q[k1];
  for (std::size_t k = k1; k-- > 0;) {
    if (isMax(k) && run < q[k] - kProminence && (k2 == kNone || q[k] > q[k2])) k2 = k;
    run = std::min(run, q[k]);
  }
  run = q[k1];
  for (std::size_t k = k1 + 1; k < n; ++k) {
    if (isMax(k) && run < q[k] - kProminence && (k2 == kNone || q[k] > q[k2])) k2 = k;
    run = std::min(run, q[k]);
  }

  // Safeguarded Newton on dq/du = 0 within the sample bracket of a maximum.
  auto refine = [&](std::size_t k, double& u_out, double& q_out) {
    double lo = s.u[k > 0 ? k - 1 : 0], hi = s.u[std::min(k + 1, n - 1)];
    double u = s.u[k];
    QPoint p = evalQ(s.wheel, s.rail, s.b_wheel, s.b_rail, s.rail_top_depth, s.wheel_origin_z, r0,
                     y, c, sn, u);
    const QPoint plo = evalQ(s.wheel, s.rail, s.b_wheel, s.b_rail, s.rail_top_depth,
                             s.wheel_origin_z, r0, y, c, sn, lo);
    const QPoint phi_ = evalQ(s.wheel, s.rail, s.b_wheel, s.b_rail, s.rail_top_depth,
                              s.wheel_origin_z, r0, y, c, sn, hi);
    if (!(plo.dq > 0.0 && phi_.dq < 0.0)) {
      // A maximum at the end of the wheel profile: no stationary point to refine.
      u_out = u;
      q_out = std::max({p.q, plo.q, phi_.q});
      if (q_out == plo.q) u_out = lo;
      if (q_out == phi_.q) u_out = hi;
      return;
    }
    for (int it = 0; it < 60; ++it) {
      if (p.dq > 0.0)
        lo = u;
      else
        hi = u;
      double next = p.d2q < 0.0 ? u - p.dq / p.d2q : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - u) < 1e-13;
      u = next;
      p = evalQ(s.wheel, s.rail, s.b_wheel, s.b_rail, s.rail_top_depth, s.wheel_origin_z, r0, y, c,
                sn, u);
      if (done || p.dq == 0.0) break;
    }
    u_out = u;
    q_out = p.q;
  };
  out.k1 = k1;
  out.k2 = k2;
  refine(k1, out.u1, out.q1);
  out.q2 = -kInf;
  if (k2 != kNone) {
    refine(k2, out.u2, out.q2);
    if (out.q2 > out.q1) {
      std::swap(out.u1, out.u2);
      std::swap(out.q1, out.q2);
      std::swap(out.k1, out.k2);
    }
  }
}

ContactPoint WheelsetGeometry::makeContact(const Side& s, const Search& r) const {
  const double c = std::cos(r.phi_loc), sn = std::sin(r.phi_loc);
  const double r0 = setup_.nominal_radius_m;
  const double u = r.u1;
  const CurvePoint w = s.wheel.calcPoint(u);
  const double radius = r0 + w.value - s.wheel_origin_z;
  const double bu = s.b_wheel + u;
  const double eta = r.y_loc + bu * c + radius * sn;
  const CurvePoint h = s.rail.calcPoint(eta - s.b_rail);
  const double H1 = -h.slope;
  ContactPoint cp;
  WheelRailContact& k = cp.contact;
  k.z_touch_m = r.q1 - z_ref_;
  k.y_wheel_m = s.sign * bu;
  k.rolling_radius_m = radius;
  // The wheel's own slope gives γ in W; at the tangency it equals atan(H') − φ.
  k.contact_angle_rad = std::atan(-w.slope);
  k.wheel_transverse_curvature_1_per_m = s.wheel.calcCurvature(u);
  k.rail_transverse_curvature_1_per_m = s.rail.calcCurvature(eta - s.b_rail);
  k.y_rail_m = s.sign * eta;
  k.second_gap_m = std::isfinite(r.q2) ? r.q1 - r.q2 : kInf;
  k.two_point = k.second_gap_m <= setup_.two_point_tolerance_m;
  // Envelope theorem: the total derivative equals the partial one at the maximiser.
  cp.dz_touch_dy = s.sign * H1;
  cp.dz_touch_droll = s.sign * (H1 * (-bu * sn + radius * c) - bu * c - radius * sn);
  cp.y_wheel_profile_m = u;
  cp.y_rail_profile_m = eta - s.b_rail;
  return cp;
}

ContactPoint WheelsetGeometry::calcContact(std::uint32_t side, double y, double roll) const {
  if (side > 1) throw std::invalid_argument("side must be 0 (left) or 1 (right)");
  const Side& s = sides_[side];
  Search r;
  searchLocal(s, s.sign * y, s.sign * roll, r);
  return makeContact(s, r);
}

namespace {

/** The gap profile of an elastic contact spans the samples whose vertical gap is below
this, and grows (×4) until the virtual penetration lies below it: then every part of the
profiles that the virtual penetration reaches is inside. Only a matter of cost. **/
constexpr double kWindowGap = 3e-4;

}  // namespace

void WheelsetGeometry::makeElasticContact(const Side& s, const Search& r, double force,
                                          double guess, ElasticContact& out) const {
  out.rigid = makeContact(s, r);
  const std::size_t n = s.u.size();
  const double c = std::cos(r.phi_loc), sn = std::sin(r.phi_loc);
  const double r0 = setup_.nominal_radius_m;
  // The sample nearest the refined contact point is replaced by it, so that the
  // reference point (g = 0) is a sample and the spacing stays within 1.5 steps.
  std::size_t kr = r.k1;
  for (std::size_t k : {r.k1 > 0 ? r.k1 - 1 : r.k1, std::min(r.k1 + 1, n - 1)})
    if (std::abs(s.u[k] - r.u1) < std::abs(s.u[kr] - r.u1)) kr = k;

  const double eta_ref = out.rigid.y_rail_profile_m + s.b_rail;
  const CurvePoint h_ref = s.rail.calcPoint(out.rigid.y_rail_profile_m);
  const double H_ref = s.rail_top_depth - h_ref.value;
  // Contact plane: the rail tangent at the rigid point (the wheel's is the same there).
  const double gamma_t = std::atan(-h_ref.slope);
  const double ct = std::cos(gamma_t), st = std::sin(gamma_t);

  GapSamples smp;
  ContactGapProfile& gap = out.gap;
  std::size_t first_sample = 0;
  for (double cap = kWindowGap;; cap *= 4.0) {
    std::size_t a = kr, b = kr;
    for (std::size_t k = 0; k < n; ++k)
      if (r.q1 - r.q[k] < cap) {
        a = std::min(a, k);
        b = std::max(b, k);
      }
    if (a > 0) --a;
    if (b + 1 < n) ++b;
    gap = ContactGapProfile{};
    smp = GapSamples{};
    std::size_t hw = 0, hr = 0;
    const CubicSpline& ws = s.wheel.spline();
    const CubicSpline& rs = s.rail.spline();
    for (std::size_t k = a; k <= b; ++k) {
      const double u = k == kr ? r.u1 : s.u[k];
      const CurvePoint w = ws.calcPoint(u, hw);
      const double radius = r0 + w.value - s.wheel_origin_z;
      const double bu = s.b_wheel + u;
      const double eta = r.y_loc + bu * c + radius * sn;
      const CurvePoint h = rs.calcPoint(eta - s.b_rail, hr);
      const double H = s.rail_top_depth - h.value;
      const double q = H - bu * sn + radius * c;
      gap.s_m.push_back((eta - eta_ref) * ct + (H - H_ref) * st);
      // Vertical gap q1 − q, seen along the contact normal.
      gap.gap_m.push_back(k == kr ? 0.0 : std::max(0.0, r.q1 - q) * ct);
      gap.radius_x_m.push_back(radius / ct);
      smp.u.push_back(u);
      smp.eta.push_back(eta);
      smp.radius.push_back(radius);
      smp.angle.push_back(std::atan(-w.slope));
      smp.k_wheel.push_back(-w.second / std::pow(1.0 + w.slope * w.slope, 1.5));
      smp.k_rail.push_back(h.second / std::pow(1.0 + h.slope * h.slope, 1.5));
    }
    gap.reference = kr - a;
    // Keep the part where s increases (it folds back only where the profiles turn
    // steeper than 90° to the contact plane, far from any contact).
    std::size_t lo = gap.reference, hi = gap.reference;
    while (lo > 0 && gap.s_m[lo - 1] < gap.s_m[lo]) --lo;
    while (hi + 1 < gap.s_m.size() && gap.s_m[hi + 1] > gap.s_m[hi]) ++hi;
    auto cut = [&](std::vector<double>& v) {
      v = std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(lo),
                              v.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
    };
    for (std::vector<double>* v : {&gap.s_m, &gap.gap_m, &gap.radius_x_m, &smp.u, &smp.eta,
                                   &smp.radius, &smp.angle, &smp.k_wheel, &smp.k_rail})
      cut(*v);
    gap.reference -= lo;
    first_sample = a + lo;
    if (gap.s_m.size() < 2) {
      // A contact at the very end of the profile with nothing beside it: a point.
      gap.s_m.push_back(gap.s_m.back() + setup_.search_step_m);
      gap.gap_m.push_back(cap);
      gap.radius_x_m.push_back(gap.radius_x_m.back());
      for (std::vector<double>* v :
           {&smp.u, &smp.eta, &smp.radius, &smp.angle, &smp.k_wheel, &smp.k_rail})
        v->push_back(v->back());
    }
    out.solution = solveVirtualPenetrationForForce(gap, force, setup_.elastic.options, guess);
    const bool whole = first_sample == 0 && first_sample + gap.s_m.size() == n;
    if (out.solution.virtual_penetration_m < cap * ct || whole || cap > 1.0) break;
  }

  const VirtualPenetrationSolution& sol = out.solution;
  auto pressureMean = [&](const std::vector<double>& v) {
    return calcContactMean(gap, sol, v, true);
  };
  auto penetrationMean = [&](const std::vector<double>& v) {
    return calcContactMean(gap, sol, v, false);
  };
  const double u = pressureMean(smp.u);
  const double eta = pressureMean(smp.eta);
  WheelRailContact& k = out.contact;
  k = out.rigid.contact;
  k.y_wheel_m = s.sign * (s.b_wheel + u);
  k.y_rail_m = s.sign * eta;
  k.rolling_radius_m = pressureMean(smp.radius);
  // The direction of the resultant normal force (patches can differ much in angle).
  std::vector<double> sin_angle(smp.angle.size()), cos_angle(smp.angle.size());
  for (std::size_t i = 0; i < smp.angle.size(); ++i) {
    sin_angle[i] = std::sin(smp.angle[i]);
    cos_angle[i] = std::cos(smp.angle[i]);
  }
  k.contact_angle_rad = std::atan2(pressureMean(sin_angle), pressureMean(cos_angle));
  k.wheel_transverse_curvature_1_per_m = penetrationMean(smp.k_wheel);
  k.rail_transverse_curvature_1_per_m = penetrationMean(smp.k_rail);
  // A rigid second candidate inside the patch of the rigid point is part of that patch,
  // not a second contact; in another patch it is one (and loaded).
  const VirtualPenetrationPatch& pm = sol.patches[sol.main_patch];
  if (r.k2 != kNone && r.k2 >= first_sample + pm.first && r.k2 <= first_sample + pm.last)
    k.second_gap_m = kInf;
  k.two_point = k.second_gap_m <= setup_.two_point_tolerance_m;
  out.y_wheel_profile_m = u;
  out.y_rail_profile_m = eta - s.b_rail;
  auto railAt = [&](double sq) {
    const std::vector<double>& sv = gap.s_m;
    const std::size_t i = static_cast<std::size_t>(
        std::clamp<std::ptrdiff_t>(std::upper_bound(sv.begin(), sv.end(), sq) - sv.begin() - 1, 0,
                                   static_cast<std::ptrdiff_t>(sv.size()) - 2));
    const double t = (sq - sv[i]) / (sv[i + 1] - sv[i]);
    return smp.eta[i] + (smp.eta[i + 1] - smp.eta[i]) * t - s.b_rail;
  };
  out.rail_patch_min_m = railAt(sol.patches.front().s_min_m);
  out.rail_patch_max_m = railAt(sol.patches.back().s_max_m);
}

ElasticContact WheelsetGeometry::calcElasticContact(std::uint32_t side, double y, double roll,
                                                    double force, double guess) const {
  if (side > 1) throw std::invalid_argument("side must be 0 (left) or 1 (right)");
  const Side& s = sides_[side];
  Search r;
  searchLocal(s, s.sign * y, s.sign * roll, r);
  ElasticContact out;
  makeElasticContact(s, r, force, guess, out);
  return out;
}

KinematicState WheelsetGeometry::calcKinematicState(double y) const {
  // F(φ) = z_left − z_right falls monotonically with φ (positive roll lifts the left
  // wheel); Newton with the exact slopes, kept inside a bisection bracket because F
  // has kinks where a contact jumps.
  double lo = -0.1, hi = 0.1, phi = 0.0;
  KinematicState st;
  st.lateral_shift_m = y;
  for (int it = 0; it < 100; ++it) {
    st.contacts[0] = calcContact(0, y, phi);
    st.contacts[1] = calcContact(1, y, phi);
    const double F = st.contacts[0].contact.z_touch_m - st.contacts[1].contact.z_touch_m;
    const double dF = st.contacts[0].dz_touch_droll - st.contacts[1].dz_touch_droll;
    if (F > 0.0)
      lo = phi;
    else
      hi = phi;
    if (std::abs(F) < 1e-13) break;
    double next = dF < 0.0 ? phi - F / dF : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - phi) < 1e-15) break;
    phi = next;
  }
  st.roll_rad = phi;
  st.z_axle_m = 0.5 * (st.contacts[0].contact.z_touch_m + st.contacts[1].contact.z_touch_m);
  return st;
}

void WheelsetGeometry::buildTable() {
  const TableSpec& T = setup_.table;
  // The sheared rows must still cover every |y| ≤ lateral_shift_max at every roll.
  const double reach = T.lateral_shift_max_m + setup_.nominal_radius_m * std::sin(T.roll_max_rad);
  const std::size_t half =
      static_cast<std::size_t>(std::ceil(reach / T.lateral_shift_step_m - 1e-9));
  ny_ = 2 * half + 1;
  dy_ = T.lateral_shift_step_m;
  y0_ = -dy_ * static_cast<double>(half);
  nphi_ = T.roll_points;
  phi0_ = -T.roll_max_rad;
  dphi_ = 2.0 * T.roll_max_rad / static_cast<double>(nphi_ - 1);

  const bool elastic = setup_.elastic.table_contact_point == TableContactPoint::VirtualPenetration;
  // The two rails' tables share nothing: the right one is built on a second thread where
  // the machine has one (the same nodes in the same order either way, so the same bits).
  auto buildSide = [&](std::uint32_t side) {
    const Side& s = sides_[side];
    std::vector<Node>& nodes = table_[side];
    nodes.assign(ny_ * nphi_, Node{});
    std::vector<Search> prev(ny_), cur(ny_);
    // Lateral extent (rail profile frame) of each node's main patch, elastic table only.
    std::vector<std::array<double, 2>> patch_prev(ny_), patch_cur(ny_);
    ElasticContact ec;
    double guess = 0.0;
    for (std::size_t j = 0; j < nphi_; ++j) {
      const double phi = phi0_ + dphi_ * static_cast<double>(j);
      // Rows are sheared by the lateral travel of the wheel rim under roll, r0 sin φ,
      // so that a row's node sees the wheel at the same place on its rail as the node
      // of the unrolled row: what remains between rows is the profile rotation.
      const double shear = setup_.nominal_radius_m * std::sin(phi);
      for (std::size_t i = 0; i < ny_; ++i) {
        const double y = y0_ + dy_ * static_cast<double>(i) - shear;
        Search& r = cur[i];
        searchLocal(s, s.sign * y, s.sign * phi, r);
        ContactPoint cp;
        WheelRailContact point;
        if (elastic) {
          makeElasticContact(s, r, setup_.elastic.table_normal_load_N, guess, ec);
          guess = ec.solution.approach_m;
          cp = ec.rigid;
          point = ec.contact;
          patch_cur[i] = {ec.rail_patch_min_m, ec.rail_patch_max_m};
        } else {
          cp = makeContact(s, r);
          point = cp.contact;
        }
        Node& nd = nodes[j * ny_ + i];
        nd.z = cp.contact.z_touch_m;
        nd.zy = cp.dz_touch_dy;
        nd.zphi = cp.dz_touch_droll - cp.dz_touch_dy * setup_.nominal_radius_m * std::cos(phi);
        nd.f[kYWheel] = point.y_wheel_m;
        nd.f[kYRail] = point.y_rail_m;
        nd.f[kRadius] = point.rolling_radius_m;
        nd.f[kAngle] = point.contact_angle_rad;
        nd.f[kCurvWheel] = point.wheel_transverse_curvature_1_per_m;
        nd.f[kCurvRail] = point.rail_transverse_curvature_1_per_m;
        nd.f[kSecondGap] = point.second_gap_m;
        auto same = [](const Search& a, const Search& b) {
          return std::abs(a.u1 - b.u1) <= kSweep && climb(b.q, a.k1) == b.k1 &&
                 climb(a.q, b.k1) == a.k1;
        };
        // Two elastic contact points belong to one patch when the patches overlap.
        auto overlap = [](const std::array<double, 2>& a, const std::array<double, 2>& b) {
          return a[0] <= b[1] && b[0] <= a[1];
        };
        if (i > 0) {
          Node& left = nodes[j * ny_ + i - 1];
          left.cont_y = same(cur[i - 1], r) ? 1 : 0;
          left.cont_f_y = elastic ? (overlap(patch_cur[i - 1], patch_cur[i]) ? 1 : 0) : left.cont_y;
        }
        if (j > 0) {
          Node& below = nodes[(j - 1) * ny_ + i];
          below.cont_phi = same(prev[i], r) ? 1 : 0;
          below.cont_f_phi =
              elastic ? (overlap(patch_prev[i], patch_cur[i]) ? 1 : 0) : below.cont_phi;
        }
      }
      std::swap(prev, cur);
      std::swap(patch_prev, patch_cur);
      if (elastic) guess = 0.0;
    }
  };
  if (std::thread::hardware_concurrency() < 2) {
    buildSide(0);
    buildSide(1);
    return;
  }
  std::exception_ptr right_failed;
  std::thread right([&] {
    try {
      buildSide(1);
    } catch (...) {
      right_failed = std::current_exception();
    }
  });
  try {
    buildSide(0);
  } catch (...) {
    right.join();
    throw;
  }
  right.join();
  if (right_failed) std::rethrow_exception(right_failed);
}

WheelsetGeometry::RowValue WheelsetGeometry::evalRow(const std::vector<Node>& nodes, std::size_t j,
                                                     std::size_t i, double t) const {
  const Node* row = nodes.data() + j * ny_;
  const double h = dy_;
  // Cell (k, k+1) evaluated at local position t (t outside [0, 1] extrapolates the
  // cell's own polynomials by at most one cell).
  auto cell = [&](std::size_t k, double tt) {
    const Node& A = row[k];
    const Node& B = row[k + 1];
    const double t2 = tt * tt, t3 = t2 * tt;
    RowValue v;
    v.z = (2 * t3 - 3 * t2 + 1) * A.z + (t3 - 2 * t2 + tt) * h * A.zy + (-2 * t3 + 3 * t2) * B.z +
          (t3 - t2) * h * B.zy;
    v.zy = (6 * t2 - 6 * tt) * (A.z - B.z) / h + (3 * t2 - 4 * tt + 1) * A.zy +
           (3 * t2 - 2 * tt) * B.zy;
    v.zphi = lerp(A.zphi, B.zphi, tt);
    for (std::size_t f = 0; f < kSecondGap; ++f) v.f[f] = lerp(A.f[f], B.f[f], tt);
    v.f[kSecondGap] = lerpGap(A.f[kSecondGap], B.f[kSecondGap], tt);
    return v;
  };
  auto taylor = [&](std::size_t k, double dy) {
    const Node& A = row[k];
    RowValue v;
    v.z = A.z + A.zy * dy;
    v.zy = A.zy;
    v.zphi = A.zphi;
    v.f = A.f;
    return v;
  };
  if (row[i].cont_y) {
    RowValue v = cell(i, t);
    v.based = i;
    return v;
  }
  RowValue L = (i >= 1 && row[i - 1].cont_y) ? cell(i - 1, t + 1.0) : taylor(i, t * h);
  RowValue R =
      (i + 2 < ny_ && row[i + 1].cont_y) ? cell(i + 1, t - 1.0) : taylor(i + 1, (t - 1.0) * h);
  L.based = i;
  R.based = i + 1;
  const double gap = std::abs(L.z - R.z);
  RowValue& w = L.z >= R.z ? L : R;
  w.f[kSecondGap] = std::min(w.f[kSecondGap], gap);
  // z_touch has its kink here, but both nodes' contacts lie in one elastic patch: the
  // contact point moves on smoothly.
  if (row[i].cont_f_y)
    for (std::size_t f = 0; f < kSecondGap; ++f) w.f[f] = lerp(row[i].f[f], row[i + 1].f[f], t);
  return w;
}

void WheelsetGeometry::find(std::uint32_t side, double y, double phi, WheelRailContact& out) const {
  const std::vector<Node>& nodes = table_[side & 1u];
  const double ty = (y + setup_.nominal_radius_m * std::sin(phi) - y0_) / dy_;
  const std::size_t i =
      static_cast<std::size_t>(std::clamp(std::floor(ty), 0.0, static_cast<double>(ny_ - 2)));
  const double t = ty - static_cast<double>(i);
  const double tc = std::clamp(t, 0.0, 1.0);
  const double tp = (phi - phi0_) / dphi_;
  const std::size_t j =
      static_cast<std::size_t>(std::clamp(std::floor(tp), 0.0, static_cast<double>(nphi_ - 2)));
  const double s = tp - static_cast<double>(j);
  const double sc = std::clamp(s, 0.0, 1.0);

  const RowValue a = evalRow(nodes, j, i, tc);
  const RowValue b = evalRow(nodes, j + 1, i, tc);

  // Are values of rows jr and jr+1, based on nodes ba and bb (i or i+1), on one
  // branch? Corners 0 (i,jr), 1 (i+1,jr), 2 (i,jr+1), 3 (i+1,jr+1), joined by the
  // continuous edges of the cell.
  // With `patch`, the same question for the contact patches (the f fields).
  auto linked = [&](std::size_t jr, std::size_t ba, std::size_t bb, bool patch = false) {
    const Node& n00 = nodes[jr * ny_ + i];
    const Node& n10 = nodes[jr * ny_ + i + 1];
    const Node& n01 = nodes[(jr + 1) * ny_ + i];
    int label[4] = {0, 1, 2, 3};
    auto join = [&](int p, int q) {
      const int lp = label[p], lq = label[q];
      if (lp == lq) return;
      for (int& l : label)
        if (l == lq) l = lp;
    };
    if (patch ? n00.cont_f_y : n00.cont_y) join(0, 1);
    if (patch ? n01.cont_f_y : n01.cont_y) join(2, 3);
    if (patch ? n00.cont_f_phi : n00.cont_phi) join(0, 2);
    if (patch ? n10.cont_f_phi : n10.cont_phi) join(1, 3);
    return label[ba == i ? 0 : 1] == label[bb == i ? 2 : 3];
  };
  // Cubic Hermite between row values p (at s = 0) and q (at s = 1), s may lie outside.
  auto hermite = [&](const RowValue& p, const RowValue& q, double ss) {
    const double s2 = ss * ss, s3 = s2 * ss, h = dphi_;
    RowValue v;
    v.z = (2 * s3 - 3 * s2 + 1) * p.z + (s3 - 2 * s2 + ss) * h * p.zphi + (-2 * s3 + 3 * s2) * q.z +
          (s3 - s2) * h * q.zphi;
    v.zphi = (6 * s2 - 6 * ss) * (p.z - q.z) / h + (3 * s2 - 4 * ss + 1) * p.zphi +
             (3 * s2 - 2 * ss) * q.zphi;
    v.zy = lerp(p.zy, q.zy, ss);
    for (std::size_t f = 0; f < kSecondGap; ++f) v.f[f] = lerp(p.f[f], q.f[f], ss);
    v.f[kSecondGap] = lerpGap(p.f[kSecondGap], q.f[kSecondGap], ss);
    return v;
  };
  auto taylor = [&](RowValue p, double dphi) {
    p.z += p.zphi * dphi;
    return p;
  };

  RowValue v;
  double gap_limit = kInf;
  if (linked(j, a.based, b.based)) {
    v = hermite(a, b, sc);
  } else {
    // A jump between the rows: extend each row's branch in roll from its own side.
    RowValue A = taylor(a, sc * dphi_), B = taylor(b, (sc - 1.0) * dphi_);
    if (j >= 1) {
      const RowValue c = evalRow(nodes, j - 1, i, tc);
      if (linked(j - 1, c.based, a.based)) A = hermite(c, a, sc + 1.0);
    }
    if (j + 2 < nphi_) {
      const RowValue d = evalRow(nodes, j + 2, i, tc);
      if (linked(j + 1, b.based, d.based)) B = hermite(b, d, sc - 1.0);
    }
    v = A.z >= B.z ? A : B;
    gap_limit = std::abs(A.z - B.z);
    if (linked(j, a.based, b.based, true))
      for (std::size_t f = 0; f < kSecondGap; ++f) v.f[f] = lerp(a.f[f], b.f[f], sc);
  }
  const double z = v.z + v.zy * (t - tc) * dy_ + v.zphi * (s - sc) * dphi_;
  out.z_touch_m = z;
  out.y_wheel_m = v.f[kYWheel];
  out.rolling_radius_m = v.f[kRadius];
  out.contact_angle_rad = v.f[kAngle];
  out.wheel_transverse_curvature_1_per_m = v.f[kCurvWheel];
  out.rail_transverse_curvature_1_per_m = v.f[kCurvRail];
  out.y_rail_m = v.f[kYRail];
  out.second_gap_m = std::min(v.f[kSecondGap], gap_limit);
  out.two_point = out.second_gap_m <= setup_.two_point_tolerance_m;
}

}  // namespace polywear::geometry
