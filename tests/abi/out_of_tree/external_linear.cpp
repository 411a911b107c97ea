#include <polywear/plugin_support.h>

/** Linear creep forces with a constant coefficient: the smallest useful contact model. **/
class ExternalLinear {
 public:
  explicit ExternalLinear(const nlohmann::json& params)
      : k_(params.at("creep_stiffness_N").get<double>()) {}
  void solve(const polywear::ContactInput& in, polywear::ContactOutput& out,
             polywear::PatchBuffer*) {
    out = polywear::ContactOutput{};
    out.normal_force_N = in.normal_force_N;
    out.force_longitudinal_N = -k_ * in.creepage.longitudinal;
    out.force_lateral_N = -k_ * in.creepage.lateral;
  }
  std::size_t patchCapacity() const { return 0; }

 private:
  double k_;
};

POLYWEAR_CONTACT_PLUGIN(ExternalLinear, "external_linear", "0.1.0",
                        "linear creep, built out of tree",
                        R"({"type": "object", "properties": {"creep_stiffness_N": {"type": "number",
                            "exclusiveMinimum": 0, "default": 1e7, "unit": "N",
                            "description": "force per unit creepage"}}})")
