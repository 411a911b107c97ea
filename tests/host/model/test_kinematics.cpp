// Verification of the wheel–rail kinematics beyond the vertical plane against cases whose
// answer is known independently of the code:
// - a rail laid at a constant angle, followed by the wheelset, carries no creep force
//   (the rail's material is at rest on the track whatever its shape);
// - a rail rising at a constant slope only tilts the normal: the longitudinal contact
//   force is the normal force's component −N z′, the creep force vanishes;
// - the curvature of an OOR crest is that of the polar curve r0 + A sin nθ;
// - a nearly free wheelset oscillates with Klingel's wavelength 2π√(r0 b0 / λ_eq);
// - the suspended wheelset on a cone with Kalker's linear creep coefficients becomes
//   unstable at the critical speed of its linearised lateral–yaw equations (solved here
//   with Eigen from the textbook equations, not from the code's model).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>

#include "core/schema.h"
#include "geometry/conicity.h"
#include "geometry/wheelset_geometry.h"
#include "model/linearisation.h"
#include "model/simulation.h"
#include "model/vehicle_model.h"
#include "model/wheelset_system.h"
#include "plugins/plugin_host.h"
#include "polywear/mechanics/hertz.h"
#include "polywear/mechanics/kalker.h"
#include "reference_case.h"
#include "support/test_support.h"

