/** A harmonic rail irregularity d(x) = A sin(2π x / λ + φ) along the track, as a vertical
or lateral displacement of one or both rails, or as a cross level or gauge variation
split evenly between the rails (the ±d/2 of METHOD §8: cross level raises the left rail
and lowers the right; gauge widening moves the left rail to the left, +y, and the right
rail to the right, −y). **/
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/format.h"
#include "polywear/plugin_support.h"

namespace polywear::track {
namespace {

constexpr double kPi = 3.14159265358979323846;

constexpr const char* kSchema = R"json({
  "type": "object",
  "properties": {
    "wavelength_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 100000, "default": 1.0, "unit": "m",
                     "description": "wavelength along the track"},
    "waves_per_circumference": {"type": "number", "minimum": 0, "maximum": 10000, "default": 0,
                                "description": "if > 0: the wavelength is the wheel's circumference 2π r0 divided by this (13 gives C/13, 5.3 gives C/5.3), r0 the model's centred rolling radius; replaces wavelength_m"},
    "amplitude_um": {"type": "number", "minimum": 0, "maximum": 1e6, "default": 10.0, "unit": "um",
                     "description": "amplitude A (of the left-right difference for cross_level and gauge)"},
    "phase_deg": {"type": "number", "minimum": -360, "maximum": 360, "default": 0.0, "unit": "deg",
                  "description": "phase φ of A sin(2π x/λ + φ) at x = 0"},
    "component": {"type": "string", "enum": ["vertical", "lateral", "cross_level", "gauge"], "default": "vertical",
                  "description": "vertical, lateral: displacement of the chosen rail(s); cross_level, gauge: left-right difference"},
    "rail": {"type": "string", "enum": ["left", "right", "both"], "default": "both",
             "description": "rail(s) displaced by vertical and lateral; must be both for cross_level and gauge"}
  }
})json";

class RailHarmonic : public sdk::ExcitationBase {
 public:
  explicit RailHarmonic(const nlohmann::json& p)
      : wavelength_m_(p.at("wavelength_m").get<double>()),
        waves_per_circumference_(p.at("waves_per_circumference").get<double>()),
        amplitude_m_(p.at("amplitude_um").get<double>() * 1e-6),
        phase_rad_(p.at("phase_deg").get<double>() * kPi / 180.0),
        component_(p.at("component").get<std::string>()) {
    if (!(wavelength_m_ > 0.0) || !std::isfinite(wavelength_m_))
      throw std::invalid_argument("wavelength_m must be > 0 m, got " + num(wavelength_m_));
    const std::string rail = p.at("rail").get<std::string>();
    const bool difference = component_ == "cross_level" || component_ == "gauge";
    if (difference && rail != "both")
      throw std::invalid_argument("rail must be 'both' for component '" + component_ +
                                  "' (a left-right difference), got '" + rail + "'");
    // Share of d(x) on each rail.
    if (difference) {
      weight_[kLeft] = 0.5;
      weight_[kRight] = -0.5;
    } else {
      weight_[kLeft] = rail != "right" ? 1.0 : 0.0;
      weight_[kRight] = rail != "left" ? 1.0 : 0.0;
    }
    vertical_ = component_ == "vertical" || component_ == "cross_level";
  }

  std::uint32_t channels() const { return kRailIrregularity; }

  void prepare(const ExcitationSetup& setup) {
    if (waves_per_circumference_ > 0.0) {
      if (!(setup.nominal_wheel_radius_m > 0.0))
        throw std::invalid_argument(
            "waves_per_circumference needs the wheel radius, which the run did not give");
      wavelength_m_ = 2.0 * kPi * setup.nominal_wheel_radius_m / waves_per_circumference_;
    }
  }

  void sampleRail(std::uint32_t side, double x0_m, double dx_m, std::size_t n, double* vertical_m,
                  double* lateral_m) {
    if (side > 1) throw std::invalid_argument("rail side must be 0 (left) or 1 (right)");
    const double a = weight_[side] * amplitude_m_;
    const double k = 2.0 * kPi / wavelength_m_;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = a * std::sin(k * (x0_m + static_cast<double>(i) * dx_m) + phase_rad_);
      vertical_m[i] = vertical_ ? d : 0.0;
      lateral_m[i] = vertical_ ? 0.0 : d;
    }
  }

 private:
  double wavelength_m_, waves_per_circumference_, amplitude_m_, phase_rad_;
  std::string component_;
  double weight_[2] = {1.0, 1.0};
  bool vertical_ = true;
};

}  // namespace
}  // namespace polywear::track

POLYWEAR_EXCITATION_PLUGIN(polywear::track::RailHarmonic, "rail_harmonic", "1.0.0",
                           "harmonic rail irregularity: vertical, lateral, cross level or gauge",
                           polywear::track::kSchema)
