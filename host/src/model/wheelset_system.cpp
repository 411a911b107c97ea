#include "model/wheelset_system.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/text.h"
#include "model/watchdog.h"

namespace polywear::model {

using namespace SimTK;

namespace {

/** F/M frame of the wheelset Bushing: its x, y, z axes are ground z, x, y, so that the
body-fixed x-y-z rotation sequence reads yaw, roll, spin. **/
Rotation bushingFrame() {
  Mat33 m(0, 1, 0,   // row x of ground: F's y axis is ground x
          0, 0, 1,   // row y of ground: F's z axis is ground y
          1, 0, 0);  // row z of ground: F's x axis is ground z
  return Rotation(m, true);
}

/** Slider frame whose x axis is ground z. **/
Rotation verticalSliderFrame() {
  return Rotation(-Pi / 2, YAxis);
}

/** Planar frame: x = ground y (lateral), y = ground z (vertical), z = ground x (roll axis). **/
Rotation planarFrame() {
  Mat33 m(0, 0, 1,  //
          1, 0, 0,  //
          0, 1, 0);
  return Rotation(m, true);
}

bool sameY(const std::vector<double>& a, const double* b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return false;
  return true;
}

std::string where(double t, double x) {
  std::ostringstream os;
  os << "at t = " << formatNumber(t) << " s, track position " << formatNumber(x) << " m";
  return os.str();
}

}  // namespace

/** Shared state of the force elements (owned by WheelsetSystem, outlives the system's
use of it because the system is destroyed first). **/
struct WheelsetSystem::Impl {
  const VehicleModel* model = nullptr;
  const RunSettings* run = nullptr;
  MobilizedBody::Bushing wheelset;
  MobilizedBody sleeper;
  bool sleeper_planar = false;
  MobilizedBody::Slider rails[2];
  ContactHandle contact[2];
  std::shared_ptr<const TrackInputs> inputs = std::make_shared<TrackInputs>();
  PeriodicGrid oor[2];
  double traction_torque_Nm = 0.0;
  double suspension_ref_z = 0.0;  ///< spring rest positions (preload carried there)
  double suspension_ref_x = 0.0;
  double rail_half_spacing = 0.75;
  mutable std::string failure;
  mutable long long evaluations = 0;
  /** Last contact solved per wheel, keyed by the state it was solved for: the step
  record reuses the force evaluation the integrator made at the step's end. **/
  struct Cached {
    double time = -1.0;
    std::vector<double> y;
    ContactRecord record;
  };
  mutable Cached cache[2];
  mutable long long cache_hits = 0;

  /** Positions of the coordinates in the state's q and u (fixed after realizeModel), and
  the length of q and of y = [q, u] (the system has no auxiliary states). **/
  int wq = 0, wu = 0, sq = 0, su = 0, rq[2] = {0, 0}, ru[2] = {0, 0};
  int nq = 0, ny = 0;
  MobilizedBodyIndex wheelset_ix, sleeper_ix, rail_ix[2];
  /** y of the last State handed in, copied once so that the caches compare plain arrays. **/
  mutable std::vector<double> y_of_state;
  const double* yOf(const State& s) const {
    const Vector& y = s.getY();
    y_of_state.resize(static_cast<std::size_t>(y.size()));
    for (int i = 0; i < y.size(); ++i) y_of_state[static_cast<std::size_t>(i)] = y[i];
    return y_of_state.data();
  }

  /** Body kinematics of one state, straight from q and u: the force elements all need
  it, and reading it once avoids the many handle look-ups of the MobilizedBody API. **/
  struct Kinematics {
    double time = -1.0;
    std::vector<double> y;
    double yaw = 0, roll = 0, spin = 0;
    Rotation R_GW;
    Vec3 p_O, v_O, w_W;
    double z_s = 0, y_s = 0, roll_s = 0, vz_s = 0, vy_s = 0, wroll_s = 0;
    Vec3 p_S, v_S, w_S;
    double q_pad[2] = {0, 0}, u_pad[2] = {0, 0};
  };
  mutable Kinematics kin_cache;
  /** Kinematics at time t of y = [q, u] (Simbody's layout of the state's Y). **/
  const Kinematics& kinematics(double t, const double* y) const;
  const Kinematics& kinematics(const State& s) const { return kinematics(s.getTime(), yOf(s)); }

  void fail(const std::string& message) const {
    if (failure.empty()) failure = message;
  }

  /** Where the suspension frame's attachment of axle end σ is, and how fast it moves:
  on the running line, or following the track's mean line (the average of the two rails'
  irregularity, laterally and vertically, with the cross level as roll). **/
  void frameAttachment(double t, double sigma, Vec3& position, Vec3& velocity) const;

  /** Solves contact `side` at time t in y = [q, u]. **/
  void compute(double t, const double* y, std::uint32_t side, ContactRecord& rec) const;
  void compute(const State& s, std::uint32_t side, ContactRecord& rec) const {
    compute(s.getTime(), yOf(s), side, rec);
  }

  /** compute(), unless the same state was solved last (a step's record and the next
  step's first stage see the same state). **/
  const ContactRecord& cachedCompute(double t, const double* y, std::uint32_t side) const {
    Cached& c = cache[side];
    if (c.time == t && c.y.size() == static_cast<std::size_t>(ny) && sameY(c.y, y)) {
      ++cache_hits;
      return c.record;
    }
    compute(t, y, side, c.record);
    c.time = t;
    c.y.assign(y, y + ny);
    return c.record;
  }
  const ContactRecord& cachedCompute(const State& s, std::uint32_t side) const {
    return cachedCompute(s.getTime(), yOf(s), side);
  }

  /** The forces of the model's elements, each as Simbody's force elements apply them:
  spatial forces (moment about the body origin, force; ground frame) on bodies and
  forces along mobilities. **/
  SpatialVec contactOnWheelset(const ContactRecord& rec, const Kinematics& k) const {
    return SpatialVec(cross(rec.point_G - k.p_O, rec.force_G) + rec.moment_G, rec.force_G);
  }
  /** The rail's (or, without pads, the sleeper's) reaction to contact `side`, about that
  body's origin. **/
  SpatialVec contactOnTrack(const ContactRecord& rec, const Kinematics& k,
                            std::uint32_t side) const;
  SpatialVec suspensionOnWheelset(double t, const Kinematics& k) const;
  /** Ballast force (or moment) along each of the sleeper's mobilities, [roll, lateral,
  vertical] of a planar sleeper or [vertical] of a sliding one, and along each pad. **/
  void trackMobilityForces(double t, const Kinematics& k, double along[3], double pad[2]) const;

