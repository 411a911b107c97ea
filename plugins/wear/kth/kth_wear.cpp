/** @file
KTH wear model: Archard's law applied locally over the contact patch with the wear
coefficient taken from Jendel's wear map (Jendel, Wear 253, 2002; the map after Jendel's
reading of the KTH pin-on-disc tests):

    Δz = k(p, v_slip) · p · Δs / H,   Δs = |v_slip| · dx / V,

for each patch element; p the local pressure, v_slip the local slip velocity (zero in
the adhesion zone, so only the slip zone wears, METHOD §2), H the hardness of the
wheel, dx/V the time a tread element spends in a patch element of length dx at rolling
speed V. The slip velocity, not the element's slip flag, decides: an element that the
flag puts in adhesion but that straddles the edge of the slip zone still slips over
part of its length (FASTSIM's fields carry that slip). The depth of each tread strip is the sum
along its strip; the reported depth is the average over the width 2b, i.e. Σ k p |v_slip| dA / (V H
2b). The map is a list of regions in the (p/H, v_slip) plane that must tile the quadrant p/H > 0,
v_slip > 0 without overlap.

When the contact model provides no patch fields, the patch is solved here with FASTSIM
(polywear::mechanics::calcFastsim) from the semi-axes, normal force, creepages and
material of the contact state. **/
#include <polywear/mechanics/fastsim.h>
#include <polywear/plugin_support.h>
#include <polywear/wear_support.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using polywear::ContactState;
using polywear::PatchBuffer;
using polywear::PatchElement;
using polywear::WearInput;
using polywear::WearOutput;

constexpr double kInf = std::numeric_limits<double>::infinity();

/** One region of the wear map: p/H in (p_min, p_max], v_slip in (v_min, v_max]. **/
struct WearRegion {
  std::string name;
  double k = 0.0;
  double p_min = 0.0, p_max = kInf;
  double v_min = 0.0, v_max = kInf;
  bool contains(double p_ratio, double v) const {
    return p_ratio > p_min && p_ratio <= p_max && v > v_min && v <= v_max;
  }
};

std::string interval(double lo, double hi) {
  std::ostringstream os;
  os << "(" << lo << ", ";
  if (std::isinf(hi))
    os << "inf)";
  else
    os << hi << "]";
  return os.str();
}

std::string label(const std::vector<WearRegion>& regions, std::size_t i) {
  std::string s = "wear_map/" + std::to_string(i);
  if (!regions[i].name.empty()) s += " ('" + regions[i].name + "')";
  return s;
}

double boundOf(const nlohmann::json& region, const char* key, double absent) {
  const nlohmann::json& v = region.at(key);
  return v.is_null() ? absent : v.get<double>();
}

