// The contact plug-ins through the plug-in host: the shared normal problem, the limits
// each model must reach (linear theory for small creepage, μN for large), symmetry,
// signs, the patch buffer, and no allocation in solve().
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "plugins/plugin_host.h"
#include "polywear/mechanics/fastsim.h"
#include "polywear/mechanics/hertz.h"
#include "polywear/mechanics/kalker.h"
#include "support/test_support.h"

// Counts allocations while `g_counting` is set; the plug-ins resolve operator new to
// this definition like every other library of the process. GCC cannot see that the
// replaced new and delete pair malloc with free and warns at every inlined delete.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace polywear {
namespace {

const char* const kModels[] = {"hertz_fastsim", "hertz_linear", "hertz_polach", "hertz_she"};

const PluginHost& host() {
  static const PluginHost h({test::buildDir() / "bin" / "plugins"});
  return h;
}

ContactHandle make(const std::string& name, Json params = Json::object()) {
  Json section = {{"plugin", name}, {"params", params}};
  Diagnostics diag;
  host().validateSection(PluginKind::Contact, section, "/contact", diag, SchemaContext{});
  diag.throwIfAny();
  return host().createContact(section);
}

/** The reference wheel on its rail: rolling radius 0.46 m, rail crown R300, 100 kN. **/
ContactInput referenceInput() {
  ContactInput in;
  in.material = {8.2e10, 0.28, 0.3};
  in.speed_m_s = 20.0;
  in.normal_force_N = 1e5;
  in.curvatures.wheel_rolling_1_per_m = 1.0 / 0.46;
  in.curvatures.rail_transverse_1_per_m = 1.0 / 0.3;
  return in;
}

ContactOutput solve(ContactHandle& c, const ContactInput& in, PatchBuffer* patch = nullptr) {
  ContactOutput out;
  c.check(c->solve(in, out, patch), "solve");
  return out;
}

TEST(ContactPlugins, AllFourAreFound) {
  for (const char* name : kModels)
    EXPECT_NE(host().find(PluginKind::Contact, name), nullptr) << name;
}

TEST(ContactPlugins, AModelCreatedWithoutParametersGetsItsSchemaDefaults) {
  // The plug-ins read their parameters without defaults of their own: the host fills in
  // those of the plug-in's schema, also for a section that was never validated.
  for (const char* name : kModels) {
    ContactHandle bare = host().createContact({{"plugin", name}});
    ContactHandle validated = make(name);
    ContactInput in = referenceInput();
    in.creepage.longitudinal = 1e-3;
    in.creepage.lateral = -5e-4;
    const ContactOutput a = solve(bare, in), b = solve(validated, in);
    EXPECT_EQ(a.force_longitudinal_N, b.force_longitudinal_N) << name;
    EXPECT_EQ(a.force_lateral_N, b.force_lateral_N) << name;
  }
}

TEST(ContactPlugins, SharedNormalProblem) {
  ContactInput in = referenceInput();
  const double E = mechanics::youngsModulus(in.material);
  const mechanics::HertzContact h = mechanics::calcHertzFromForce(in.curvatures, 1e5, E, 0.28);
  const mechanics::KalkerCoefficients k = mechanics::calcKalkerCoefficients(h.a_m, h.b_m, 0.28);
  for (const char* name : kModels) {
    ContactHandle c = make(name);
    const ContactOutput f = solve(c, in);
    EXPECT_NEAR(f.semi_axis_a_m, h.a_m, 1e-15) << name;
    EXPECT_NEAR(f.semi_axis_b_m, h.b_m, 1e-15) << name;
    EXPECT_NEAR(f.penetration_m, h.penetration_m, 1e-15) << name;
    EXPECT_NEAR(f.max_pressure_Pa, h.max_pressure_Pa, 1e-6) << name;
    EXPECT_EQ(f.c11, k.c11) << name;
    EXPECT_EQ(f.c22, k.c22) << name;
    EXPECT_EQ(f.c23, k.c23) << name;
    // The same contact from its penetration.
    ContactInput p = in;
    p.normal_input = NormalInput::Penetration;
    p.penetration_m = f.penetration_m;
    p.normal_force_N = 0.0;
    const ContactOutput g = solve(c, p);
    EXPECT_NEAR(g.normal_force_N, 1e5, 1e-9 * 1e5) << name;
    // Given semi-axes.
    ContactInput s = in;
    s.shape_input = ShapeInput::SemiAxes;
    s.semi_axis_a_m = h.a_m;
    s.semi_axis_b_m = h.b_m;
    const ContactOutput t = solve(c, s);
    EXPECT_NEAR(t.c11, k.c11, 1e-12) << name;
    EXPECT_NEAR(t.penetration_m, h.penetration_m, 1e-9 * h.penetration_m) << name;
  }
}

TEST(ContactPlugins, PenetrationWithSemiAxesIsRefusedWithAMessage) {
  ContactInput in = referenceInput();
  in.normal_input = NormalInput::Penetration;
  in.penetration_m = 1e-4;
  in.shape_input = ShapeInput::SemiAxes;
  in.semi_axis_a_m = 6e-3;
  in.semi_axis_b_m = 5e-3;
  for (const char* name : kModels) {
    ContactHandle c = make(name);
    ContactOutput out;
    EXPECT_FALSE(c->solve(in, out, nullptr)) << name;
    EXPECT_NE(
        std::string(c->lastError()).find("penetration_m cannot be combined with given semi-axes"),
        std::string::npos)
        << name << ": " << c->lastError();
  }
}

TEST(ContactPlugins, LinearTheoryForSmallCreepage) {
  // ξ, η of 1e-6 load the patch to ~1e-3 of μN: every model is in its linear range.
  // FASTSIM (default 20×20) is within its midpoint error, 0.2 %; SHE's cubic departs
  // from the line by β/3 ~ 1e-3; Polach's slope is (kA + kS)/2 of Kalker's, since
  // kA ε/(1 + (kA ε)²) + arctan(kS ε) → (kA + kS) ε where Kalker's line is 2ε.
  ContactInput in = referenceInput();
  in.creepage = {1e-6, -1e-6, 0.0};
  ContactHandle lin = make("hertz_linear");
  const ContactOutput ref = solve(lin, in);
  const double G = in.material.shear_modulus_Pa, ab = ref.semi_axis_a_m * ref.semi_axis_b_m;
  EXPECT_NEAR(ref.force_longitudinal_N, -G * ab * ref.c11 * 1e-6, 1e-9);
  EXPECT_NEAR(ref.force_lateral_N, G * ab * ref.c22 * 1e-6, 1e-9);
  EXPECT_EQ(ref.slip_area_fraction, 0.0);

  ContactHandle fs = make("hertz_fastsim");
  const ContactOutput f = solve(fs, in);
  EXPECT_NEAR(f.force_longitudinal_N / ref.force_longitudinal_N, 1.0, 2e-3);
  EXPECT_NEAR(f.force_lateral_N / ref.force_lateral_N, 1.0, 2e-3);

  ContactHandle she = make("hertz_she");
  const ContactOutput s = solve(she, in);
  EXPECT_NEAR(s.force_longitudinal_N / ref.force_longitudinal_N, 1.0, 2e-3);
  EXPECT_NEAR(s.force_lateral_N / ref.force_lateral_N, 1.0, 2e-3);

  // Polach's force follows the creepage direction with the combined coefficient
  // cjj = √((C11 ξ/s)² + (C22 η/s)²) (Polach 1999), so only one creepage at a time meets
  // Kalker's line, with slope (kA + kS)/2.
  ContactHandle pol = make("hertz_polach");
  const double slope = (1.0 + 0.4) / 2.0;
  for (const Creepage c : {Creepage{1e-6, 0.0, 0.0}, Creepage{0.0, -1e-6, 0.0}}) {
    in.creepage = c;
    const ContactOutput r = solve(lin, in), p = solve(pol, in);
    const double fr = std::hypot(r.force_longitudinal_N, r.force_lateral_N);
    EXPECT_NEAR(std::hypot(p.force_longitudinal_N, p.force_lateral_N) / fr, slope, 2e-3);
  }
  in.creepage = {1e-6, -1e-6, 0.0};
  const ContactOutput p = solve(pol, in);
  const double cjj = std::hypot(ref.c11, ref.c22) / std::sqrt(2.0);
  EXPECT_NEAR(p.force_longitudinal_N / (-slope * G * ab * cjj * 1e-6), 1.0, 2e-3);
  EXPECT_NEAR(p.force_lateral_N / (slope * G * ab * cjj * 1e-6), 1.0, 2e-3);
  in.creepage = {1e-6, -1e-6, 0.0};

  // Spin alone: the linear lateral force −G (ab)^1.5 C23 φ for FASTSIM, SHE and
  // Polach's spin term (which its reduction factors leave alone).
  in.creepage = {0.0, 0.0, 1e-4};
  const ContactOutput lspin = solve(lin, in);
  EXPECT_NEAR(lspin.force_lateral_N, -G * ab * std::sqrt(ab) * lspin.c23 * 1e-4, 1e-9);
  for (ContactHandle* c : {&fs, &she, &pol}) {
    const ContactOutput o = solve(*c, in);
    EXPECT_NEAR(o.force_lateral_N / lspin.force_lateral_N, 1.0, 3e-3) << c->info().name;
  }
}

TEST(ContactPlugins, SaturationAtMuN) {
  ContactInput in = referenceInput();
  const double muN = 0.3 * 1e5;
  for (const Creepage c : {Creepage{0.05, 0.0, 0.0}, Creepage{-0.02, 0.03, 0.0}}) {
    in.creepage = c;
    for (const char* name : {"hertz_fastsim", "hertz_linear", "hertz_she"}) {
      ContactHandle h = make(name);
      const ContactOutput o = solve(h, in);
      EXPECT_NEAR(std::hypot(o.force_longitudinal_N, o.force_lateral_N) / muN, 1.0, 1e-12) << name;
      EXPECT_EQ(o.slip_area_fraction, 1.0) << name;
    }
  }
}

/** Polach (1999, 2005): F = 2Qμ/π (kA ε/(1 + (kA ε)²) + arctan(kS ε)), ε = π G a b c11 ξ/(4Qμ)
for longitudinal creepage, μ = μ0 ((1 − A) e^(−B V ξ) + A). **/
double polachForce(const ContactOutput& o, double xi, double V, double kA, double kS, double A,
                   double B) {
  const double Q = o.normal_force_N, mu = 0.3 * ((1.0 - A) * std::exp(-B * V * xi) + A);
  const double eps = 3.14159265358979323846 * 8.2e10 * o.semi_axis_a_m * o.semi_axis_b_m * o.c11 *
                     xi / (4.0 * Q * mu);
  return 2.0 * Q * mu / 3.14159265358979323846 *
         (kA * eps / (1.0 + kA * kA * eps * eps) + std::atan(kS * eps));
}

TEST(ContactPlugins, PolachClosedFormAndSaturation) {
  ContactInput in = referenceInput();
  ContactHandle dflt = make("hertz_polach"),
                constant = make("hertz_polach", {{"friction_decay_B_s_per_m", 0.0}});
  for (const double xi : {1e-4, 2e-3, 0.05, 1.0}) {
    in.creepage = {xi, 0.0, 0.0};
    const ContactOutput d = solve(dflt, in), c = solve(constant, in);
    EXPECT_NEAR(-d.force_longitudinal_N / polachForce(d, xi, 20.0, 1.0, 0.4, 0.4, 0.6), 1.0, 1e-12)
        << xi;
    EXPECT_NEAR(-c.force_longitudinal_N / polachForce(c, xi, 20.0, 1.0, 0.4, 0.4, 0.0), 1.0, 1e-12)
        << xi;
  }
  // F/μN → 1 as 1 − 2(1/kS − 1/kA)/(π ε): at ξ = 1, ε ≈ 280 and the deficit is 0.34 %.
  in.creepage = {1.0, 0.0, 0.0};
  const ContactOutput c = solve(constant, in);
  EXPECT_GT(-c.force_longitudinal_N / (0.3 * 1e5), 0.995);
  EXPECT_LT(-c.force_longitudinal_N / (0.3 * 1e5), 1.0);
  EXPECT_GT(c.slip_area_fraction, 0.9999);
  // With falling friction the limit is μ0 (A + (1 − A) e^(−B V ξ)) N.
  const ContactOutput d = solve(dflt, in);
  const double mu = 0.3 * (0.4 + 0.6 * std::exp(-0.6 * 20.0 * 1.0));
  EXPECT_GT(-d.force_longitudinal_N / (mu * 1e5), 0.995);
  EXPECT_LT(-d.force_longitudinal_N / (mu * 1e5), 1.0);
}

TEST(ContactPlugins, SheFollowsTheCubic) {
  // β = 1.5: F/μN = 1.5 − 0.75 + 0.125 = 0.875; adhesion area (1 − β/3)² = 0.25.
  ContactInput in = referenceInput();
  ContactHandle lin = make("hertz_linear");
  in.creepage = {1e-3, 0.0, 0.0};
  const double per_creepage = -solve(lin, in).force_longitudinal_N / 1e-3;
  in.creepage = {1.5 * 0.3 * 1e5 / per_creepage, 0.0, 0.0};
  ContactHandle she = make("hertz_she");
  const ContactOutput s = solve(she, in);
  EXPECT_NEAR(-s.force_longitudinal_N / (0.3 * 1e5), 0.875, 1e-12);
  EXPECT_NEAR(s.slip_area_fraction, 0.75, 1e-12);
}

TEST(ContactPlugins, PureSpinGivesNoLongitudinalForce) {
  ContactInput in = referenceInput();
  in.creepage = {0.0, 0.0, 0.8};
  for (const char* name : kModels) {
    ContactHandle c = make(name);
    const ContactOutput o = solve(c, in);
    EXPECT_NEAR(o.force_longitudinal_N, 0.0, 1e-12 * 0.3 * 1e5) << name;
    EXPECT_LT(o.force_lateral_N, 0.0) << name;
  }
}

TEST(ContactPlugins, KalkerSignConvention) {
  ContactInput in = referenceInput();
  for (const char* name : kModels) {
    ContactHandle c = make(name);
    in.creepage = {2e-3, 0.0, 0.0};
    EXPECT_LT(solve(c, in).force_longitudinal_N, 0.0) << name;
    in.creepage = {0.0, 2e-3, 0.0};
    EXPECT_LT(solve(c, in).force_lateral_N, 0.0) << name;
    in.creepage = {-2e-3, -2e-3, 0.0};
    const ContactOutput o = solve(c, in);
    EXPECT_GT(o.force_longitudinal_N, 0.0) << name;
    EXPECT_GT(o.force_lateral_N, 0.0) << name;
  }
}

TEST(ContactPlugins, FrictionalPowerOfModelsWithoutFields) {
  ContactInput in = referenceInput();
  in.creepage = {1e-3, -4e-4, 0.2};
  for (const char* name : {"hertz_linear", "hertz_she", "hertz_polach"}) {
    ContactHandle c = make(name);
    const ContactOutput o = solve(c, in);
    double p = std::abs(o.force_longitudinal_N * 1e-3) + std::abs(o.force_lateral_N * 4e-4);
    if (!std::isnan(o.spin_moment_Nm)) p += std::abs(o.spin_moment_Nm * 0.2);
    EXPECT_NEAR(o.frictional_power_W, p * 20.0, 1e-9 * p * 20.0) << name;
    EXPECT_EQ(o.has_patch, 0u) << name;
    EXPECT_EQ(c->patchCapacity(), 0u) << name;
  }
  ContactHandle pol = make("hertz_polach");
  EXPECT_TRUE(std::isnan(solve(pol, in).spin_moment_Nm)) << "Polach's method has no spin moment";
}

TEST(ContactPlugins, FastsimFillsThePatch) {
  ContactHandle c = make("hertz_fastsim", {{"nx", 16}, {"ny", 12}});
  ASSERT_EQ(c->patchCapacity(), 16u * 12u);
  std::vector<PatchElement> storage(c->patchCapacity());
  PatchBuffer buf{storage.data(), storage.size(), 0, 0, 0};
  ContactInput in = referenceInput();
  in.creepage = {1e-3, 0.0, 0.3};
  const ContactOutput o = solve(c, in, &buf);
  EXPECT_EQ(o.has_patch, 1u);
  EXPECT_EQ(buf.count, storage.size());
  double N = 0.0, P = 0.0;
  for (const PatchElement& e : storage) {
    N += e.pressure_Pa * e.area_m2;
    P -= (e.traction_x_Pa * e.slip_velocity_x_m_s + e.traction_y_Pa * e.slip_velocity_y_m_s) *
         e.area_m2;
  }
  EXPECT_NEAR(N, 1e5, 1e-7);
  EXPECT_NEAR(P, o.frictional_power_W, 1e-9 * o.frictional_power_W);
  EXPECT_EQ(solve(c, in, nullptr).has_patch, 0u);
  PatchBuffer small{storage.data(), 10, 0, 0, 0};
  ContactOutput out;
  EXPECT_FALSE(c->solve(in, out, &small));
  EXPECT_NE(std::string(c->lastError()).find("patch buffer holds 10 elements"), std::string::npos);
}

TEST(ContactPlugins, PolachRefusesKsAboveKa) {
  try {
    make("hertz_polach", {{"k_A", 0.3}, {"k_S", 0.5}});
    FAIL() << "k_S > k_A accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("k_S must be <= k_A"), std::string::npos) << e.what();
  }
}

TEST(ContactPlugins, CachedShapeDoesNotLeakBetweenContacts) {
  ContactInput a = referenceInput(), b = referenceInput();
  b.curvatures.rail_transverse_1_per_m = 1.0 / 0.08;
  a.creepage = b.creepage = {1e-3, 2e-4, 0.5};
  for (const char* name : kModels) {
    ContactHandle shared = make(name), fresh_a = make(name), fresh_b = make(name);
    const ContactOutput ra = solve(fresh_a, a), rb = solve(fresh_b, b);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(solve(shared, a).force_lateral_N, ra.force_lateral_N) << name;
      EXPECT_EQ(solve(shared, b).force_lateral_N, rb.force_lateral_N) << name;
    }
  }
}

