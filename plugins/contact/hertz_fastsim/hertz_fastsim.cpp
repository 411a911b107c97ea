/** Contact plug-in `hertz_fastsim`: Hertz normal contact and Kalker's FASTSIM (Kalker
1982) for the tangential problem, with the patch fields (pressure, traction, slip
velocity, stick/slip) when the host asks for them. **/
#include <polywear/mechanics/fastsim.h>
#include <polywear/mechanics/normal_contact.h>
#include <polywear/plugin_support.h>

#include <string>

namespace {

using namespace polywear;

constexpr const char* kSchema = R"json({
  "type": "object",
  "properties": {
    "nx": {"type": "integer", "minimum": 1, "maximum": 400, "default": 20, "unit": "elements",
           "description": "elements per strip along the rolling direction"},
    "ny": {"type": "integer", "minimum": 1, "maximum": 400, "default": 20, "unit": "strips",
           "description": "lateral strips"},
    "pressure": {"type": "string", "enum": ["grid", "continuous"], "default": "grid",
                 "description": "parabolic pressure scaled to sum to N on the grid (|F| <= muN on any grid), or the continuous peak 2N/(pi a b) of Kalker 1982"}
  }
})json";

class HertzFastsim {
 public:
  explicit HertzFastsim(const nlohmann::json& params) {
    options_.nx = params.at("nx").get<unsigned>();
    options_.ny = params.at("ny").get<unsigned>();
    options_.pressure = params.at("pressure") == "continuous"
                            ? mechanics::FastsimPressure::Continuous
                            : mechanics::FastsimPressure::Grid;
  }

  void solve(const ContactInput& in, ContactOutput& out, PatchBuffer* patch) {
    const mechanics::NormalContact& n = normal_.solve(in);
    mechanics::fillNormalOutput(n, out);
    mechanics::FastsimInput f;
    f.a_m = n.hertz.a_m;
    f.b_m = n.hertz.b_m;
    f.normal_force_N = n.hertz.normal_force_N;
    f.material = in.material;
    f.creepage = in.creepage;
    f.speed_m_s = in.speed_m_s;
    const mechanics::FastsimResult r = mechanics::calcFastsim(f, n.kalker, options_, patch);
    out.force_longitudinal_N = r.force_longitudinal_N;
    out.force_lateral_N = r.force_lateral_N;
    out.spin_moment_Nm = r.spin_moment_Nm;
    out.slip_area_fraction = r.slip_area_fraction;
    out.frictional_power_W = r.frictional_power_W;
    out.has_patch = patch != nullptr && patch->count > 0 ? 1u : 0u;
  }

  std::size_t patchCapacity() const { return static_cast<std::size_t>(options_.nx) * options_.ny; }

 private:
  mechanics::FastsimOptions options_;
  mechanics::NormalContactSolver normal_;
};

}  // namespace

POLYWEAR_CONTACT_PLUGIN(
    HertzFastsim, "hertz_fastsim", "1.0.0",
    "Hertz + FASTSIM (Kalker 1982), strips with a parabolic traction bound; patch fields", kSchema)
