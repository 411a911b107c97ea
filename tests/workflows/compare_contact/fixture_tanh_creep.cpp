// A contact model of a user's own, built apart from the program as a test input and
// loaded from a plug-in path: Hertz normal contact (the shared mechanics) and Kalker's
// linear forces saturated by tanh, F = μN tanh(|F_lin| / μN) along F_lin, the spin moment
// scaled alike. Its answers are known in closed form: Kalker's slope at small creepage
// (tanh x / x = 1 − x²/3 + …) and μN in full slip.
#include <cmath>

#include "polywear/mechanics/kalker.h"
#include "polywear/mechanics/normal_contact.h"
#include "polywear/plugin_support.h"

namespace {

using namespace polywear;

class FixtureTanhCreep {
 public:
  explicit FixtureTanhCreep(const nlohmann::json&) {}
  void solve(const ContactInput& in, ContactOutput& out, PatchBuffer*) {
    const mechanics::NormalContact& n = normal_.solve(in);
    mechanics::fillNormalOutput(n, out);
    const Creepage& c = in.creepage;
    const mechanics::LinearCreepForces f = mechanics::calcLinearCreepForces(
        n.kalker, n.hertz.a_m, n.hertz.b_m, in.material.shear_modulus_Pa, c.longitudinal, c.lateral,
        c.spin_1_per_m);
    const double limit = in.material.friction_coefficient * n.hertz.normal_force_N;
    const double linear = std::hypot(f.force_longitudinal_N, f.force_lateral_N);
    const double scale = linear > 0.0 && limit > 0.0 ? limit * std::tanh(linear / limit) / linear
                                                     : (linear > 0.0 ? 0.0 : 1.0);
    out.force_longitudinal_N = scale * f.force_longitudinal_N;
    out.force_lateral_N = scale * f.force_lateral_N;
    out.spin_moment_Nm = scale * f.spin_moment_Nm;
    out.slip_area_fraction = limit > 0.0 ? std::tanh(linear / limit) : 1.0;
    out.frictional_power_W = mechanics::calcCreepPower(out, c, in.speed_m_s);
  }
  std::size_t patchCapacity() const { return 0; }

 private:
  mechanics::NormalContactSolver normal_;
};

}  // namespace

POLYWEAR_CONTACT_PLUGIN(FixtureTanhCreep, "fixture_tanh_creep", "1.0.0",
                        "test double: Hertz + Kalker's linear forces saturated by tanh",
                        R"({"type": "object", "properties": {}})")