namespace polywear::model {
namespace {

using fixture::harmonicOor;

constexpr double kPi = 3.14159265358979323846;

Json resolvedModel(Json m) {
  Diagnostics d;
  SchemaContext ctx;
  ctx.search_dirs = {test::modelsDir() / "vehicles", test::modelsDir()};
  validateSchema(vehicleModelSchema(), m, "", d, ctx);
  EXPECT_TRUE(d.empty()) << (d.empty() ? "" : d.items()[0].str());
  return m;
}

Json referenceModelJson() {
  return Json::parse(test::readFile(test::modelsDir() / "vehicles" / "reference_wheelset.json"));
}

struct Plugins {
  PluginHost host{{test::buildDir() / "bin" / "plugins"}};
  ContactHandle contact(const std::string& name) const {
    return host.createContact(Json{{"plugin", name}, {"params", Json::object()}});
  }
};

const Plugins& plugins() {
  static const Plugins p;
  return p;
}

std::unique_ptr<WheelsetSystem> makeSystem(const VehicleModel& model, double speed_m_s,
                                           const std::string& contact,
                                           bool shape_from_waviness = true) {
  RunSettings run;
  run.speed_m_s = speed_m_s;
  run.contact_shape_from_waviness = shape_from_waviness;
  return std::make_unique<WheelsetSystem>(model, run, plugins().contact(contact),
                                          plugins().contact(contact));
}

/** A straight track laid at slope `slope` (lateral or vertical), both rails. **/
std::shared_ptr<TrackInputs> rampTrack(bool lateral, double slope, double x_end_m) {
  auto in = std::make_shared<TrackInputs>();
  const double dx = 0.005, x0 = -5.0;
  std::vector<double> v(static_cast<std::size_t>((x_end_m - x0) / dx) + 1);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = slope * (x0 + dx * static_cast<double>(i));
  for (int side = 0; side < 2; ++side) {
    TrackGrid g(x0, dx, v);
    if (lateral)
      in->rail_lateral_m[side] = g;
    else
      in->rail_vertical_m[side] = g;
  }
  return in;
}

struct SteadyMeans {
  double eta[2] = {0, 0}, xi[2] = {0, 0};
  double fx_creep[2] = {0, 0}, fy_creep[2] = {0, 0}, force_x[2] = {0, 0}, normal[2] = {0, 0};
  double f11[2] = {0, 0}, f22[2] = {0, 0};
};

/** Means over [t_from, t_to] of a run of the reference wheelset at 70 km/h over `track`. **/
SteadyMeans runSteady(const VehicleModel& model, std::shared_ptr<TrackInputs> track, double t_from,
                      double t_to) {
  auto sys = makeSystem(model, 70.0 / 3.6, "hertz_fastsim");
  sys->setTrackInputs(std::move(track));
  Simulation sim(*sys, defaultIntegratorSettings());
  sim.initialize(sys->initialState());
  SteadyMeans m;
  long n = 0;
  const double G = model.material.shear_modulus_Pa;
  sim.advanceTo(t_to, [&](const StepRecord& r, const SimTK::State&) {
    if (r.time_s < t_from) return;
    ++n;
    for (int s = 0; s < 2; ++s) {
      const ContactRecord& c = r.contact[s];
      m.eta[s] += c.input.creepage.lateral;
      m.xi[s] += c.input.creepage.longitudinal;
      m.fx_creep[s] += c.output.force_longitudinal_N;
      m.fy_creep[s] += c.output.force_lateral_N;
      m.force_x[s] += c.force_G[0];
      m.normal[s] += c.output.normal_force_N;
      const double gab = G * c.output.semi_axis_a_m * c.output.semi_axis_b_m;
      m.f11[s] += gab * c.output.c11;
      m.f22[s] += gab * c.output.c22;
    }
  });
  for (int s = 0; s < 2; ++s)
    for (double* v : {&m.eta[s], &m.xi[s], &m.fx_creep[s], &m.fy_creep[s], &m.force_x[s],
                      &m.normal[s], &m.f11[s], &m.f22[s]})
      *v /= static_cast<double>(n);
  return m;
}

TEST(WheelRailKinematics, ARailLaidAtAConstantAngleCarriesNoCreepForce) {
  const VehicleModel model = buildVehicleModel(resolvedModel(referenceModelJson()));
  const double alpha = 1e-3;
  const SteadyMeans flat = runSteady(model, std::make_shared<TrackInputs>(), 0.5, 1.5);
  const SteadyMeans skew = runSteady(model, rampTrack(true, alpha, 40.0), 0.5, 1.5);
  for (int s = 0; s < 2; ++s) {
    std::printf(
        "side %d: lateral creepage %.3g (flat %.3g), lateral creep force %.4g N (flat %.4g), "
        "longitudinal %.4g N (flat %.4g), N %.6g N (flat %.6g)\n",
        s, skew.eta[s], flat.eta[s], skew.fy_creep[s], flat.fy_creep[s], skew.fx_creep[s],
        flat.fx_creep[s], skew.normal[s], flat.normal[s]);
    // Followed perfectly (ẏ = Vα, ψ = α), the wheelset has no creepage: ẏ/V − ψ = 0.
    EXPECT_LT(std::abs(skew.eta[s]), 1e-3 * alpha) << "side " << s;
    EXPECT_LT(std::abs(skew.xi[s] - flat.xi[s]), 1e-3 * alpha) << "side " << s;
    // So no steady creep force: what a creepage of 1e-3 α would give at most.
    EXPECT_LT(std::abs(skew.fy_creep[s] - flat.fy_creep[s]), 1e-3 * alpha * skew.f22[s]);
    EXPECT_LT(std::abs(skew.fx_creep[s] - flat.fx_creep[s]), 1e-3 * alpha * skew.f11[s]);
    EXPECT_NEAR(skew.normal[s], flat.normal[s], 1e-6 * flat.normal[s]) << "side " << s;
  }
}

TEST(WheelRailKinematics, ARailRisingAtAConstantSlopeOnlyTiltsTheNormal) {
  const VehicleModel model = buildVehicleModel(resolvedModel(referenceModelJson()));
  const double slope = 1e-3;
  const SteadyMeans flat = runSteady(model, std::make_shared<TrackInputs>(), 0.5, 1.5);
  const SteadyMeans ramp = runSteady(model, rampTrack(false, slope, 40.0), 0.5, 1.5);
  for (int s = 0; s < 2; ++s) {
    std::printf(
        "side %d: longitudinal creepage %.3g (flat %.3g), creep force %.4g N (flat %.4g), "
        "total longitudinal contact force %.5g N, -N z' = %.5g N\n",
        s, ramp.xi[s], flat.xi[s], ramp.fx_creep[s], flat.fx_creep[s], ramp.force_x[s],
        -ramp.normal[s] * slope);
    EXPECT_LT(std::abs(ramp.xi[s] - flat.xi[s]), 1e-3 * slope) << "side " << s;
    EXPECT_LT(std::abs(ramp.fx_creep[s] - flat.fx_creep[s]), 1e-3 * slope * ramp.f11[s]);
    // The normal force's component along the track: −N sin(atan z′) ≈ −N z′ (the
    // creep force's own component is of second order).
    EXPECT_NEAR(ramp.force_x[s] - flat.force_x[s], -ramp.normal[s] * slope,
                1e-3 * ramp.normal[s] * slope)
        << "side " << s;
    EXPECT_LT(std::abs(ramp.eta[s]), 1e-3 * slope) << "side " << s;
  }
}

/** The contact of the left wheel with the crest of the OOR at the contact. **/
ContactRecord crestContact(const VehicleModel& model, int order, double amplitude_m,
                           bool shape_from_waviness) {
  auto sys = makeSystem(model, 70.0 / 3.6, "hertz_fastsim", shape_from_waviness);
  if (order > 0)
    for (std::uint32_t w = 0; w < 2; ++w) sys->setWheelOor(w, harmonicOor(order, amplitude_m));
  const double theta_crest = order > 0 ? 0.5 * kPi / order : 0.0;
  const SimTK::State s = sys->initialState(0.0, theta_crest);
  sys->system().realize(s, SimTK::Stage::Velocity);
  ContactRecord rec;
  sys->calcContact(s, 0, rec);
  return rec;
}

TEST(WheelRailKinematics, AnOorCrestHasThePolarCurvesCurvature) {
  const VehicleModel model = buildVehicleModel(resolvedModel(referenceModelJson()));
  const double A = 10e-6;
  const ContactRecord round = crestContact(model, 0, 0.0, true);
  const double nu = model.material.poisson_ratio, E = model.youngs_modulus_Pa;
  const double cg = std::cos(round.geometry.contact_angle_rad);
  const double r = round.geometry.rolling_radius_m;
  auto ratioAndC11 = [&](const Curvatures& c, double N) {
    const mechanics::HertzContact h = mechanics::calcHertzFromForce(c, N, E, nu);
    return std::make_pair(h.a_m / h.b_m, mechanics::calcKalkerCoefficients(h.a_m, h.b_m, nu).c11);
  };
  for (int n : {5, 18, 40}) {
    for (bool on : {true, false}) {
      const ContactRecord crest = crestContact(model, n, A, on);
      EXPECT_NEAR(crest.oor_m, A, 1e-4 * A);
      // r0 + A sin nθ: curvature (1/r)(1 + (n² − 1) A sin nθ / r) to first order in A/r;
      // the radius-only treatment takes 1/(r + A). Both along the normal (× cos γ).
      const double expected = on ? cg / r * (1.0 + (n * n - 1.0) * A / r) : cg / (r + A);
      const double change = expected - cg / r;
      EXPECT_NEAR(crest.input.curvatures.wheel_rolling_1_per_m - cg / r, change,
                  2e-3 * std::abs(change))
          << "order " << n << (on ? " with" : " without") << " the waviness";
      Curvatures predicted = round.input.curvatures;
      predicted.wheel_rolling_1_per_m = expected;
      const double N = crest.output.normal_force_N;
      const auto [ratio0, c11_0] = ratioAndC11(round.input.curvatures, N);
      const auto [ratio1, c11_1] = ratioAndC11(predicted, N);
      const double sim_ratio = crest.output.semi_axis_a_m / crest.output.semi_axis_b_m;
      std::printf(
          "order %d %s: a/b %.6f (round %.6f, predicted %.6f), C11 %.6f (round %.6f, "
          "predicted %.6f)\n",
          n, on ? "on " : "off", sim_ratio, ratio0, ratio1, crest.output.c11, c11_0, c11_1);
      EXPECT_NEAR(sim_ratio - ratio0, ratio1 - ratio0, 0.02 * std::abs(ratio1 - ratio0) + 1e-9);
      EXPECT_NEAR(crest.output.c11 - c11_0, c11_1 - c11_0, 0.02 * std::abs(c11_1 - c11_0) + 1e-9);
    }
  }
}

/** Times of the maxima of x(t) (parabolic interpolation through three samples). **/
std::vector<std::pair<double, double>> peaks(const std::vector<double>& t,
                                             const std::vector<double>& x) {
  std::vector<std::pair<double, double>> p;
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (x[i] > x[i - 1] && x[i] >= x[i + 1]) {
      const double d = x[i - 1] - 2 * x[i] + x[i + 1];
      const double s = d != 0 ? 0.5 * (x[i - 1] - x[i + 1]) / d : 0.0;
      p.push_back({t[i] + s * (t[i + 1] - t[i]), x[i] - 0.25 * (x[i - 1] - x[i + 1]) * s});
    }
  return p;
}

TEST(WheelRailKinematics, ANearlyFreeWheelsetOscillatesWithKlingelsWavelength) {
  Json m = referenceModelJson();
  // A primary suspension made very soft laterally and in yaw: 1 kN/m against the
  // wheelset's gravitational and creep stiffnesses of MN/m.
  m["primary_suspension"]["stiffness_lateral_N_per_m"] = 1e3;
  m["primary_suspension"]["stiffness_longitudinal_N_per_m"] = 1e3;
  const VehicleModel model = buildVehicleModel(resolvedModel(m));
  const double V = 20.0 / 3.6, y0 = 3e-3;
  auto sys = makeSystem(model, V, "hertz_fastsim");
  Simulation sim(*sys, defaultIntegratorSettings());
  sim.initialize(sys->initialState(0.0, 0.0, y0));
  std::vector<double> x, y;
  sim.advanceTo(6.0, [&](const StepRecord& r, const SimTK::State&) {
    x.push_back(r.track_position_m);  // the wavelength is a distance along the track
    y.push_back(r.wheelset_y_m);
  });
  // Released at a crest: the next crest is one wavelength on.
  const auto p = peaks(x, y);
  ASSERT_GE(p.size(), 2u) << "no oscillation";
  const double wavelength = p[1].first - p[0].first;
  const double amplitude = 0.5 * (p[0].second + p[1].second);

  // Equivalent conicity at the amplitude run (EN 15302, Annex B), as profile_check
  // computes it: from the rolling-radius difference of the contact points the dynamics
  // reads (the elastic contact point of the table), and of the rigid contact points.
  const auto* g = dynamic_cast<const geometry::WheelsetGeometry*>(model.geometry.get());
  ASSERT_NE(g, nullptr);
  std::vector<double> ys, dr_rigid, dr_table;
  for (int k = -150; k <= 150; ++k) {
    const double yy = 1e-4 * k;
    const geometry::KinematicState st = g->calcKinematicState(yy);
    geometry::WheelRailContact l, r;
    g->find(0, yy, st.roll_rad, l);
    g->find(1, yy, st.roll_rad, r);
    ys.push_back(yy);
    dr_rigid.push_back(st.contacts[0].contact.rolling_radius_m -
                       st.contacts[1].contact.rolling_radius_m);
    dr_table.push_back(l.rolling_radius_m - r.rolling_radius_m);
  }
  const double e = 0.5 * g->contactSpacing(), r0 = g->centredRollingRadius();
  const double lambda = geometry::calcEquivalentConicity(ys, dr_table, amplitude, e, r0);
  const double lambda_rigid = geometry::calcEquivalentConicity(ys, dr_rigid, amplitude, e, r0);
  const double klingel = geometry::calcKlingelWavelength(lambda, e, r0);
  std::printf(
      "Klingel: simulated wavelength %.3f m at amplitude %.3f mm (crests %.3f, %.3f mm); "
      "equivalent conicity there %.4f from the contact table (%.4f from the rigid contact "
      "points) gives %.3f m (%.3f m)\n",
      wavelength, 1e3 * amplitude, 1e3 * p[0].second, 1e3 * p[1].second, lambda, lambda_rigid,
      klingel, geometry::calcKlingelWavelength(lambda_rigid, e, r0));
  EXPECT_NEAR(wavelength, klingel, 0.05 * klingel);
}

// --- the linear critical speed ---------------------------------------------------------

/** The textbook linear model of a wheelset on a cone of conicity λ with lateral and
yaw suspension (Wickens, Fundamentals of Rail Vehicle Dynamics, 2003, ch. 2–3): states
[y, ψ, ẏ, ψ̇]. Besides the classical creep terms it keeps the first-order terms of this
geometry that change the damping by a few per cent: the roll φ = λy/b that the cone
imposes (its rate moves the contact point laterally by r0 φ̇ and vertically by ±b φ̇,
which the contact angle turns into lateral creepage), the roll suspension, and the
gyroscopic couple of the spinning axle, I_y Ω φ̇ in yaw and −I_y Ω ψ̇ in roll. **/
struct ConeWheelset {
  double m, Ix, Iz, Iy, r0, b, lambda, gamma;
  double ky, kpsi, kroll, croll;
  double f11, f22;

