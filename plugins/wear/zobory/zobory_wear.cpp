/** @file
Zobory's wear model (Zobory, Vehicle System Dynamics 28, 1997): the rate of the depth
worn off the wheel is proportional to the frictional power density in the patch,

    dz/dt = (k_E / ρ) · |τ · s|,

with τ the tangential traction, s the local slip velocity, k_E the mass worn off per
unit of frictional work and ρ the wheel density. A tread element crossing a patch element
of length dx spends dx/V in it; its depth is the sum along its strip, and the reported
depth the average over the width 2b. Only elements that slip do frictional work (s = 0
in adhesion); the slip velocity decides, not the element's slip flag. Without patch fields, the
integral of |τ·s| over the patch is the rigid-slip power Tγ·V (steady rolling), so the volume per
metre rolled is k_E Tγ / ρ. The exact coefficient of the primary paper was not read; see README.md.
**/
#include <polywear/plugin_support.h>
#include <polywear/wear_support.h>

#include <cmath>

namespace {

using polywear::ContactState;
using polywear::PatchBuffer;
using polywear::PatchElement;
using polywear::WearInput;
using polywear::WearOutput;

class ZoboryWear {
 public:
  explicit ZoboryWear(const nlohmann::json& p)
      : density_(p.at("density_kg_per_m3").get<double>()),
        k_energy_(p.at("energy_wear_coefficient_kg_per_J").get<double>()),
        include_spin_(p.at("include_spin").get<bool>()),
        use_patch_(p.at("use_patch").get<bool>()) {}

  void evaluate(const WearInput& in, WearOutput& out) {
    out = WearOutput{};
    const ContactState& c = in.contact;
    if (!polywear::wear::isInContact(c)) return;
    const PatchBuffer* patch = in.patch;
    double frictional_work_J_per_m = 0.0;  // per metre rolled
    if (use_patch_ && patch != nullptr && patch->elements != nullptr && patch->count > 0) {
      polywear::wear::requireSpeed(c);
      double power_W = 0.0;
      for (std::size_t i = 0; i < patch->count; ++i) {
        const PatchElement& e = patch->elements[i];
        power_W += std::abs(e.traction_x_Pa * e.slip_velocity_x_m_s +
                            e.traction_y_Pa * e.slip_velocity_y_m_s) *
                   e.area_m2;
      }
      frictional_work_J_per_m = power_W / c.speed_m_s;
    } else {
      frictional_work_J_per_m = polywear::wear::calcLawTGamma(c, include_spin_);
    }
    polywear::wear::setFromMassRate(k_energy_ * frictional_work_J_per_m, density_, c, out);
  }

  bool wantsPatch() const { return use_patch_; }

 private:
  double density_;
  double k_energy_;
  bool include_spin_;
  bool use_patch_;
};

constexpr const char* kSchema = R"json({
  "type": "object",
  "properties": {
    "density_kg_per_m3": {"type": "number", "exclusiveMinimum": 0, "default": 7800, "unit": "kg/m^3",
      "description": "wheel steel density, turns the mass rate into a volume"},
    "energy_wear_coefficient_kg_per_J": {"type": "number", "exclusiveMinimum": 0, "default": 5.3e-9,
      "unit": "kg/J", "description": "wheel mass worn off per joule of frictional work (assumed: equals the USFD mild slope)"},
    "include_spin": {"type": "boolean", "default": true,
      "description": "without patch fields: count the spin power |Mz phi| in T-gamma"},
    "use_patch": {"type": "boolean", "default": true,
      "description": "use the local traction and slip of the patch when the contact model has them"}
  }
})json";

}  // namespace

POLYWEAR_WEAR_PLUGIN(
    ZoboryWear, "zobory", "1.0.0",
    "Zobory: wear depth rate proportional to the frictional power density (Zobory 1997)", kSchema)