  /** The equations of motion in closed form (closedFormDynamics()): ẏ at time t. **/
  bool closed_form = false;
  void calcDerivatives(double t, const double* y, double* ydot) const;
};

const WheelsetSystem::Impl::Kinematics& WheelsetSystem::Impl::kinematics(double t,
                                                                         const double* y) const {
  Kinematics& k = kin_cache;
  if (k.time == t && k.y.size() == static_cast<std::size_t>(ny) && sameY(k.y, y)) return k;
  k.time = t;
  k.y.assign(y, y + ny);
  const double* q = y;
  const double* u = y + nq;
  // Bushing: q = [yaw, roll, spin, z, x, y]; u = their rates (Euler angle derivatives).
  k.yaw = q[wq + kYaw];
  k.roll = q[wq + kRoll];
  k.spin = q[wq + kSpin];
  const Rotation R_yaw(k.yaw, ZAxis);
  k.R_GW = R_yaw * Rotation(k.roll, XAxis);
  k.p_O = Vec3(q[wq + kLongitudinal], q[wq + kLateral], q[wq + kVertical]);
  k.v_O = Vec3(u[wu + kLongitudinal], u[wu + kLateral], u[wu + kVertical]);
  k.w_W = u[wu + kYaw] * Vec3(0, 0, 1) + u[wu + kRoll] * (R_yaw * Vec3(1, 0, 0)) +
          u[wu + kSpin] * (k.R_GW * Vec3(0, 1, 0));
  if (sleeper_planar) {  // q = [roll, lateral, vertical]
    k.roll_s = q[sq];
    k.y_s = q[sq + 1];
    k.z_s = q[sq + 2];
    k.wroll_s = u[su];
    k.vy_s = u[su + 1];
    k.vz_s = u[su + 2];
  } else {
    k.z_s = q[sq];
    k.vz_s = u[su];
  }
  k.p_S = Vec3(0, k.y_s, k.z_s);
  k.v_S = Vec3(0, k.vy_s, k.vz_s);
  k.w_S = Vec3(k.wroll_s, 0, 0);
  if (model->rail_pads.enabled)
    for (int side = 0; side < 2; ++side) {
      k.q_pad[side] = q[rq[side]];
      k.u_pad[side] = u[ru[side]];
    }
  return k;
}

void WheelsetSystem::Impl::frameAttachment(double t, double sigma, Vec3& pos, Vec3& vel) const {
  const SuspensionParams& p = model->suspension;
  pos = Vec3(suspension_ref_x, sigma * p.lateral_half_spacing_m, suspension_ref_z);
  vel = Vec3(0);
  if (!p.frame_follows_track) return;
  const double V = run->speed_m_s;
  const double x = run->track_start_m + V * t;
  double zl = 0, dzl = 0, zr = 0, dzr = 0, yl = 0, dyl = 0, ddyl = 0, yr = 0, dyr = 0, ddyr = 0;
  inputs->rail_vertical_m[0].evaluate(x, zl, dzl);
  inputs->rail_vertical_m[1].evaluate(x, zr, dzr);
  inputs->rail_lateral_m[0].evaluate(x, yl, dyl, ddyl);
  inputs->rail_lateral_m[1].evaluate(x, yr, dyr, ddyr);
  // Mean line: lateral and vertical offset, cross level (roll) and heading (yaw).
  const double l = p.lateral_half_spacing_m, half = rail_half_spacing;
  const double y = 0.5 * (yl + yr), z = 0.5 * (zl + zr), roll = (zl - zr) / (2.0 * half);
  const double dy = 0.5 * (dyl + dyr), dz = 0.5 * (dzl + dzr), droll = (dzl - dzr) / (2.0 * half);
  // Heading: the chord to the bogie's other wheelset a wheelbase behind (its yaw rate is
  // V times the difference of the slopes at the two wheelsets over the wheelbase), or
  // with no wheelbase the slope here (yaw rate V y″).
  double yaw = dy, yaw_rate = 0.5 * V * (ddyl + ddyr);
  const double w = p.frame_wheelbase_m;
  if (w > 0.0) {
    double yl_b = 0, dyl_b = 0, yr_b = 0, dyr_b = 0;
    inputs->rail_lateral_m[0].evaluate(x - w, yl_b, dyl_b);
    inputs->rail_lateral_m[1].evaluate(x - w, yr_b, dyr_b);
    yaw = (y - 0.5 * (yl_b + yr_b)) / w;
    yaw_rate = V * (dy - 0.5 * (dyl_b + dyr_b)) / w;
  }
  pos += Vec3(-sigma * l * yaw, y, z + sigma * l * roll);
  vel = Vec3(-sigma * l * yaw_rate, V * dy, V * (dz + sigma * l * droll));
}

void WheelsetSystem::Impl::compute(double t, const double* y, std::uint32_t side,
                                   ContactRecord& rec) const {
  const double sigma = side == 0 ? 1.0 : -1.0;
  const double V = run->speed_m_s;
  const Kinematics& k = kinematics(t, y);
  const double roll = k.roll, spin = k.spin;
  const Vec3& p_O = k.p_O;
  const Vec3& v_O = k.v_O;
  const Vec3& w_W = k.w_W;
  const Rotation& R_GW = k.R_GW;

  // The rail this wheel runs on: sleeper (and pad) motion plus the irregularity.
  const Vec3& p_S = k.p_S;
  const Vec3& v_S = k.v_S;
  const Vec3& w_S = k.w_S;
  const double x_track = run->track_start_m + V * t + p_O[0];
  double z_irr = 0, dz_irr = 0, ddz_irr = 0;
  inputs->rail_vertical_m[side].evaluate(x_track, z_irr, dz_irr, ddz_irr);
  const double y_irr = inputs->rail_lateral_m[side].value(x_track);
  const double roll_S = k.roll_s;
  double z_rail = k.z_s + sigma * rail_half_spacing * std::sin(roll_S) + z_irr;
  double vz_pad = 0.0;
  if (model->rail_pads.enabled) {
    z_rail += k.q_pad[side];
    vz_pad = k.u_pad[side];
  }
  const double y_rail = k.y_s + y_irr;

  rec.track_position_m = x_track;
  rec.rail_vertical_m = z_irr;
  rec.rail_slope = dz_irr;
  rec.rail_lateral_m = y_irr;
  rec.lateral_shift_m = p_O[1] - y_rail;
  model->geometry->find(side, rec.lateral_shift_m, roll - roll_S, rec.geometry);
  const geometry::WheelRailContact& g = rec.geometry;

  // The wheel's radius at material angle θ is R(θ) = r + ΔR(θ); the material point a
  // ground angle β ahead of the bottom has θ = spin + β (the spin turns the bottom
  // backwards).
  double dR = 0, dR1 = 0, dR2 = 0;
  oor[side].evaluate(spin, dR, dR1, dR2);
  rec.wheel_angle_rad = spin;
  rec.oor_m = dR;
  rec.oor_slope_m_per_rad = dR1;
  rec.rolling_radius_m = g.rolling_radius_m + dR;
  const double R = rec.rolling_radius_m;

  // Contact point and normal to first order in the longitudinal slopes. Near the bottom
  // the wheel's surface has slope β − R′/R along the track, so it touches the rail (slope
  // z′) at β = z′ + R′/R: the contact point lies R z′ + R′ ahead of the axle, and the
  // common normal is the rail's, tilted back by z′. The normal force then pushes the
  // wheelset back by N z′ on a rising rail and turns it by N R′ on a wheel whose radius
  // grows ahead — the generalised forces of the contact potential, whose penetration
  // depends on the track position through z(x) and on the spin angle through ΔR(θ).
  rec.contact_point_shift_m = R * dz_irr + dR1;
  const Vec3 r_OC = R_GW * Vec3(rec.contact_point_shift_m, g.y_wheel_m, -R);
  rec.point_G = p_O + r_OC;

  const double sg = std::sin(g.contact_angle_rad), cg = std::cos(g.contact_angle_rad);
  const UnitVec3 n(R_GW * Vec3(-dz_irr * cg, -sigma * sg, cg));
  const Vec3 axle = R_GW * Vec3(0.0, 1.0, 0.0);
  const UnitVec3 x_C(cross(axle, n));
  const Vec3 y_C = cross(n, x_C);

  rec.penetration_vertical_m = g.z_touch_m + z_rail + dR - p_O[2];
  const double delta_n = rec.penetration_vertical_m * n[2];

  // Creepage: the relative velocity of the wheel's and the rail's *material* at the
  // contact point, over V. The rail's material is at rest on the track whatever its
  // shape, so in this frame it moves at (−V, 0, 0) plus the sleeper's (and pad's)
  // motion; the rail's shape enters through where the contact is (lateral shift, contact
  // point, normal), not through the rail's velocity. A wheelset that follows a rail laid
  // at a constant angle (ẏ = Vα, ψ = α) has no creepage.
  const Vec3 v_wheel = v_O + cross(w_W, r_OC);
  const Vec3 v_rail = v_S + cross(w_S, rec.point_G - p_S) + Vec3(-V, 0.0, vz_pad);
  const Vec3 dv = v_wheel - v_rail;

  ContactInput& in = rec.input;
  in.material = model->material;
  in.speed_m_s = V;
  in.normal_input = NormalInput::Penetration;
  in.penetration_m = std::max(0.0, delta_n);
  in.normal_force_N = 0.0;
  in.shape_input = ShapeInput::Curvatures;
  in.curvatures.wheel_transverse_1_per_m = g.wheel_transverse_curvature_1_per_m;
  in.curvatures.rail_transverse_1_per_m = g.rail_transverse_curvature_1_per_m;
  if (run->contact_shape_from_waviness) {
    // Curvature of the polar curve R(θ) (convex positive), (R² + 2R′² − R R″)/(R² + R′²)^3/2
    // ≈ (1/r)(1 + (n² − 1) A sin nθ / r) for ΔR = A sin nθ: a crest is sharper. The rail's
    // own longitudinal curvature is −z″. Both are seen along the normal (× cos γ, Meusnier).
    const double R1sq = dR1 * dR1;
    double k_wheel = cg * (R * R + 2.0 * R1sq - R * dR2) / std::pow(R * R + R1sq, 1.5);
    const double k_rail = -cg * ddz_irr;
    // A wheel or rail locally so wavy that the two surfaces conform along the track is
    // outside the Hertzian picture; keep the relative curvature at a tenth of the round
    // wheel's (reached only far beyond the linear range: a 40th order of 350 µm).
    const double k_min = 0.1 * cg / R;
    if (k_wheel + k_rail < k_min) k_wheel = k_min - k_rail;
    in.curvatures.wheel_rolling_1_per_m = k_wheel;
    in.curvatures.rail_rolling_1_per_m = k_rail;
  } else {
    in.curvatures.wheel_rolling_1_per_m = cg / R;
    in.curvatures.rail_rolling_1_per_m = 0.0;
  }
  in.creepage.longitudinal = dot(dv, x_C) / V;
  in.creepage.lateral = dot(dv, y_C) / V;
  in.creepage.spin_1_per_m = dot(w_W - w_S, n) / V;

  rec.in_contact = delta_n > 0.0;
  rec.output = ContactOutput{};
  rec.force_G = Vec3(0);
  rec.moment_G = Vec3(0);
  if (!rec.in_contact) return;
  const ContactHandle& c = contact[side];
  bool solved = false;
  {
    const watchdog::Scope watch(c.info(), "solve", t, x_track);
    solved = c->solve(in, rec.output, nullptr);
  }
  if (!solved) {
    fail(std::string("contact plug-in '") + c.info().name + "' (" + c.info().file.string() +
         ") failed " + where(t, x_track) + ": " + c->lastError());
    rec.output = ContactOutput{};
    return;
  }
  const ContactOutput& o = rec.output;
  // A model that does not compute the spin moment reports NaN (values.h; Polach's method
  // gives none): it applies no moment. Any other non-finite value is a failure.
  if (!std::isfinite(o.normal_force_N) || !std::isfinite(o.force_longitudinal_N) ||
      !std::isfinite(o.force_lateral_N) || std::isinf(o.spin_moment_Nm)) {
    fail(std::string("contact plug-in '") + c.info().name + "' (" + c.info().file.string() +
         ") returned a non-finite force " + where(t, x_track) + " (N = " +
         formatNumber(o.normal_force_N) + " N, Fx = " + formatNumber(o.force_longitudinal_N) +
         " N, Fy = " + formatNumber(o.force_lateral_N) +
         " N, Mz = " + formatNumber(o.spin_moment_Nm) + " N m)");
    rec.output = ContactOutput{};
    return;
  }
  rec.force_G =
      o.normal_force_N * Vec3(n) + o.force_longitudinal_N * Vec3(x_C) + o.force_lateral_N * y_C;
  rec.moment_G = (std::isnan(o.spin_moment_Nm) ? 0.0 : o.spin_moment_Nm) * Vec3(n);
}

SpatialVec WheelsetSystem::Impl::contactOnTrack(const ContactRecord& rec, const Kinematics& k,
                                                std::uint32_t side) const {
  if (model->rail_pads.enabled) {
    // Rail body origin: on the sleeper at the rail's lateral place, moved by the pad.
    const double sigma = side == 0 ? 1.0 : -1.0;
    const Vec3 p_R =
        k.p_S + Rotation(k.roll_s, XAxis) * Vec3(0, sigma * rail_half_spacing, k.q_pad[side]);
    return -SpatialVec(cross(rec.point_G - p_R, rec.force_G) + rec.moment_G, rec.force_G);
  }
  return -SpatialVec(cross(rec.point_G - k.p_S, rec.force_G) + rec.moment_G, rec.force_G);
}

/** Three-axis spring-dampers at both axle ends to the frame running at V, with the
vertical preload, and the traction torque. **/
SpatialVec WheelsetSystem::Impl::suspensionOnWheelset(double t, const Kinematics& k) const {
  const SuspensionParams& p = model->suspension;
  SpatialVec total(Vec3(0), Vec3(0));
  for (double sigma : {1.0, -1.0}) {
    const Vec3 r = k.R_GW * Vec3(0, sigma * p.lateral_half_spacing_m, 0);  // on the axle axis
    const Vec3 pos = k.p_O + r, vel = k.v_O + cross(k.w_W, r);
    Vec3 frame, frame_vel;
    frameAttachment(t, sigma, frame, frame_vel);
    const Vec3 d = pos - frame, dv = vel - frame_vel;
    const Vec3 F(
        -p.stiffness_longitudinal_N_per_m * d[0] - p.damping_longitudinal_N_s_per_m * dv[0],
        -p.stiffness_lateral_N_per_m * d[1] - p.damping_lateral_N_s_per_m * dv[1],
        -p.preload_N - p.stiffness_vertical_N_per_m * d[2] - p.damping_vertical_N_s_per_m * dv[2]);
    total += SpatialVec(cross(r, F), F);
  }
  if (traction_torque_Nm != 0.0) total[0] += traction_torque_Nm * (k.R_GW * Vec3(0, 1, 0));
  return total;
}

/** Ballast under the sleeper (with the support stiffness factor of the excitation),
and rail pads under the rails. **/
void WheelsetSystem::Impl::trackMobilityForces(double t, const Kinematics& k, double along[3],
                                               double pad[2]) const {
  const SleeperParams& p = model->sleeper;
  const double x_track = run->track_start_m + run->speed_m_s * t;
  const double factor =
      inputs->support_factor.empty() ? 1.0 : inputs->support_factor.value(x_track);
  const double vertical = -factor * p.ballast_stiffness_vertical_N_per_m * k.z_s -
                          p.ballast_damping_vertical_N_s_per_m * k.vz_s;
  if (sleeper_planar) {  // u = [roll, lateral, vertical]
    along[0] = -p.ballast_stiffness_roll_N_m_per_rad * k.roll_s -
               p.ballast_damping_roll_N_m_s_per_rad * k.wroll_s;
    along[1] =
        -p.ballast_stiffness_lateral_N_per_m * k.y_s - p.ballast_damping_lateral_N_s_per_m * k.vy_s;
    along[2] = vertical;
  } else {
    along[0] = vertical;
  }
  const RailPadParams& r = model->rail_pads;
  for (int side = 0; side < 2; ++side)
    pad[side] = r.enabled
                    ? -r.stiffness_N_per_m * k.q_pad[side] - r.damping_N_s_per_m * k.u_pad[side]
                    : 0.0;
}

void WheelsetSystem::Impl::calcDerivatives(double t, const double* y, double* ydot) const {
  const Kinematics& k = kinematics(t, y);
  const double g = model->gravity_m_per_s2;
  // The force elements, as the Simbody system applies them (each contact counts one
  // evaluation, as each contact force element does).
  evaluations += 2;
  SpatialVec F = suspensionOnWheelset(t, k);
  Vec3 F_sleeper(0);
  for (std::uint32_t side = 0; side < 2; ++side) {
    const ContactRecord& rec = cachedCompute(t, y, side);
    if (!rec.in_contact) continue;
    F += contactOnWheelset(rec, k);
    F_sleeper -= rec.force_G;
  }
  double ballast[3] = {0, 0, 0}, pad[2] = {0, 0};
  trackMobilityForces(t, k, ballast, pad);

  // Bushing and slider: the time derivatives of the coordinates are the speeds.
  for (int i = 0; i < nq; ++i) ydot[i] = y[nq + i];
  double* udot = ydot + nq;
  const double* u = y + nq;

  // Wheelset: its origin is its centre of mass, so the translations carry m a = F + m g.
  const WheelsetParams& w = model->wheelset;
  udot[wu + kLongitudinal] = F[1][0] / w.mass_kg;
  udot[wu + kLateral] = F[1][1] / w.mass_kg;
  udot[wu + kVertical] = F[1][2] / w.mass_kg - g;
  // Rotation: Euler's equations in the ground frame, I ω̇ + ω × I ω = M, with the
  // inertia turned by yaw, roll and spin (body axes: x roll, y spin, z yaw).
  const Rotation R_GB = k.R_GW * Rotation(k.spin, YAxis);
  const Mat33 I_B(w.roll_inertia_kg_m2, 0, 0,  //
                  0, w.spin_inertia_kg_m2, 0,  //
                  0, 0, w.yaw_inertia_kg_m2);
  const Mat33 I_G = R_GB.asMat33() * I_B * (~R_GB).asMat33();
  const Vec3 wdot = I_G.invert() * (F[0] - cross(k.w_W, I_G * k.w_W));
  // ω = E(q) q̇ with the columns of E the yaw, roll and spin axes (ground z, the yawed x,
  // the yawed and rolled y), so ω̇ = E q̈ + Ė q̇: the roll axis turns with the yaw rate,
  // the spin axis with the yaw and roll rates.
  const Vec3 e_yaw(0, 0, 1);
  const Vec3 e_roll = Rotation(k.yaw, ZAxis) * Vec3(1, 0, 0);
  const Vec3 e_spin = k.R_GW * Vec3(0, 1, 0);
  const double u_yaw = u[wu + kYaw], u_roll = u[wu + kRoll], u_spin = u[wu + kSpin];
  const Vec3 w_frame = u_yaw * e_yaw + u_roll * e_roll;
  const Vec3 Edot_u = u_roll * cross(u_yaw * e_yaw, e_roll) + u_spin * cross(w_frame, e_spin);
  const Mat33 E(e_yaw[0], e_roll[0], e_spin[0],  //
                e_yaw[1], e_roll[1], e_spin[1],  //
                e_yaw[2], e_roll[2], e_spin[2]);
  const Vec3 qdd = E.invert() * (wdot - Edot_u);
  udot[wu + kYaw] = qdd[0];
  udot[wu + kRoll] = qdd[1];
  udot[wu + kSpin] = qdd[2];

  // Sleeper on its vertical slider (its origin is its centre of mass).
  udot[su] = (F_sleeper[2] + ballast[0]) / model->sleeper.mass_kg - g;
}

namespace {

class ContactForce final : public Force::Custom::Implementation {
 public:
  ContactForce(const WheelsetSystem::Impl* impl, std::uint32_t side) : impl_(impl), side_(side) {}
  void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                 Vector&) const override {
    ++impl_->evaluations;
    const ContactRecord& rec = impl_->cachedCompute(s, side_);
    if (!rec.in_contact) return;
    const WheelsetSystem::Impl::Kinematics& k = impl_->kinematics(s);
    bodyForces[impl_->wheelset_ix] += impl_->contactOnWheelset(rec, k);
    bodyForces[impl_->model->rail_pads.enabled ? impl_->rail_ix[side_] : impl_->sleeper_ix] +=
        impl_->contactOnTrack(rec, k, side_);
  }
  Real calcPotentialEnergy(const State&) const override { return 0; }  // energy not tracked