  Eigen::Matrix4d stateMatrix(double V) const {
    const double cg = std::cos(gamma), sg = std::sin(gamma);
    const double rho = lambda / b;                             // dφ/dy
    const double c_eta = cg * (1.0 + r0 * rho) + sg * lambda;  // d(contact point)/dy along y_C
    const double Omega = V / r0;
    // Mass: m + Ix ρ² (the imposed roll); roll springs ρ² kroll, roll damping ρ² croll.
    const double M_y = m + Ix * rho * rho;
    const double K_y = ky + rho * rho * kroll;
    const double C_y = 2.0 * f22 * c_eta * c_eta / V + rho * rho * croll;
    // y:  M_y ÿ + C_y ẏ + K_y y − 2 f22 c_eta cg ψ − ρ Iy Ω ψ̇ = 0
    // ψ:  Iz ψ̈ + (2 f11 b²/V) ψ̇ + kpsi ψ + (2 f11 b λ / r0) y + Iy Ω ρ ẏ = 0
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    A(0, 2) = 1.0;
    A(1, 3) = 1.0;
    A(2, 0) = -K_y / M_y;
    A(2, 1) = 2.0 * f22 * c_eta * cg / M_y;
    A(2, 2) = -C_y / M_y;
    A(2, 3) = rho * Iy * Omega / M_y;
    A(3, 0) = -2.0 * f11 * b * lambda / (r0 * Iz);
    A(3, 1) = -kpsi / Iz;
    A(3, 2) = -Iy * Omega * rho / Iz;
    A(3, 3) = -2.0 * f11 * b * b / (V * Iz);
    return A;
  }
  double growthRate(double V) const {
    const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(stateMatrix(V)).eigenvalues();
    double g = -1e300;
    for (int i = 0; i < 4; ++i) g = std::max(g, ev[i].real());
    return g;
  }
  /** The lowest speed at which a mode grows (bisection after a scan). **/
  double criticalSpeed(double v_lo, double v_hi) const {
    double lo = v_lo, hi = v_lo;
    for (double v = v_lo; v <= v_hi; v *= 1.02) {
      if (growthRate(v) > 0) {
        hi = v;
        break;
      }
      lo = v;
    }
    if (hi == v_lo) return NAN;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (growthRate(mid) > 0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

Json coneModelJson(double conicity) {
  Json m = referenceModelJson();
  m["wheel_rail_geometry"] = {
      {"type", "cone_on_crown"},
      {"cone_on_crown",
       {{"conicity", conicity}, {"rail_crown_radius_m", 0.3}, {"contact_half_spacing_m", 0.75}}}};
  return m;
}

/** Growth rate (1/s) of the lateral motion after a release with a small offset: the
slope of ln(crest) against time, over the crests after the first fifth of the run (the
release transient of the faster modes has died out there). **/
double simulatedGrowthRate(const VehicleModel& model, double V, double t_end,
                           const std::function<ContactHandle()>& contact) {
  RunSettings run;
  run.speed_m_s = V;
  WheelsetSystem sys(model, run, contact(), contact());
  Simulation sim(sys, defaultIntegratorSettings());
  sim.initialize(sys.initialState(0.0, 0.0, 0.2e-3));
  std::vector<double> t, y;
  sim.advanceTo(t_end, [&](const StepRecord& r, const SimTK::State&) {
    t.push_back(r.time_s);
    y.push_back(r.wheelset_y_m);
  });
  double st = 0, sl = 0, stt = 0, stl = 0;
  int n = 0;
  for (const auto& [tp, yp] : peaks(t, y)) {
    if (tp < 0.2 * t_end || yp <= 0) continue;
    st += tp;
    sl += std::log(yp);
    stt += tp * tp;
    stl += tp * std::log(yp);
    ++n;
  }
  EXPECT_GE(n, 10) << "too few crests at " << V << " m/s";
  return (n * stl - st * sl) / (n * stt - st * st);
}

TEST(WheelRailKinematics, TheSuspendedWheelsetBecomesUnstableAtItsLinearCriticalSpeed) {
  // The reference wheelset and primary suspension on a cone of conicity 0.2 (contact
  // angle 11.3°) on a 300 mm rail crown.
  const double conicity = 0.2;
  const VehicleModel model = buildVehicleModel(resolvedModel(coneModelJson(conicity)));
  // Kalker's linear coefficients C11, C22 at the static contact (Hertz at the static load,
  // Kalker's table). The textbook lateral–yaw equations leave the spin creep forces out,
  // so the contact here does too (C23 = 0). With them (hertz_linear, C23 = 2.24 here) the
  // linearised system's critical speed is some 18 % higher: the load-dependent spin creep
  // force couples the lateral motion to the roll and carries part of the wheel load.
  PluginHost fixtures{{MODEL_FIXTURE_DIR}};
  auto linear = [&](double c11, double c22, double c23) {
    return [&fixtures, c11, c22, c23] {
      return fixtures.createContact(Json{{"plugin", "fixture_hertz_linear"},
                                         {"params", {{"c11", c11}, {"c22", c22}, {"c23", c23}}}});
    };
  };
  double a = 0, b = 0;
  {
    RunSettings run;
    run.speed_m_s = 50.0;
    WheelsetSystem probe(model, run, plugins().contact("hertz_linear"),
                         plugins().contact("hertz_linear"));
    const SimTK::State s0 = probe.initialState();
    probe.system().realize(s0, SimTK::Stage::Velocity);
    ContactRecord rec;
    probe.calcContact(s0, 0, rec);
    a = rec.output.semi_axis_a_m;
    b = rec.output.semi_axis_b_m;
  }
  const mechanics::KalkerCoefficients k =
      mechanics::calcKalkerCoefficients(a, b, model.material.poisson_ratio);
  const double G = model.material.shear_modulus_Pa;
  ConeWheelset w{};
  w.m = model.wheelset.mass_kg;
  w.Ix = model.wheelset.roll_inertia_kg_m2;
  w.Iz = model.wheelset.yaw_inertia_kg_m2;
  w.Iy = model.wheelset.spin_inertia_kg_m2;
  w.r0 = 0.625;
  w.b = 0.75;
  w.lambda = conicity;
  w.gamma = std::atan(conicity);
  const SuspensionParams& p = model.suspension;
  const double l = p.lateral_half_spacing_m;
  w.ky = 2.0 * p.stiffness_lateral_N_per_m;
  w.kpsi = 2.0 * p.stiffness_longitudinal_N_per_m * l * l;
  w.kroll = 2.0 * p.stiffness_vertical_N_per_m * l * l;
  w.croll = 2.0 * p.damping_vertical_N_s_per_m * l * l;
  w.f11 = G * a * b * k.c11;
  w.f22 = G * a * b * k.c22;
  const double Vc = w.criticalSpeed(5.0, 3000.0);
  ASSERT_TRUE(std::isfinite(Vc));
  const auto contact = linear(k.c11, k.c22, 0.0);
  const double below = simulatedGrowthRate(model, 0.95 * Vc, 3.0, contact);
  const double above = simulatedGrowthRate(model, 1.05 * Vc, 3.0, contact);
  auto linearised = [&](double V) {
    RunSettings run;
    run.speed_m_s = V;
    WheelsetSystem sys(model, run, contact(), contact());
    return calcLargestGrowthRate(calcLinearisation(sys, sys.initialState()));
  };
  std::printf(
      "C11 %.4f, C22 %.4f (a %.3f mm, b %.3f mm): critical speed of the textbook equations "
      "%.1f m/s; growth rate of the simulated lateral motion at 0.95 Vc %.3f 1/s (textbook %.3f, "
      "linearised system %.3f), at 1.05 Vc %.3f 1/s (textbook %.3f, linearised system %.3f)\n",
      k.c11, k.c22, 1e3 * a, 1e3 * b, Vc, below, w.growthRate(0.95 * Vc), linearised(0.95 * Vc),
      above, w.growthRate(1.05 * Vc), linearised(1.05 * Vc));
  EXPECT_LT(below, 0.0);
  EXPECT_GT(above, 0.0);
  // The linearisation of the whole system (calcLinearisation) agrees: stable below,
  // unstable above.
  EXPECT_LT(linearised(0.95 * Vc), 0.0);
  EXPECT_GT(linearised(1.05 * Vc), 0.0);
}

}  // namespace
}  // namespace polywear::model
