// Test double of a contact model for the dynamics tests: Hertz normal contact (the
// shared mechanics) and linear creep forces with constant coefficients, unsaturated.
// The dynamics tests check the multibody side; the contact plug-ins have their own tests.
#include <cmath>

#include "polywear/mechanics/hertz.h"
#include "polywear/plugin_support.h"

namespace {

class FixtureHertzLinear {
 public:
  explicit FixtureHertzLinear(const nlohmann::json& p)
      : c11_(p.value("c11", 4.2)), c22_(p.value("c22", 3.7)), c23_(p.value("c23", 1.5)) {}
  void solve(const polywear::ContactInput& in, polywear::ContactOutput& out,
             polywear::PatchBuffer*) {
    namespace m = polywear::mechanics;
    const double E = m::youngsModulus(in.material);
    const m::HertzContact h =
        in.normal_input == polywear::NormalInput::Force
            ? m::calcHertzFromForce(in.curvatures, in.normal_force_N, E, in.material.poisson_ratio)
            : m::calcHertzFromPenetration(in.curvatures, in.penetration_m, E,
                                          in.material.poisson_ratio);
    out = polywear::ContactOutput{};
    out.normal_force_N = h.normal_force_N;
    out.penetration_m = h.penetration_m;
    out.semi_axis_a_m = h.a_m;
    out.semi_axis_b_m = h.b_m;
    out.max_pressure_Pa = h.max_pressure_Pa;
    const double G = in.material.shear_modulus_Pa, ab = h.a_m * h.b_m;
    out.force_longitudinal_N = -G * ab * c11_ * in.creepage.longitudinal;
    out.force_lateral_N = -G * ab * c22_ * in.creepage.lateral -
                          G * std::pow(ab, 1.5) * c23_ * in.creepage.spin_1_per_m;
    out.spin_moment_Nm = G * std::pow(ab, 1.5) * c23_ * in.creepage.lateral;
    out.c11 = c11_;
    out.c22 = c22_;
    out.c23 = c23_;
  }
  std::size_t patchCapacity() const { return 0; }

 private:
  double c11_, c22_, c23_;
};

}  // namespace

POLYWEAR_CONTACT_PLUGIN(
    FixtureHertzLinear, "fixture_hertz_linear", "1.0.0",
    "test double: Hertz normal, linear creep with constant coefficients",
    R"({"type": "object", "properties": {"c11": {"type": "number", "default": 4.2},
                            "c22": {"type": "number", "default": 3.7}, "c23": {"type": "number", "default": 1.5}}})")
