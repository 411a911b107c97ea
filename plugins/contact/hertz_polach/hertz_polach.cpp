/** Contact plug-in `hertz_polach`: Hertz normal contact and Polach's method for the
creep forces including spin (Polach 1999, VSD 33 suppl., 728–739), with the reduction
factors and the slip-velocity dependent friction of Polach (2005, Wear 258, 992–1000). **/
#include <polywear/mechanics/normal_contact.h>
#include <polywear/plugin_support.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace {

using namespace polywear;

constexpr double kPi = 3.14159265358979323846;

constexpr const char* kSchema = R"json({
  "type": "object",
  "properties": {
    "k_A": {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "default": 1.0,
            "description": "reduction factor of the tangential stiffness in the adhesion area (dimensionless; Polach 2005, dry: 1.0)"},
    "k_S": {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "default": 0.4,
            "description": "reduction factor in the slip area, k_S <= k_A (dimensionless; Polach 2005, dry: 0.4)"},
    "friction_ratio_A": {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "default": 0.4,
                         "description": "A = mu_infinity / mu_0, friction at infinite slip velocity over the case's friction coefficient (dimensionless; Polach 2005, dry: 0.4)"},
    "friction_decay_B_s_per_m": {"type": "number", "minimum": 0, "default": 0.6, "unit": "s/m",
                                 "description": "B, exponential decrease of friction with the slip velocity; 0 keeps friction constant (Polach 2005, dry: 0.6)"}
  }
})json";

class HertzPolach {
 public:
  explicit HertzPolach(const nlohmann::json& p)
      : k_a_(p.at("k_A").get<double>()),
        k_s_(p.at("k_S").get<double>()),
        ratio_a_(p.at("friction_ratio_A").get<double>()),
        decay_b_(p.at("friction_decay_B_s_per_m").get<double>()) {
    if (k_s_ > k_a_) {
      std::ostringstream os;
      os << "k_S must be <= k_A (Polach 2005: k_S <= k_A <= 1), got k_S = " << k_s_
         << ", k_A = " << k_a_;
      throw std::invalid_argument(os.str());
    }
  }

  void solve(const ContactInput& in, ContactOutput& out, PatchBuffer*) {
    const mechanics::NormalContact& n = normal_.solve(in);
    mechanics::fillNormalOutput(n, out);
    // Polach's method gives no spin moment.
    out.spin_moment_Nm = std::numeric_limits<double>::quiet_NaN();
    const double Q = n.hertz.normal_force_N, a = n.hertz.a_m, b = n.hertz.b_m;
    const double G = in.material.shear_modulus_Pa;
    const double sx = in.creepage.longitudinal, sy = in.creepage.lateral,
                 psi = in.creepage.spin_1_per_m;
    // Polach (1999): spin adds ψa to the lateral creepage where that increases it.
    const double syc = std::abs(sy + psi * a) > std::abs(sy) ? sy + psi * a : sy;
    const double sc = std::hypot(sx, syc);
    if (Q <= 0.0 || sc == 0.0) return;
    // Polach (2005): μ = μ0 ((1 − A) e^(−B w) + A), w = V s_C the slip velocity.
    const double mu0 = in.material.friction_coefficient;
    const double mu = mu0 * ((1.0 - ratio_a_) * std::exp(-decay_b_ * in.speed_m_s * sc) + ratio_a_);
    if (mu <= 0.0) {
      out.slip_area_fraction = 1.0;
      return;
    }
    const double s = std::hypot(sx, sy);
    // Polach (1999): the Kalker coefficient of the direction of the creepage.
    const double cjj = s > 0.0 ? std::hypot(n.kalker.c11 * sx / s, n.kalker.c22 * sy / s) : 0.0;
    // Gradient of the tangential stress in the adhesion area (Polach 1999, with
    // C = 3 G cjj / (8a)): ε = π G a b cjj s_C / (4 Q μ).
    const double eps = kPi * G * a * b * cjj * sc / (4.0 * Q * mu);
    // Polach (2005): F = 2Qμ/π (kA ε/(1 + (kA ε)²) + arctan(kS ε)); kA = kS = 1 is
    // Polach (1999).
    const double ka_eps = k_a_ * eps;
    const double F =
        2.0 * Q * mu / kPi * (ka_eps / (1.0 + ka_eps * ka_eps) + std::atan(k_s_ * eps));
    // Lateral force of spin (Polach 1999), left unreduced by kA, kS.
    const double ks = 1.0 + 6.3 * (1.0 - std::exp(-a / b));
    const double eps_m =
        8.0 / 3.0 * G * b * std::sqrt(a * b) / (Q * mu) * n.kalker.c23 * std::abs(syc) / ks;
    const double delta = (eps_m * eps_m - 1.0) / (eps_m * eps_m + 1.0);
    const double km =
        std::abs(eps_m) * (delta * delta * delta / 3.0 - delta * delta / 2.0 + 1.0 / 6.0) -
        std::sqrt(std::pow(1.0 - delta * delta, 3.0)) / 3.0;
    const double fys = 9.0 / 16.0 * a * Q * mu * km * ks * psi / sc;
    // Kalker's sign convention: Polach writes the forces with the opposite sign.
    out.force_longitudinal_N = -F * sx / sc;
    out.force_lateral_N = -F * sy / sc + fys;
    // The adhesion area ends where the stress, growing with gradient kA ε from the
    // leading edge, meets the elliptic bound: a fraction 1/(1 + (kA ε)²) of each strip.
    out.slip_area_fraction = ka_eps * ka_eps / (1.0 + ka_eps * ka_eps);
    out.frictional_power_W = mechanics::calcCreepPower(out, in.creepage, in.speed_m_s);
  }

  std::size_t patchCapacity() const { return 0; }

 private:
  double k_a_, k_s_, ratio_a_, decay_b_;
  mechanics::NormalContactSolver normal_;
};

}  // namespace

POLYWEAR_CONTACT_PLUGIN(HertzPolach, "hertz_polach", "1.0.0",
                        "Hertz + Polach's method with spin (1999) and falling friction (2005)",
                        kSchema)
