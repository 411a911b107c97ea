/** @file
The arithmetic every wear law shares, part of the plug-in SDK: the frictional work Tγ
with or without the spin term, the check that there is a contact to wear, the common
wear index Tγ/(π a b), and the one place where a mass or volume removed per metre rolled
becomes the depth of the tread strip passing the patch (volume per metre rolled over the
patch width 2b, docs/METHOD.md §3 step 2), plus the unit constants of the twin-disc laws.
Header only: a plug-in that includes it links nothing more.

A law whose mass loss per metre rolled is a function of Tγ (and of the contact) derives
from TGammaLaw and writes only that function (plugins/templates/my_wear_model); other
laws call the functions below themselves (plugins/wear/kth works on the patch). Errors are thrown as
std::invalid_argument; the plug-in adapter (plugin_support.h) reports them with the plug-in's name.
**/
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "polywear/values.h"

namespace polywear::wear {

inline constexpr double kPi = 3.14159265358979323846;

/** |force · creepage|, zero when the creepage is zero whatever the force: a contact
model writes NaN for what it does not compute (values.h), and a term without creepage
does no work. **/
inline double calcWorkTerm(double force, double creepage) {
  return creepage == 0.0 ? 0.0 : std::abs(force * creepage);
}

/** Frictional work per metre rolled, Tγ = |Fx ξ| + |Fy η| (+ |Mz φ|), in N (= J/m).
Forces and creepages are those of the contact state (Kalker's convention), so every
term is a product of a force and the creepage it opposes. NaN when a term with
non-zero creepage has no force from the contact model. **/
inline double calcTGamma(const ContactState& c, bool include_spin) {
  double t = calcWorkTerm(c.force_longitudinal_N, c.creepage.longitudinal) +
             calcWorkTerm(c.force_lateral_N, c.creepage.lateral);
  if (include_spin) t += calcWorkTerm(c.spin_moment_Nm, c.creepage.spin_1_per_m);
  return t;
}

/** Tγ for a wear law, which cannot do without it: an error naming the missing force
when the contact model did not compute one whose creepage is non-zero. **/
inline double calcLawTGamma(const ContactState& c, bool include_spin) {
  const double t = calcTGamma(c, include_spin);
  if (std::isfinite(t)) return t;
  std::ostringstream os;
  os << "T-gamma is not finite: the contact model gave Fx = " << c.force_longitudinal_N
     << " N, Fy = " << c.force_lateral_N << " N, Mz = " << c.spin_moment_Nm
     << " N m for creepages xi = " << c.creepage.longitudinal << ", eta = " << c.creepage.lateral
     << ", phi = " << c.creepage.spin_1_per_m << " 1/m";
  if (include_spin && !std::isfinite(c.spin_moment_Nm))
    os << " (this contact model computes no spin moment: set include_spin to false)";
  throw std::invalid_argument(os.str());
}

/** Area of the Hertzian ellipse, π a b. **/
inline double calcContactArea(const ContactState& c) {
  return kPi * c.semi_axis_a_m * c.semi_axis_b_m;
}

/** True when there is a contact to wear: N > 0. A state with N > 0 must have a
patch (a, b > 0) and, for the laws that need it, a rolling speed; anything else is an
error of the caller and is reported, not turned into zero wear. **/
inline bool isInContact(const ContactState& c) {
  if (!std::isfinite(c.normal_force_N)) throw std::invalid_argument("normal force is not finite");
  if (c.normal_force_N <= 0.0) return false;
  if (!(c.semi_axis_a_m > 0.0) || !(c.semi_axis_b_m > 0.0) || !std::isfinite(c.semi_axis_a_m) ||
      !std::isfinite(c.semi_axis_b_m)) {
    std::ostringstream os;
    os << "contact with N = " << c.normal_force_N
       << " N needs semi-axes a, b > 0, got a = " << c.semi_axis_a_m
       << " m, b = " << c.semi_axis_b_m << " m";
    throw std::invalid_argument(os.str());
  }
  return true;
}

inline void requireSpeed(const ContactState& c) {
  if (!(c.speed_m_s > 0.0) || !std::isfinite(c.speed_m_s)) {
    std::ostringstream os;
    os << "rolling speed must be > 0 m/s, got " << c.speed_m_s;
    throw std::invalid_argument(os.str());
  }
}

/** The common wear index of WearOutput: Tγ (spin counted) / (π a b), in N/m²; NaN
when the contact model did not compute a force or moment whose creepage is non-zero. **/
inline double calcWearIndex(const ContactState& c) {
  return calcTGamma(c, true) / calcContactArea(c);
}

/** Fills the output from the wheel volume removed per metre rolled (m³/m): mass rate
ρ·V', depth V' / (2b). **/
inline void setFromVolumeRate(double volume_m3_per_m, double density_kg_per_m3,
                              const ContactState& c, WearOutput& out) {
  out.mass_rate_kg_per_m = density_kg_per_m3 * volume_m3_per_m;
  out.depth_m = volume_m3_per_m / (2.0 * c.semi_axis_b_m);
  out.index_N_per_m2 = calcWearIndex(c);
}

/** Fills the output from the wheel mass removed per metre rolled (kg/m). **/
inline void setFromMassRate(double mass_kg_per_m, double density_kg_per_m3, const ContactState& c,
                            WearOutput& out) {
  setFromVolumeRate(mass_kg_per_m / density_kg_per_m3, density_kg_per_m3, c, out);
}

/** A wear rate in three regimes against a load measure x (Tγ, or Tγ/A): k1·x below the
first boundary (mild), k2 from there to the second boundary (severe), and the line
max(0, k3_slope·x − k3_offset) above it (catastrophic). The published laws differ in
whether the severe regime includes its upper boundary, and a plug-in may keep the
catastrophic rate from falling below k2; both are members. **/
struct ThreeRegimeRate {
  double k1 = 0.0, k2 = 0.0, k3_slope = 0.0, k3_offset = 0.0;
  double boundary_12 = 0.0, boundary_23 = 0.0;
  bool severe_includes_boundary_23 = false;
  bool catastrophic_at_least_k2 = false;