TEST(ContactPlugins, ZeroLoadGivesZeroForces) {
  // Contact loss in the dynamics: N = 0 (or δ = 0) must give zero forces, not an error.
  ContactInput in = referenceInput();
  in.creepage = {1e-3, -1e-3, 0.5};
  std::vector<PatchElement> storage(400);
  for (const char* name : kModels) {
    ContactHandle c = make(name);
    for (const NormalInput mode : {NormalInput::Force, NormalInput::Penetration}) {
      in.normal_input = mode;
      in.normal_force_N = 0.0;
      in.penetration_m = 0.0;
      PatchBuffer buf{storage.data(), storage.size(), 0, 0, 0};
      const ContactOutput o = solve(c, in, c->patchCapacity() ? &buf : nullptr);
      EXPECT_EQ(o.normal_force_N, 0.0) << name;
      EXPECT_EQ(o.force_longitudinal_N, 0.0) << name;
      EXPECT_EQ(o.force_lateral_N, 0.0) << name;
      EXPECT_EQ(o.frictional_power_W, 0.0) << name;
      EXPECT_EQ(o.has_patch, 0u) << name;
      EXPECT_GT(o.c11, 0.0) << name << ": the coefficients follow from the shape alone";
    }
  }
}

TEST(ContactPlugins, SolveDoesNotAllocate) {
  std::vector<ContactHandle> models;
  g_allocations = 0;
  g_counting = true;
  for (const char* name : kModels) models.push_back(make(name));
  g_counting = false;
  ASSERT_GT(g_allocations.load(), 0) << "the counter must see the plug-ins' own allocations";
  std::vector<PatchElement> storage(models[0]->patchCapacity());
  PatchBuffer buf{storage.data(), storage.size(), 0, 0, 0};
  ContactInput in = referenceInput();
  ContactOutput out;
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 200; ++i) {
    in.creepage = {1e-3 * (i % 7), -2e-4 * (i % 3), 0.1 * (i % 5)};
    in.curvatures.rail_transverse_1_per_m = 1.0 / (0.3 + 0.01 * (i % 4));
    for (ContactHandle& m : models) m->solve(in, out, m->patchCapacity() ? &buf : nullptr);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

}  // namespace
}  // namespace polywear