/** Reads the map and checks what the schema cannot: each interval non-empty, and the
regions covering the quadrant exactly once. All region edges are breakpoints, so
membership is constant on each cell of the grid they make; one point per cell
decides. **/
std::vector<WearRegion> readWearMap(const nlohmann::json& map) {
  std::vector<WearRegion> regions;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const nlohmann::json& r = map[i];
    WearRegion w;
    w.name = r.at("name").get<std::string>();
    w.k = r.at("k").get<double>();
    w.p_min = r.at("pressure_ratio_min").get<double>();
    w.p_max = boundOf(r, "pressure_ratio_max", kInf);
    w.v_min = r.at("sliding_velocity_min_m_s").get<double>();
    w.v_max = boundOf(r, "sliding_velocity_max_m_s", kInf);
    regions.push_back(w);
    const std::string where = label(regions, i);
    if (!(w.p_max > w.p_min)) {
      std::ostringstream os;
      os << where << ": pressure_ratio_max (" << w.p_max
         << ") must be greater than pressure_ratio_min (" << w.p_min << ")";
      throw std::invalid_argument(os.str());
    }
    if (!(w.v_max > w.v_min)) {
      std::ostringstream os;
      os << where << ": sliding_velocity_max_m_s (" << w.v_max
         << ") must be greater than sliding_velocity_min_m_s (" << w.v_min << ")";
      throw std::invalid_argument(os.str());
    }
  }
  auto breakpoints = [&](double WearRegion::*lo, double WearRegion::*hi) {
    std::vector<double> b = {0.0};
    for (const WearRegion& w : regions) {
      b.push_back(w.*lo);
      if (std::isfinite(w.*hi)) b.push_back(w.*hi);
    }
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
    b.push_back(kInf);
    return b;
  };
  const std::vector<double> pb = breakpoints(&WearRegion::p_min, &WearRegion::p_max);
  const std::vector<double> vb = breakpoints(&WearRegion::v_min, &WearRegion::v_max);
  auto inside = [](double lo, double hi) { return std::isinf(hi) ? lo + 1.0 : 0.5 * (lo + hi); };
  for (std::size_t i = 0; i + 1 < pb.size(); ++i) {
    for (std::size_t j = 0; j + 1 < vb.size(); ++j) {
      const double p = inside(pb[i], pb[i + 1]), v = inside(vb[j], vb[j + 1]);
      std::vector<std::size_t> hits;
      for (std::size_t r = 0; r < regions.size(); ++r)
        if (regions[r].contains(p, v)) hits.push_back(r);
      const std::string cell = "p/H in " + interval(pb[i], pb[i + 1]) + ", sliding velocity in " +
                               interval(vb[j], vb[j + 1]) + " m/s";
      if (hits.empty())
        throw std::invalid_argument("wear_map: no region covers " + cell +
                                    "; the regions must cover p/H > 0, v_slip > 0 exactly once");
      if (hits.size() > 1)
        throw std::invalid_argument("wear_map: regions " + label(regions, hits[0]) + " and " +
                                    label(regions, hits[1]) + " overlap at " + cell);
    }
  }
  return regions;
}

class KthWear {
 public:
  explicit KthWear(const nlohmann::json& p)
      : hardness_(p.at("hardness_Pa").get<double>()),
        density_(p.at("density_kg_per_m3").get<double>()),
        wet_factor_(p.at("wet_factor").get<double>()),
        map_(readWearMap(p.at("wear_map"))) {
    options_.nx = p.at("fastsim_nx").get<std::uint32_t>();
    options_.ny = p.at("fastsim_ny").get<std::uint32_t>();
  }

  /** Wear coefficient at pressure p (Pa) and slip speed v (m/s), wet factor included;
  zero where p or v is zero (no region needs to hold those points: no wear there). **/
  double findK(double pressure_Pa, double v_slip_m_s) const {
    const double ratio = pressure_Pa / hardness_;
    for (const WearRegion& r : map_)
      if (r.contains(ratio, v_slip_m_s)) return wet_factor_ * r.k;
    return 0.0;
  }

  void evaluate(const WearInput& in, WearOutput& out) {
    out = WearOutput{};
    const ContactState& c = in.contact;
    if (!polywear::wear::isInContact(c)) return;
    polywear::wear::requireSpeed(c);
    const PatchBuffer* patch = in.patch;
    if (patch == nullptr || patch->elements == nullptr || patch->count == 0) patch = &solvePatch(c);
    // Volume rate of the wheel, Σ k p |v| dA / H (m³/s), over V: volume per metre rolled.
    double volume_rate = 0.0;
    for (std::size_t i = 0; i < patch->count; ++i) {
      const PatchElement& e = patch->elements[i];
      const double v = std::hypot(e.slip_velocity_x_m_s, e.slip_velocity_y_m_s);
      volume_rate += findK(e.pressure_Pa, v) * e.pressure_Pa * v * e.area_m2 / hardness_;
    }
    polywear::wear::setFromVolumeRate(volume_rate / c.speed_m_s, density_, c, out);
  }

  bool wantsPatch() const { return true; }