 private:
  const WheelsetSystem::Impl* impl_;
  std::uint32_t side_;
};

class SuspensionForce final : public Force::Custom::Implementation {
 public:
  explicit SuspensionForce(const WheelsetSystem::Impl* impl) : impl_(impl) {}
  void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                 Vector&) const override {
    bodyForces[impl_->wheelset_ix] +=
        impl_->suspensionOnWheelset(s.getTime(), impl_->kinematics(s));
  }
  Real calcPotentialEnergy(const State& s) const override {
    const SuspensionParams& p = impl_->model->suspension;
    const Vec3 d =
        impl_->kinematics(s).p_O - Vec3(impl_->suspension_ref_x, 0, impl_->suspension_ref_z);
    return p.stiffness_longitudinal_N_per_m * d[0] * d[0] +
           p.stiffness_lateral_N_per_m * d[1] * d[1] + p.stiffness_vertical_N_per_m * d[2] * d[2] +
           2.0 * p.preload_N * d[2];
  }

 private:
  const WheelsetSystem::Impl* impl_;
};

class TrackForce final : public Force::Custom::Implementation {
 public:
  explicit TrackForce(const WheelsetSystem::Impl* impl) : impl_(impl) {}
  void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&,
                 Vector& mobilityForces) const override {
    double sleeper[3] = {0, 0, 0}, pad[2] = {0, 0};
    impl_->trackMobilityForces(s.getTime(), impl_->kinematics(s), sleeper, pad);
    const int su = impl_->su;
    for (int i = 0; i < (impl_->sleeper_planar ? 3 : 1); ++i) mobilityForces[su + i] += sleeper[i];
    if (impl_->model->rail_pads.enabled)
      for (int side = 0; side < 2; ++side) mobilityForces[impl_->ru[side]] += pad[side];
  }
  Real calcPotentialEnergy(const State&) const override { return 0; }  // energy not tracked

 private:
  const WheelsetSystem::Impl* impl_;
};

}  // namespace

