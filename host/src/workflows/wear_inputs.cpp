#include "workflows/wear_inputs.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "polywear/mechanics/track_psd.h"

namespace polywear {

namespace {

constexpr double kPi = 3.14159265358979323846;
using mechanics::TrackComponent;

/** How the probe reads a kind: the measure at the contact, combined over the wheels as
(left + sign · right)/2 times `scale`. **/
struct KindReading {
  ProbeQuantity measure;
  double right_sign;
  double scale;
};

KindReading readingOf(const std::string& kind) {
  if (kind == "oor") return {ProbeQuantity::Oor, 1.0, 1.0};
  if (kind == "oor_anti_phase") return {ProbeQuantity::Oor, -1.0, 1.0};
  if (kind == "vertical") return {ProbeQuantity::RailVertical, 1.0, 1.0};
  if (kind == "rail_anti_phase") return {ProbeQuantity::RailVertical, -1.0, 1.0};
  // Cross level and gauge are the left-right difference itself, twice the half-difference.
  if (kind == "cross_level") return {ProbeQuantity::RailVertical, -1.0, 2.0};
  if (kind == "alignment") return {ProbeQuantity::RailLateral, 1.0, 1.0};
  if (kind == "gauge") return {ProbeQuantity::RailLateral, -1.0, 2.0};
  throw RunError("unknown input kind '" + kind + "'");
}

std::vector<double> scaled(std::vector<double> v, double k) {
  for (double& x : v) x *= k;
  return v;
}

}  // namespace

const std::vector<std::string>& wearInputKindNames() {
  static const std::vector<std::string> names = {"oor",         "oor_anti_phase", "vertical",
                                                 "cross_level", "alignment",      "gauge"};
  return names;
}

WearInputKind findWearInputKind(const std::string& name) {
  const int v = static_cast<int>(TrackComponent::VerticalProfile),
            a = static_cast<int>(TrackComponent::Alignment),
            x = static_cast<int>(TrackComponent::CrossLevel),
            g = static_cast<int>(TrackComponent::Gauge);
  if (name == "oor") return {name, "wheel OOR, both wheels in phase", false, -1};
  if (name == "oor_anti_phase") return {name, "wheel OOR, left and right in anti-phase", true, -1};
  if (name == "vertical") return {name, "vertical rail irregularity (vertical profile)", false, v};
  if (name == "rail_anti_phase")
    return {name, "vertical rail irregularity, left and right in anti-phase", true, -1};
  if (name == "cross_level") return {name, "cross level", true, x};
  if (name == "alignment") return {name, "alignment (lateral, both rails)", true, a};
  if (name == "gauge") return {name, "gauge", false, g};
  throw RunError("unknown input kind '" + name + "'");
}

std::string wearFrfKindName(const std::string& channel, bool anti_phase) {
  if (channel == "oor") return anti_phase ? "oor_anti_phase" : "oor";
  return anti_phase ? "rail_anti_phase" : "vertical";
}

Json wearInputSections(const PluginHost& host, const std::string& kind,
                       const frf::HarmonicExcitation& e, double C) {
  if (kind == "oor" || kind == "oor_anti_phase")
    return harmonicExcitationSections(host, "oor", e, C, kind == "oor_anti_phase");
  if (kind == "vertical" || kind == "rail_anti_phase")
    return harmonicExcitationSections(host, "rail", e, C, kind == "rail_anti_phase");
  std::string component;
  if (kind == "cross_level") component = "cross_level";
  if (kind == "alignment") component = "lateral";
  if (kind == "gauge") component = "gauge";
  if (component.empty()) throw RunError("unknown input kind '" + kind + "'");
  Json list = Json::array();
  for (std::size_t i = 0; i < e.orders.size(); ++i)
    list.push_back(resolvedExcitationSection(
        host, {{"plugin", "rail_harmonic"},
               {"params",
                {{"wavelength_m", C / e.orders[i]},
                 {"amplitude_um", e.amplitudes_m[i] * 1e6},
                 {"phase_deg", std::fmod(e.phases_rad[i] * 180.0 / kPi, 360.0)},
                 {"component", component},
                 {"rail", "both"}}}}));
  return list;
}

frf::Probe makeWearProbe(const SimulationCase& c, const PluginHost& host, const Json& wear,
                         const std::string& kind, const WearProbeSettings& s) {
  const KindReading reading = readingOf(kind);
  const bool antisymmetric = findWearInputKind(kind).antisymmetric;
  const double C = c.circumference_m();
  return [c, &host, wear, kind, s, reading, antisymmetric, C](const frf::HarmonicExcitation& e) {
    SimulationCase ce = c;
    ce.run.speed_m_s = e.speed_m_s;
    ProbeOptions o;
    o.settling_s = s.settling_s;
    o.revolutions = s.revolutions;
    o.points = s.points;
    // On a smooth track the OOR alone forces the run: periodic in the spin angle.
    if (s.periodic_start && reading.measure == ProbeQuantity::Oor && s.background.empty() &&
        !e.orders.empty())
      o.periodic_start_orders =
          static_cast<int>(*std::max_element(e.orders.begin(), e.orders.end()));
    o.quantities = {ProbeQuantity::Wear, reading.measure};
    Json sections = wearInputSections(host, kind, e, C);
    for (const Json& b : s.background) sections.push_back(b);
    const ProbeOutput out = runWheelsetProbe(ce, host, wear, sections, o);
    const std::vector<double> mean = wheelAverage(out, 0, 1.0),
                              half_difference = wheelAverage(out, 0, -1.0);
    frf::ProbeGrids g;
    g.excitation = scaled(wheelAverage(out, 1, reading.right_sign), reading.scale);
    g.responses = antisymmetric ? std::vector<std::vector<double>>{half_difference, mean}
                                : std::vector<std::vector<double>>{mean, half_difference};
    return g;
  };
}

}  // namespace polywear
