/** @file
A template wear plug-in: a linear law in the wear index, the wheel losing
`coefficient_ug_per_N_m` micrograms per metre rolled and per mm² of contact for each
N/mm² of Tγ/A (the form of the mild regime of the USFD law, Lewis & Dwyer-Joyce 2004).
Per metre rolled that is coefficient · Tγ µg: the contact area cancels. Replace the law
in calcMassRate(), the parameters in kSchema and the names in the last line; the
contact check, Tγ (with or without spin) and mass → depth over 2b are done by
polywear::wear::TGammaLaw (polywear/wear_support.h). **/
#include <polywear/plugin_support.h>
#include <polywear/wear_support.h>

class MyWearModel : public polywear::wear::TGammaLaw<MyWearModel> {
 public:
  explicit MyWearModel(const nlohmann::json& p)
      : TGammaLaw(p), k_(p.at("coefficient_ug_per_N_m").get<double>()) {}
  /** Wheel mass removed per metre rolled, kg/m, for the frictional work Tγ in N. **/
  double calcMassRate(double t_gamma_N, const polywear::ContactState&) const {
    return k_ * t_gamma_N * polywear::wear::kKgPerUg;
  }

 private:
  double k_;
};

/** Every parameter: type, default, range, unit, description. Units also in the name.
TGammaLaw reads density_kg_per_m3 and include_spin. **/
constexpr const char* kSchema = R"json({
  "type": "object",
  "properties": {
    "coefficient_ug_per_N_m": {"type": "number", "minimum": 0, "default": 5.3, "unit": "ug/(N m)",
      "description": "wear rate per unit of T-gamma/A"},
    "density_kg_per_m3": {"type": "number", "exclusiveMinimum": 0, "default": 7800, "unit": "kg/m^3",
      "description": "wheel density"},
    "include_spin": {"type": "boolean", "default": false, "description": "count |Mz phi| in T-gamma"}
  }
})json";

// Name (unique, [a-z0-9_]), version, one-line summary, schema.
POLYWEAR_WEAR_PLUGIN(MyWearModel, "my_wear_model", "0.1.0",
                     "template: wear rate linear in T-gamma/A", kSchema)
