/** @file
USFD wear function: wheel wear rate against the wear index Tγ/A in three regimes, from
twin-disc tests of R8T wheel steel against UIC60 900A rail (Lewis & Dwyer-Joyce,
Proc. IMechE J 218, 2004; used as a wheel wear model by Braghin, Lewis, Dwyer-Joyce &
Bruni, Wear 261, 2006). Applied here to the whole patch: A = π a b, Tγ from the creep
forces and creepages of the contact state. See README.md for the sources, what was
verified and the policy at the K2/K3 boundary. **/
#include <polywear/plugin_support.h>
#include <polywear/wear_support.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

namespace {

using polywear::ContactState;
using polywear::WearInput;
using polywear::WearOutput;

class UsfdWear {
 public:
  explicit UsfdWear(const nlohmann::json& p)
      : density_(p.at("density_kg_per_m3").get<double>()),
        include_spin_(p.at("include_spin").get<bool>()) {
    law_.k1 = p.at("k1_ug_per_N_m").get<double>();
    law_.k2 = p.at("k2_ug_per_m_mm2").get<double>();
    law_.k3_slope = p.at("k3_slope_ug_per_N_m").get<double>();
    law_.k3_offset = p.at("k3_offset_ug_per_m_mm2").get<double>();
    law_.boundary_12 = p.at("mild_severe_boundary_N_per_mm2").get<double>();
    law_.boundary_23 = p.at("severe_catastrophic_boundary_N_per_mm2").get<double>();
    law_.severe_includes_boundary_23 = true;
    // The published K3 line starts near zero at 77.2 N/mm² and reaches K2 only at
    // ≈ 78.1 N/mm²; a wear rate that falls by orders of magnitude as the regime turns
    // catastrophic is not physical, so by default the rate never drops below K2.
    law_.catastrophic_at_least_k2 = p.at("catastrophic_policy").get<std::string>() == "continuous";
    law_.checkBoundaries("mild_severe_boundary_N_per_mm2",
                         "severe_catastrophic_boundary_N_per_mm2");
  }

  /** Wear rate in µg per metre rolled per mm² of contact, for Tγ/A in N/mm². Regimes as
  published: mild below the first boundary, severe from it up to and including the
  second, catastrophic above. **/
  double calcRate(double t_gamma_per_area_N_per_mm2) const {
    return law_.calc(t_gamma_per_area_N_per_mm2);
  }

  void evaluate(const WearInput& in, WearOutput& out) {
    out = WearOutput{};
    const ContactState& c = in.contact;
    if (!polywear::wear::isInContact(c)) return;
    const double area_mm2 = polywear::wear::calcContactArea(c) * polywear::wear::kMm2PerM2;
    const double t_gamma = polywear::wear::calcLawTGamma(c, include_spin_);
    const double rate = calcRate(t_gamma / area_mm2);
    const double mass_kg_per_m = rate * area_mm2 * polywear::wear::kKgPerUg;
    polywear::wear::setFromMassRate(mass_kg_per_m, density_, c, out);
  }

  bool wantsPatch() const { return false; }

 private:
  double density_;
  bool include_spin_;
  polywear::wear::ThreeRegimeRate law_;
};

constexpr const char* kSchema = R"json({
  "type": "object",
  "properties": {
    "density_kg_per_m3": {"type": "number", "exclusiveMinimum": 0, "default": 7800, "unit": "kg/m^3",
      "description": "wheel steel density, turns the mass rate into a volume"},
    "include_spin": {"type": "boolean", "default": false,
      "description": "add |Mz phi| to T-gamma (the twin-disc law has no spin)"},
    "k1_ug_per_N_m": {"type": "number", "minimum": 0, "default": 5.3, "unit": "ug/(N m)",
      "description": "K1 mild regime: rate = K1 * T-gamma/A (Lewis & Dwyer-Joyce 2004)"},
    "k2_ug_per_m_mm2": {"type": "number", "minimum": 0, "default": 55.0, "unit": "ug/(m mm^2)",
      "description": "K2 severe regime: constant rate"},
    "k3_slope_ug_per_N_m": {"type": "number", "minimum": 0, "default": 61.9, "unit": "ug/(N m)",
      "description": "K3 catastrophic regime: rate = slope * T-gamma/A - offset"},
    "k3_offset_ug_per_m_mm2": {"type": "number", "default": 4778.7, "unit": "ug/(m mm^2)",
      "description": "offset subtracted in the K3 line"},
    "mild_severe_boundary_N_per_mm2": {"type": "number", "exclusiveMinimum": 0, "default": 10.4,
      "unit": "N/mm^2", "description": "T-gamma/A where mild turns severe"},
    "severe_catastrophic_boundary_N_per_mm2": {"type": "number", "exclusiveMinimum": 0, "default": 77.2,
      "unit": "N/mm^2", "description": "T-gamma/A where severe turns catastrophic"},
    "catastrophic_policy": {"type": "string", "enum": ["continuous", "as_published"], "default": "continuous",
      "description": "continuous: rate = max(K2, K3 line) above the boundary; as_published: the K3 line (>= 0)"}
  }
})json";

}  // namespace

POLYWEAR_WEAR_PLUGIN(
    UsfdWear, "usfd", "1.0.0",
    "USFD wear function: rate vs T-gamma/A, three regimes (Lewis & Dwyer-Joyce 2004)", kSchema)