 private:
  const PatchBuffer& solvePatch(const ContactState& c) {
    elements_.resize(static_cast<std::size_t>(options_.nx) * options_.ny);
    buffer_ = PatchBuffer{};
    buffer_.elements = elements_.data();
    buffer_.capacity = elements_.size();
    polywear::mechanics::FastsimInput fin;
    fin.a_m = c.semi_axis_a_m;
    fin.b_m = c.semi_axis_b_m;
    fin.normal_force_N = c.normal_force_N;
    fin.material = c.material;
    fin.creepage = c.creepage;
    fin.speed_m_s = c.speed_m_s;
    polywear::mechanics::calcFastsim(fin, options_, &buffer_);
    return buffer_;
  }

  double hardness_;
  double density_;
  double wet_factor_;
  std::vector<WearRegion> map_;
  polywear::mechanics::FastsimOptions options_;
  std::vector<PatchElement> elements_;
  PatchBuffer buffer_;
};

// Jendel's dry map gives k as ranges (×1e-4): seizure 300–400, mild 1–10, severe
// 30–40; the defaults are the midpoints of those ranges.
constexpr const char* kSchema = R"json({
  "type": "object",
  "properties": {
    "hardness_Pa": {"type": "number", "exclusiveMinimum": 0, "default": 2.94e9, "unit": "Pa",
      "description": "wheel hardness H (default 300 HB, assumed)"},
    "density_kg_per_m3": {"type": "number", "exclusiveMinimum": 0, "default": 7800, "unit": "kg/m^3",
      "description": "wheel steel density, turns the volume into a mass rate"},
    "wet_factor": {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "default": 1.0,
      "description": "scale on every k: 1 for dry contact, about 0.1 for wet or lubricated contact"},
    "fastsim_nx": {"type": "integer", "minimum": 1, "maximum": 400, "default": 20,
      "description": "FASTSIM elements per strip when the contact model has no patch fields"},
    "fastsim_ny": {"type": "integer", "minimum": 1, "maximum": 400, "default": 20,
      "description": "FASTSIM strips when the contact model has no patch fields"},
    "wear_map": {"type": "array", "minItems": 1,
      "description": "regions p/H in (min, max], v_slip in (min, max] with their k; must cover p/H > 0, v_slip > 0 exactly once",
      "items": {"type": "object", "required": ["k"], "properties": {
        "name": {"type": "string", "default": "", "description": "label used in messages"},
        "k": {"type": "number", "minimum": 0, "description": "dimensionless Archard wear coefficient"},
        "pressure_ratio_min": {"type": "number", "minimum": 0, "default": 0, "description": "lower bound of p/H (excluded)"},
        "pressure_ratio_max": {"type": ["number", "null"], "exclusiveMinimum": 0, "default": null,
          "description": "upper bound of p/H (included); null: unbounded"},
        "sliding_velocity_min_m_s": {"type": "number", "minimum": 0, "default": 0, "unit": "m/s",
          "description": "lower bound of the slip speed (excluded)"},
        "sliding_velocity_max_m_s": {"type": ["number", "null"], "exclusiveMinimum": 0, "default": null, "unit": "m/s",
          "description": "upper bound of the slip speed (included); null: unbounded"}}},
      "default": [
        {"name": "seizure", "k": 350e-4, "pressure_ratio_min": 0.8},
        {"name": "mild", "k": 5.5e-4, "pressure_ratio_max": 0.8, "sliding_velocity_max_m_s": 0.2},
        {"name": "severe", "k": 35e-4, "pressure_ratio_max": 0.8, "sliding_velocity_min_m_s": 0.2,
         "sliding_velocity_max_m_s": 0.7},
        {"name": "mild (high speed)", "k": 5.5e-4, "pressure_ratio_max": 0.8, "sliding_velocity_min_m_s": 0.7}]}
  }
})json";

}  // namespace

POLYWEAR_WEAR_PLUGIN(KthWear, "kth", "1.0.0",
                     "KTH: local Archard with Jendel's wear map over the patch (Jendel 2002)",
                     kSchema)