  /** Throws unless boundary_12 < boundary_23; the names are the plug-in's keys. **/
  void checkBoundaries(const char* key_12, const char* key_23) const {
    if (boundary_12 < boundary_23) return;
    std::ostringstream os;
    os << key_23 << " (" << boundary_23 << ") must be greater than " << key_12 << " ("
       << boundary_12 << ")";
    throw std::invalid_argument(os.str());
  }

  double calc(double x) const {
    if (x < boundary_12) return k1 * x;
    if (x < boundary_23 || (severe_includes_boundary_23 && x == boundary_23)) return k2;
    const double line = std::max(0.0, k3_slope * x - k3_offset);
    return catastrophic_at_least_k2 ? std::max(k2, line) : line;
  }
};

/** Unit conversions of the twin-disc laws, which are published in µg and mm². **/
inline constexpr double kKgPerUg = 1.0e-9;
inline constexpr double kMm2PerM2 = 1.0e6;

/** The frame of a wear law written as a mass rate against Tγ (CRTP): Law derives as
`class Law : public TGammaLaw<Law>` and has
`double calcMassRate(double t_gamma_N, const ContactState& c) const`, the wheel mass
removed per metre rolled in kg/m. TGammaLaw reads the parameters `density_kg_per_m3`
(> 0) and `include_spin` (boolean), which the law's schema must declare, checks the
contact, computes Tγ and fills the output (depth over 2b, mass rate, wear index). **/
template <class Law>
class TGammaLaw {
 public:
  explicit TGammaLaw(const nlohmann::json& params)
      : density_kg_per_m3_(params.at("density_kg_per_m3").get<double>()),
        include_spin_(params.at("include_spin").get<bool>()) {}

  void evaluate(const WearInput& in, WearOutput& out) const {
    out = WearOutput{};
    if (!isInContact(in.contact)) return;
    const double t_gamma = calcLawTGamma(in.contact, include_spin_);
    const double mass = static_cast<const Law&>(*this).calcMassRate(t_gamma, in.contact);
    setFromMassRate(mass, density_kg_per_m3_, in.contact, out);
  }
  bool wantsPatch() const { return false; }

 private:
  double density_kg_per_m3_;
  bool include_spin_;
};

}  // namespace polywear::wear