WheelsetSystem::WheelsetSystem(const VehicleModel& model, const RunSettings& run,
                               ContactHandle left, ContactHandle right)
    : model_(model),
      run_(run),
      matter_(system_),
      forces_(system_),
      impl_(std::make_unique<Impl>()) {
  if (!(run_.speed_m_s > 0.0)) throw InputError("", {{"/speed_kmh", "must be > 0"}});
  impl_->model = &model_;
  impl_->run = &run_;
  impl_->contact[0] = std::move(left);
  impl_->contact[1] = std::move(right);
  impl_->rail_half_spacing = 0.5 * model_.geometry->contactSpacing();
  // The model is built once here; the system keeps its own copy of the model values.
  matter_.setShowDefaultGeometry(false);

  const WheelsetParams& w = model_.wheelset;
  const Body::Rigid wheelsetBody(
      MassProperties(w.mass_kg, Vec3(0),
                     Inertia(w.roll_inertia_kg_m2, w.spin_inertia_kg_m2, w.yaw_inertia_kg_m2)));
  impl_->wheelset = MobilizedBody::Bushing(matter_.Ground(), Transform(bushingFrame()),
                                           wheelsetBody, Transform(bushingFrame()));

  const SleeperParams& sp = model_.sleeper;
  const double roll_inertia = sp.roll_dof ? sp.roll_inertia_kg_m2 : 1.0;
  const Body::Rigid sleeperBody(
      MassProperties(sp.mass_kg, Vec3(0), Inertia(roll_inertia, 1.0, 1.0)));
  impl_->sleeper_planar = sp.lateral_dof || sp.roll_dof;
  if (impl_->sleeper_planar) {
    MobilizedBody::Planar planar(matter_.Ground(), Transform(planarFrame()), sleeperBody,
                                 Transform(planarFrame()));
    impl_->sleeper = planar;
    if (!sp.roll_dof) Constraint::ConstantCoordinate(planar, MobilizerQIndex(0), 0.0);
    if (!sp.lateral_dof) Constraint::ConstantCoordinate(planar, MobilizerQIndex(1), 0.0);
  } else {
    impl_->sleeper = MobilizedBody::Slider(matter_.Ground(), Transform(verticalSliderFrame()),
                                           sleeperBody, Transform(verticalSliderFrame()));
  }
  if (model_.rail_pads.enabled) {
    const Body::Rigid railBody(
        MassProperties(model_.rail_pads.rail_mass_kg, Vec3(0), Inertia(1.0)));
    for (std::uint32_t side = 0; side < 2; ++side) {
      const double sigma = side == 0 ? 1.0 : -1.0;
      impl_->rails[side] = MobilizedBody::Slider(
          impl_->sleeper,
          Transform(verticalSliderFrame(), Vec3(0, sigma * impl_->rail_half_spacing, 0)), railBody,
          Transform(verticalSliderFrame()));
    }
  }

  impl_->wheelset_ix = impl_->wheelset.getMobilizedBodyIndex();
  impl_->sleeper_ix = impl_->sleeper.getMobilizedBodyIndex();
  if (model_.rail_pads.enabled)
    for (int side = 0; side < 2; ++side)
      impl_->rail_ix[side] = impl_->rails[side].getMobilizedBodyIndex();
  Force::UniformGravity(forces_, matter_, Vec3(0, 0, -model_.gravity_m_per_s2));
  Force::Custom(forces_, new SuspensionForce(impl_.get()));
  Force::Custom(forces_, new TrackForce(impl_.get()));
  Force::Custom(forces_, new ContactForce(impl_.get(), 0));
  Force::Custom(forces_, new ContactForce(impl_.get(), 1));
  system_.realizeTopology();
  State s = system_.getDefaultState();
  system_.realizeModel(s);
  impl_->wq = impl_->wheelset.getFirstQIndex(s);
  impl_->wu = impl_->wheelset.getFirstUIndex(s);
  impl_->sq = impl_->sleeper.getFirstQIndex(s);
  impl_->su = impl_->sleeper.getFirstUIndex(s);
  if (model_.rail_pads.enabled)
    for (int side = 0; side < 2; ++side) {
      impl_->rq[side] = impl_->rails[side].getFirstQIndex(s);
      impl_->ru[side] = impl_->rails[side].getFirstUIndex(s);
    }
  impl_->nq = s.getNQ();
  impl_->ny = s.getNY();
  // The closed form covers the wheelset on a sliding sleeper: no constraints, no rails of
  // their own, as many speeds as coordinates and no auxiliary states.
  impl_->closed_form = !impl_->sleeper_planar && !model_.rail_pads.enabled && s.getNZ() == 0 &&
                       s.getNU() == s.getNQ() && matter_.getNumConstraints() == 0;
}

