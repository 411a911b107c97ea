/** @file
BRR wear function: wheel wear rate against the frictional work Tγ (N) in three regimes,
from British Rail Research (Pearce & Sherratt, Wear 144, 1991). Applied to the whole
patch with Tγ from the creep forces and creepages of the contact state. The numbers are
quoted widely but were not read in the primary paper, nor was the basis of the rate
(per metre rolled, or per metre and per mm² of contact); see README.md. **/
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

class BrrWear {
 public:
  explicit BrrWear(const nlohmann::json& p)
      : density_(p.at("density_kg_per_m3").get<double>()),
        include_spin_(p.at("include_spin").get<bool>()),
        per_area_(p.at("rate_basis").get<std::string>() == "ug_per_m_mm2") {
    law_.k1 = p.at("k1_per_N").get<double>();
    law_.k2 = p.at("k2").get<double>();
    law_.k3_slope = p.at("k3_slope_per_N").get<double>();
    law_.k3_offset = p.at("k3_offset").get<double>();
    law_.boundary_12 = p.at("mild_severe_boundary_N").get<double>();
    law_.boundary_23 = p.at("severe_catastrophic_boundary_N").get<double>();
    law_.checkBoundaries("mild_severe_boundary_N", "severe_catastrophic_boundary_N");
  }

  /** Wear rate (in the unit of rate_basis) for Tγ in N. Boundaries as quoted: mild
  below 100 N, severe from 100 N up to (not including) 200 N, catastrophic from 200 N.
  The quoted law is continuous at 100 N (0.25·100 = 25) and steps up from 25 to 84 at
  200 N; the step is kept: the rate still never falls as Tγ grows. **/
  double calcRate(double t_gamma_N) const { return law_.calc(t_gamma_N); }

  void evaluate(const WearInput& in, WearOutput& out) {
    out = WearOutput{};
    const ContactState& c = in.contact;
    if (!polywear::wear::isInContact(c)) return;
    const double rate = calcRate(polywear::wear::calcLawTGamma(c, include_spin_));
    const double area_mm2 = polywear::wear::calcContactArea(c) * polywear::wear::kMm2PerM2;
    const double ug_per_m = per_area_ ? rate * area_mm2 : rate;
    polywear::wear::setFromMassRate(ug_per_m * polywear::wear::kKgPerUg, density_, c, out);
  }

  bool wantsPatch() const { return false; }

 private:
  double density_;
  bool include_spin_;
  bool per_area_;
  polywear::wear::ThreeRegimeRate law_;
};

constexpr const char* kSchema = R"json({
  "type": "object",
  "properties": {
    "density_kg_per_m3": {"type": "number", "exclusiveMinimum": 0, "default": 7800, "unit": "kg/m^3",
      "description": "wheel steel density, turns the mass rate into a volume"},
    "include_spin": {"type": "boolean", "default": false, "description": "add |Mz phi| to T-gamma"},
    "rate_basis": {"type": "string", "enum": ["ug_per_m_mm2", "ug_per_m"], "default": "ug_per_m_mm2",
      "description": "unit of the rate: per metre rolled and mm^2 of contact (pi a b), or per metre rolled (unconfirmed in the source)"},
    "k1_per_N": {"type": "number", "minimum": 0, "default": 0.25, "unit": "rate/N",
      "description": "mild regime: rate = k1 * T-gamma"},
    "k2": {"type": "number", "minimum": 0, "default": 25.0, "unit": "rate",
      "description": "severe regime: constant rate"},
    "k3_slope_per_N": {"type": "number", "minimum": 0, "default": 1.19, "unit": "rate/N",
      "description": "catastrophic regime: rate = slope * T-gamma - offset"},
    "k3_offset": {"type": "number", "default": 154.0, "unit": "rate",
      "description": "offset subtracted in the catastrophic line"},
    "mild_severe_boundary_N": {"type": "number", "exclusiveMinimum": 0, "default": 100, "unit": "N",
      "description": "T-gamma where mild turns severe"},
    "severe_catastrophic_boundary_N": {"type": "number", "exclusiveMinimum": 0, "default": 200, "unit": "N",
      "description": "T-gamma where severe turns catastrophic"}
  }
})json";

}  // namespace

POLYWEAR_WEAR_PLUGIN(BrrWear, "brr", "1.0.0",
                     "BRR wear function: rate vs T-gamma, three regimes (Pearce & Sherratt 1991)",
                     kSchema)
