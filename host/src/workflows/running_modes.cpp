#include "workflows/running_modes.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>

namespace polywear {

namespace {

/** Mass or moment of inertia behind a coordinate ("wheelset_vertical"), for its share of
the kinetic energy ½ m |ω x|² of a mode. **/
double inertiaOf(const std::string& coordinate, const model::VehicleModel& m) {
  if (coordinate == "wheelset_roll") return m.wheelset.roll_inertia_kg_m2;
  if (coordinate == "wheelset_yaw") return m.wheelset.yaw_inertia_kg_m2;
  if (coordinate == "wheelset_spin") return m.wheelset.spin_inertia_kg_m2;
  if (coordinate.rfind("wheelset_", 0) == 0) return m.wheelset.mass_kg;
  if (coordinate == "sleeper_roll") return m.sleeper.roll_inertia_kg_m2;
  if (coordinate.rfind("sleeper_", 0) == 0) return m.sleeper.mass_kg;
  return m.rail_pads.rail_mass_kg;  // left_rail_vertical, right_rail_vertical
}

bool isAntisymmetricDirection(const std::string& coordinate) {
  for (const char* d : {"_lateral", "_roll", "_yaw"}) {
    const std::string s = d;
    if (coordinate.size() >= s.size() &&
        coordinate.compare(coordinate.size() - s.size(), s.size(), s) == 0)
      return true;
  }
  return false;
}

std::string spaced(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

std::string nameOf(const std::map<std::string, double>& share,
                   const std::map<std::string, std::complex<double>>& shape) {
  auto e = [&](const char* k) {
    const auto it = share.find(k);
    return it == share.end() ? 0.0 : it->second;
  };
  auto x = [&](const char* k) {
    const auto it = shape.find(k);
    return it == shape.end() ? std::complex<double>(0.0) : it->second;
  };
  const double wv = e("wheelset_vertical"), sv = e("sleeper_vertical"),
               rv = e("left_rail_vertical") + e("right_rail_vertical");
  const double roll = e("wheelset_roll"), lat = e("wheelset_lateral"), yaw = e("wheelset_yaw"),
               lon = e("wheelset_longitudinal"), spin = e("wheelset_spin");
  if (rv > 0.5) return "rails on the rail pads (vertical)";
  if (wv + sv > 0.6) {
    if (sv < 0.05) return "wheelset vertical on the track";
    if (wv < 0.05) return "sleeper vertical between the contact springs and the ballast";
    const double in_phase = (x("wheelset_vertical") * std::conj(x("sleeper_vertical"))).real();
    return in_phase > 0.0 ? "P2: wheelset and sleeper in phase on the ballast"
                          : "wheelset against the sleeper on the contact springs (vertical)";
  }
  if (roll > 0.6) return "wheelset roll on the contact springs";
  if (lat + yaw > 0.6) {
    if (lat > 0.8) return "wheelset lateral (primary springs and creep forces)";
    if (yaw > 0.8) return "wheelset yaw (primary springs and creep forces)";
    return "wheelset lateral and yaw (kinematic: primary springs and creep forces)";
  }
  if (roll + lat > 0.6) return "wheelset roll and lateral (contact springs, creep forces)";
  if (lon + spin > 0.6) return "wheelset longitudinal and spin (primary springs, creep forces)";
  // Otherwise the two largest shares.
  std::vector<std::pair<double, std::string>> v;
  for (const auto& [k, s] : share) v.push_back({s, k});
  std::sort(v.rbegin(), v.rend());
  std::string n = v.empty() ? std::string("(no motion)") : spaced(v[0].second);
  if (v.size() > 1) n += " and " + spaced(v[1].second);
  return n;
}

}  // namespace

std::vector<RunningMode> describeModes(const model::LinearisedSystem& lin,
                                       const model::VehicleModel& m) {
  std::vector<RunningMode> out;
  for (const model::Mode& mode : model::calcModes(lin)) {
    RunningMode r;
    r.mode = mode;
    std::map<std::string, double> share;
    std::map<std::string, std::complex<double>> shape;
    double total = 0.0, anti = 0.0;
    for (std::size_t i = 0; i < mode.shape.size(); ++i) {
      const double e = inertiaOf(mode.shape_names[i], m) * std::norm(mode.shape[i]);
      share[mode.shape_names[i]] = e;
      shape[mode.shape_names[i]] = mode.shape[i];
      total += e;
      if (isAntisymmetricDirection(mode.shape_names[i])) anti += e;
    }
    if (total > 0.0)
      for (auto& [k, e] : share) e /= total;
    for (const auto& [k, e] : share)
      if (e >= 1e-4) r.energy_shares.push_back({spaced(k), e});
    std::sort(r.energy_shares.begin(), r.energy_shares.end(),
              [](const auto& a, const auto& b) { return a.second > b.second; });
    r.antisymmetric = total > 0.0 && anti / total > 0.5;
    r.oscillatory = mode.frequency_Hz > 0.0 && mode.damping_ratio < 1.0;
    r.name = nameOf(share, shape);
    char buf[64];
    std::snprintf(buf, sizeof buf, ", %.1f Hz", mode.undamped_frequency_Hz);
    r.label = r.name + buf;
    out.push_back(std::move(r));
  }
  return out;
}

RunningModes calcRunningModes(const SimulationCase& c0, const PluginHost& host, double speed_m_s) {
  SimulationCase c = c0;
  c.run.speed_m_s = speed_m_s;
  c.excitations = Json::array();
  const auto system = makeWheelsetSystem(c, host);
  const model::LinearisedSystem lin = model::calcLinearisation(*system, system->initialState());
  RunningModes r;
  r.speed_m_s = speed_m_s;
  r.growth_rate_1_per_s = model::calcLargestGrowthRate(lin);
  r.modes = describeModes(lin, c.model);
  return r;
}

std::optional<RunningMode> findModeNear(const std::vector<RunningMode>& modes, double f_Hz,
                                        bool antisymmetric) {
  std::optional<RunningMode> best;
  double best_distance = 0.0;
  for (const RunningMode& m : modes) {
    if (!m.oscillatory || m.antisymmetric != antisymmetric) continue;
    const double d = std::abs(std::log(m.mode.undamped_frequency_Hz / f_Hz));
    if (!best || d < best_distance) {
      best = m;
      best_distance = d;
    }
  }
  return best;
}

std::string describeBoundary(const std::vector<RunningMode>& modes, double f_Hz,
                             bool antisymmetric) {
  const std::optional<RunningMode> nearest = findModeNear(modes, f_Hz, antisymmetric);
  if (!nearest) return "";
  if (std::abs(std::log(nearest->mode.undamped_frequency_Hz / f_Hz)) <= std::log(1.3))
    return nearest->label;
  const RunningMode *below = nullptr, *above = nullptr;
  for (const RunningMode& m : modes) {
    if (!m.oscillatory || m.antisymmetric != antisymmetric) continue;
    const double fm = m.mode.undamped_frequency_Hz;
    if (fm <= f_Hz && (!below || fm > below->mode.undamped_frequency_Hz)) below = &m;
    if (fm > f_Hz && (!above || fm < above->mode.undamped_frequency_Hz)) above = &m;
  }
  if (below && above) return "between " + below->label + " and " + above->label;
  return (below ? "above " + below->label : "below " + above->label);
}

}  // namespace polywear