WheelsetSystem::~WheelsetSystem() = default;

bool WheelsetSystem::hasClosedFormDynamics() const {
  return impl_->closed_form;
}
int WheelsetSystem::stateSize() const {
  return impl_->ny;
}
void WheelsetSystem::calcClosedFormDerivatives(double t, const double* y, double* ydot) const {
  impl_->calcDerivatives(t, y, ydot);
}
void WheelsetSystem::setStateY(SimTK::State& s, double t, const double* y) const {
  const Impl& im = *impl_;
  s.setTime(t);
  for (int i = 0; i < 6; ++i) {
    im.wheelset.setOneQ(s, i, y[im.wq + i]);
    im.wheelset.setOneU(s, i, y[im.nq + im.wu + i]);
  }
  im.sleeper.setOneQ(s, 0, y[im.sq]);
  im.sleeper.setOneU(s, 0, y[im.nq + im.su]);
}

void WheelsetSystem::setTrackInputs(std::shared_ptr<const TrackInputs> inputs) {
  impl_->inputs = inputs ? std::move(inputs) : std::make_shared<TrackInputs>();
}

void WheelsetSystem::setWheelOor(std::uint32_t side, PeriodicGrid oor) {
  impl_->oor[side] = std::move(oor);
  // A contact solved for the old wheel is no longer the contact of its state.
  for (Impl::Cached& c : impl_->cache) c.y.clear();
}
const PeriodicGrid& WheelsetSystem::wheelOor(std::uint32_t side) const {
  return impl_->oor[side];
}

const std::string& WheelsetSystem::failure() const {
  return impl_->failure;
}
void WheelsetSystem::clearFailure() {
  impl_->failure.clear();
}
long long WheelsetSystem::forceEvaluations() const {
  return impl_->evaluations;
}

double WheelsetSystem::nominalSpinRate() const {
  return run_.speed_m_s / model_.geometry->centredRollingRadius();
}

double WheelsetSystem::calcCreepDampingRate(const State& s) const {
  system_.realize(s, Stage::Velocity);
  double f11 = 0.0, f22 = 0.0, r = model_.geometry->centredRollingRadius();
  for (std::uint32_t side = 0; side < 2; ++side) {
    ContactRecord rec;
    impl_->compute(s, side, rec);
    if (!rec.in_contact) continue;
    const double gab =
        model_.material.shear_modulus_Pa * rec.output.semi_axis_a_m * rec.output.semi_axis_b_m;
    f11 += gab * rec.output.c11;
    f22 += gab * rec.output.c22;
    r = rec.rolling_radius_m;
  }
  const double V = run_.speed_m_s;
  const double spin = f11 * r * r / (V * model_.wheelset.spin_inertia_kg_m2);
  const double longitudinal = f11 / (V * model_.wheelset.mass_kg);
  const double lateral = f22 / (V * model_.wheelset.mass_kg);
  return std::max({spin, longitudinal, lateral});
}

double WheelsetSystem::staticWheelLoad() const {
  return model_.suspension.preload_N + 0.5 * model_.wheelset.mass_kg * model_.gravity_m_per_s2;
}

std::vector<WheelsetSystem::Coordinate> WheelsetSystem::coordinates() const {
  const Impl& im = *impl_;
  std::vector<Coordinate> c;
  const char* names[6] = {"yaw", "roll", "spin", "vertical", "longitudinal", "lateral"};
  const char* units[6] = {"rad", "rad", "rad", "m", "m", "m"};
  for (int i = 0; i < 6; ++i) c.push_back({"wheelset", names[i], units[i], im.wq + i, im.wu + i});
  if (im.sleeper_planar) {  // q = [roll, lateral, vertical]
    if (model_.sleeper.roll_dof) c.push_back({"sleeper", "roll", "rad", im.sq, im.su});
    if (model_.sleeper.lateral_dof) c.push_back({"sleeper", "lateral", "m", im.sq + 1, im.su + 1});
    c.push_back({"sleeper", "vertical", "m", im.sq + 2, im.su + 2});
  } else {
    c.push_back({"sleeper", "vertical", "m", im.sq, im.su});
  }
  if (model_.rail_pads.enabled)
    for (int side = 0; side < 2; ++side)
      c.push_back(
          {side == 0 ? "left_rail" : "right_rail", "vertical", "m", im.rq[side], im.ru[side]});
  return c;
}

void WheelsetSystem::addToCoordinate(State& s, const Coordinate& c, bool speed,
                                     double delta) const {
  const Impl& im = *impl_;
  const MobilizedBody* mb = &im.wheelset;
  int first = 0;
  if (c.body == "wheelset") {
    first = im.wq;
  } else if (c.body == "sleeper") {
    mb = &im.sleeper;
    first = im.sq;
  } else {
    const int side = c.body == "left_rail" ? 0 : 1;
    mb = &im.rails[side];
    first = im.rq[side];
  }
  // Bushing, Planar and Slider have as many u as q, in the same order.
  const int local = c.q_index - first;
  if (speed)
    mb->setOneU(s, local, mb->getOneU(s, local) + delta);
  else
    mb->setOneQ(s, local, mb->getOneQ(s, local) + delta);
}

void WheelsetSystem::calcContact(const State& s, std::uint32_t side, ContactRecord& out) const {
  impl_->compute(s, side, out);
}

void WheelsetSystem::calcStepRecord(const State& s, StepRecord& r) const {
  calcStepRecord(s.getTime(), impl_->yOf(s), r);
}

void WheelsetSystem::calcStepRecord(double t, const double* y, StepRecord& r) const {
  r.time_s = t;
  for (std::uint32_t side = 0; side < 2; ++side) r.contact[side] = impl_->cachedCompute(t, y, side);
  const Impl::Kinematics& k = impl_->kinematics(t, y);
  r.wheelset_yaw_rad = k.yaw;
  r.wheelset_roll_rad = k.roll;
  r.wheelset_z_m = k.p_O[2];
  r.wheelset_x_m = k.p_O[0];
  r.wheelset_y_m = k.p_O[1];
  r.spin_rate_rad_s = y[impl_->nq + impl_->wu + kSpin];
  r.track_position_m = run_.track_start_m + run_.speed_m_s * r.time_s + r.wheelset_x_m;
  r.sleeper_z_m = k.z_s;
  r.sleeper_y_m = k.y_s;
  r.sleeper_roll_rad = k.roll_s;
}

long long WheelsetSystem::recordCacheHits() const {
  return impl_->cache_hits;
}

State WheelsetSystem::initialState(double t0, double theta0, double lateral_offset_m) {
  Impl& im = *impl_;
  im.failure.clear();
  State s = system_.getDefaultState();
  s.setTime(t0);
  const double V = run_.speed_m_s;
  const double g = model_.gravity_m_per_s2;
  const double r0 = model_.geometry->centredRollingRadius();
  const double Q = staticWheelLoad();

  // Vertical positions of the track under the static load (ballast natural length at 0).
  const double x0 = run_.track_start_m + V * t0;
  const double factor =
      im.inputs->support_factor.empty() ? 1.0 : im.inputs->support_factor.value(x0);
  const double rail_mass = model_.rail_pads.enabled ? model_.rail_pads.rail_mass_kg : 0.0;
  const double ballast_load = 2.0 * Q + (model_.sleeper.mass_kg + 2.0 * rail_mass) * g;
  const double z_s = -ballast_load / (factor * model_.sleeper.ballast_stiffness_vertical_N_per_m);
  if (im.sleeper_planar)
    im.sleeper.setOneQ(s, 2, z_s);
  else
    im.sleeper.setOneQ(s, 0, z_s);
  if (model_.rail_pads.enabled)
    for (MobilizedBody::Slider& rail : im.rails)
      rail.setOneQ(s, 0, -(Q + rail_mass * g) / model_.rail_pads.stiffness_N_per_m);

  // Traction: the creepage that carries the torque, or the torque that holds the creepage.
  double xi = 0.0;
  im.traction_torque_Nm = 0.0;
  im.wheelset.setOneQ(s, kSpin, theta0);
  im.wheelset.setOneU(s, kSpin, V / r0);
  // Laterally on the track's mean line (plus the requested offset), heading along it.
  {
    Vec3 fl, fr, vl, vr;
    im.frameAttachment(t0, 1.0, fl, vl);
    im.frameAttachment(t0, -1.0, fr, vr);
    double y = 0.0;
    if (model_.suspension.frame_follows_track) {
      y = 0.5 * (fl[1] + fr[1]);
      im.wheelset.setOneQ(s, kYaw,
                          -(fl[0] - fr[0]) / (2.0 * model_.suspension.lateral_half_spacing_m));
      im.wheelset.setOneU(s, kLateral, 0.5 * (vl[1] + vr[1]));
      im.wheelset.setOneU(s, kYaw,
                          -(vl[0] - vr[0]) / (2.0 * model_.suspension.lateral_half_spacing_m));
    }
    im.wheelset.setOneQ(s, kLateral, y + lateral_offset_m);
  }
  system_.realize(s, Stage::Velocity);
  // The spin rate that rolls the wheelset without mean creepage: V over the mean rolling
  // radius of both wheels where they stand (off the centre, or on a gauge irregularity,
  // it differs from the centred radius r0).
  double r_mean = 0.0;
  for (std::uint32_t side = 0; side < 2; ++side) {
    ContactRecord rec;
    im.compute(s, side, rec);
    r_mean += 0.5 * rec.geometry.rolling_radius_m;
  }
  im.wheelset.setOneU(s, kSpin, V / r_mean);
  system_.realize(s, Stage::Velocity);

  // Normal force from the vertical balance of each wheel, and the penetration that
  // gives it; iterate because the tangential forces have a vertical component too.
  auto solveWheelPenetration = [&](std::uint32_t side, double creepage, double& delta_z) {
    ContactRecord rec;
    im.compute(s, side, rec);
    ContactInput in = rec.input;
    in.creepage.longitudinal = creepage;
    in.creepage.lateral = 0.0;
    const double cg = std::cos(rec.geometry.contact_angle_rad);
    const double sigma = side == 0 ? 1.0 : -1.0;
    double N = Q / cg;
    ContactOutput out;
    const ContactHandle& c = im.contact[side];
    const std::string who =
        std::string("contact plug-in '") + c.info().name + "' (" + c.info().file.string() + ")";
    const std::string at =
        where(s.getTime(), rec.track_position_m) + " (static equilibrium at the start)";
    for (int it = 0; it < 20; ++it) {
      in.normal_input = NormalInput::Force;
      in.normal_force_N = N;
      bool solved = false;
      {
        const watchdog::Scope watch(c.info(), "solve", s.getTime(), rec.track_position_m);
        solved = c->solve(in, out, nullptr);
      }
      if (!solved) throw RunError(who + " failed " + at + ": " + c->lastError());
      if (!std::isfinite(out.normal_force_N) || !std::isfinite(out.penetration_m) ||
          !std::isfinite(out.force_longitudinal_N) || !std::isfinite(out.force_lateral_N))
        throw RunError(who + " returned a non-finite result " + at +
                       " (N = " + formatNumber(out.normal_force_N) +
                       " N, penetration = " + formatNumber(out.penetration_m) +
                       " m, Fx = " + formatNumber(out.force_longitudinal_N) +
                       " N, Fy = " + formatNumber(out.force_lateral_N) + " N)");
      const double N_new =
          (Q - out.force_lateral_N * sigma * std::sin(rec.geometry.contact_angle_rad)) / cg;
      if (std::abs(N_new - N) < 1e-9 * N) break;
      N = N_new;
    }
    // Penetration that the plug-in's normal model turns into N.
    delta_z = out.penetration_m / cg;
    return out;
  };

  if (run_.traction.mode != TractionSettings::Mode::None) {
    double delta = 0;
    auto torqueOf = [&](double creepage) {
      const ContactOutput l = solveWheelPenetration(0, creepage, delta);
      const ContactOutput r = solveWheelPenetration(1, creepage, delta);
      return (l.force_longitudinal_N + r.force_longitudinal_N) * r0;
    };
    if (run_.traction.mode == TractionSettings::Mode::Creepage) {
      xi = run_.traction.creepage;
      im.traction_torque_Nm = torqueOf(xi);
    } else {
      const double T = run_.traction.torque_Nm;
      const double limit = 2.0 * model_.material.friction_coefficient * Q * r0;
      if (std::abs(T) >= 0.98 * limit)
        throw InputError(
            "", {{"/traction/torque_Nm",
                  "torque " + formatNumber(T) + " N m is beyond what adhesion carries (" +
                      formatNumber(limit) +
                      " N m at μ = " + formatNumber(model_.material.friction_coefficient) + ")"}});
      // Secant on the creepage; torque falls with creepage (Kalker's sign).
      double a = 0.0, fa = torqueOf(a) - T;
      double b = -1e-4 * (T > 0 ? 1 : -1), fb = torqueOf(b) - T;
      for (int it = 0; it < 60 && std::abs(fb) > 1e-9 * std::max(1.0, std::abs(T)); ++it) {
        const double c = b - fb * (b - a) / (fb - fa);
        a = b;
        fa = fb;
        b = std::clamp(c, -0.2, 0.2);
        fb = torqueOf(b) - T;
      }
      xi = b;
      im.traction_torque_Nm = T;
    }
  }
  // Spin rate for the creepage: ξ = (V − Ω r)/V.
  im.wheelset.setOneU(s, kSpin, V * (1.0 - xi) / r_mean);
  system_.realize(s, Stage::Velocity);

  double dz_l = 0, dz_r = 0;
  solveWheelPenetration(0, xi, dz_l);
  solveWheelPenetration(1, xi, dz_r);
  // Axle height and roll that give both penetrations (differences come from OOR or rail
  // irregularity at t0): z = z_touch + z_rail + ΔR − δ_z per wheel, solved by iteration.
  double z = 0.0, roll = 0.0;
  for (int it = 0; it < 30; ++it) {
    im.wheelset.setOneQ(s, kVertical, z);
    im.wheelset.setOneQ(s, kRoll, roll);
    system_.realize(s, Stage::Velocity);
    ContactRecord l, r;
    im.compute(s, 0, l);
    im.compute(s, 1, r);
    const double zl =
        z + l.penetration_vertical_m - dz_l;  // height at which the left penetration is dz_l
    const double zr = z + r.penetration_vertical_m - dz_r;
    const double z_new = 0.5 * (zl + zr);
    const double roll_new = roll + (zl - zr) / (2.0 * im.rail_half_spacing);
    const bool done = std::abs(z_new - z) < 1e-13 && std::abs(roll_new - roll) < 1e-14;
    z = z_new;
    roll = roll_new;
    if (done) break;
  }
  im.wheelset.setOneQ(s, kVertical, z);
  im.wheelset.setOneQ(s, kRoll, roll);
  // The springs carry exactly the preload here: their rest position is this height,
  // less the track's mean line the frame follows.
  {
    Vec3 fl, fr, vl, vr;
    im.suspension_ref_z = 0.0;
    im.frameAttachment(t0, 1.0, fl, vl);
    im.frameAttachment(t0, -1.0, fr, vr);
    im.suspension_ref_z = z - 0.5 * (fl[2] + fr[2]);
  }
  // Longitudinal: the contact forces (creep forces, and the normal force's component on
  // a sloped rail) stretch the longitudinal springs.
  im.suspension_ref_x = 0.0;
  im.wheelset.setOneQ(s, kLongitudinal, 0.0);
  system_.realize(s, Stage::Velocity);
  double Fx = 0.0;
  for (std::uint32_t side = 0; side < 2; ++side) {
    ContactRecord rec;
    im.compute(s, side, rec);
    Fx += rec.force_G[0];
  }
  const double kx = 2.0 * model_.suspension.stiffness_longitudinal_N_per_m;
  im.wheelset.setOneQ(s, kLongitudinal, kx > 0 ? Fx / kx : 0.0);
  system_.realize(s, Stage::Acceleration);
  return s;
}

}  // namespace polywear::model
