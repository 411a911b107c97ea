/** Initial wheel out-of-roundness: the radius deviation r(θ) of the left and/or right
wheel versus the wheel's material angle, positive = larger radius, from
- harmonics:  r(θ) = Σ A_n sin(nθ + φ_n);
- a file:     a measured radius deviation, resampled with a periodic cubic spline;
- a spectrum: roughness levels L_n in dB re 1 µm (A_n = 10^(L_n/20) µm, METHOD §10)
              with phases φ_n drawn from the plug-in's own seed;
times `scale`. The shape does not depend on the experiment's seed or the iteration: it
is a property of the wheel, the same in every realisation. **/
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/csv_file.h"
#include "common/format.h"
#include "common/random_stream.h"
#include "oor/periodic_spline.h"
#include "polywear/plugin_support.h"

namespace polywear::track {
namespace {

constexpr double kPi = 3.14159265358979323846;

constexpr const char* kSchema = R"json({
  "type": "object",
  "properties": {
    "wheel": {"type": "string", "enum": ["left", "right", "both"], "default": "both",
              "description": "wheel(s) that carry the OOR"},
    "source": {"type": "string", "enum": ["harmonics", "file", "spectrum"], "default": "harmonics",
               "description": "harmonics: the list below; file: a measured radius deviation; spectrum: levels per order with random phases"},
    "harmonics": {"type": "array", "default": [],
                  "items": {"type": "object", "required": ["order", "amplitude_um"],
                            "properties": {
                              "order": {"type": "integer", "minimum": 1, "maximum": 10000,
                                        "description": "harmonic order n (waves per revolution)"},
                              "amplitude_um": {"type": "number", "minimum": 0, "maximum": 1e5, "unit": "um",
                                               "description": "amplitude A_n of A_n sin(nθ + φ_n)"},
                              "phase_deg": {"type": "number", "minimum": -360, "maximum": 360, "default": 0.0,
                                            "unit": "deg", "description": "phase φ_n"}}},
                  "description": "source harmonics: list of {order, amplitude_um, phase_deg}; empty = round wheel"},
    "file": {"type": "string", "format": "file",
             "description": "source file: CSV with angle_deg and radius_deviation_um (or left_/right_radius_deviation_um)"},
    "periodic_tolerance_um": {"type": "number", "minimum": 0, "default": 0.5, "unit": "um",
                              "description": "source file: largest allowed difference between the values at 360 and 0 deg"},
    "remove_mean": {"type": "boolean", "default": true,
                    "description": "source file: subtract the mean radius deviation (a change of nominal radius)"},
    "levels_dB": {"type": "array", "default": [],
                  "items": {"type": "number", "minimum": -100, "maximum": 80, "unit": "dB re 1 um"},
                  "description": "source spectrum: roughness level of orders 1, 2, 3, ... in dB re 1 um"},
    "levels_file": {"type": "string", "format": "file",
                    "description": "source spectrum: CSV with columns order, level_dB (instead of levels_dB)"},
    "seed": {"type": "integer", "minimum": 0, "default": 1,
             "description": "source spectrum: seed of the random phases"},
    "independent_wheels": {"type": "boolean", "default": false,
                           "description": "source spectrum: draw separate phases for the left and right wheel"},
    "scale": {"type": "number", "minimum": 0, "maximum": 1e6, "default": 1.0,
              "description": "factor on the OOR (published cases use 0.01 of a measured OOR)"}
  }
})json";

constexpr std::uint64_t kTag = nameTag("oor");

struct Harmonic {
  int order = 1;
  double amplitude_m = 0.0;
  double phase_rad = 0.0;
};

class Oor : public sdk::ExcitationBase {
 public:
  explicit Oor(const nlohmann::json& p) : scale_(p.at("scale").get<double>()) {
    const std::string wheel = p.at("wheel").get<std::string>();
    wheels_[kLeft] = wheel != "right";
    wheels_[kRight] = wheel != "left";
    const std::string source = p.at("source").get<std::string>();
    // A parameter of another source would be ignored silently: refuse it instead.
    auto refuse = [&](const char* name, bool given, const char* needs) {
      if (given)
        throw std::invalid_argument(std::string("parameter '") + name +
                                    "' is only used with source '" + needs + "', but source is '" +
                                    source + "'");
    };
    refuse("harmonics", source != "harmonics" && !p.at("harmonics").empty(), "harmonics");
    refuse("file", source != "file" && p.contains("file"), "file");
    refuse("levels_dB", source != "spectrum" && !p.at("levels_dB").empty(), "spectrum");
    refuse("levels_file", source != "spectrum" && p.contains("levels_file"), "spectrum");

    if (source == "harmonics") {
      std::map<int, bool> seen;
      for (const auto& h : p.at("harmonics")) {
        Harmonic x;
        x.order = h.at("order").get<int>();
        x.amplitude_m = h.at("amplitude_um").get<double>() * 1e-6;
        x.phase_rad = h.at("phase_deg").get<double>() * kPi / 180.0;
        if (seen[x.order])
          throw std::invalid_argument("harmonics: order " + std::to_string(x.order) +
                                      " is listed twice");
        seen[x.order] = true;
        harmonics_[kLeft].push_back(x);
      }
      harmonics_[kRight] = harmonics_[kLeft];
    } else if (source == "file") {
      if (!p.contains("file"))
        throw std::invalid_argument("parameter 'file' is required when source is 'file'");
      readRadiusFile(p.at("file").get<std::string>(),
                     p.at("periodic_tolerance_um").get<double>() * 1e-6);
      remove_mean_ = p.at("remove_mean").get<bool>();
    } else {
      readSpectrum(p);
    }
  }

  std::uint32_t channels() const { return kWheelRadius; }

  void sampleWheel(std::uint32_t side, std::size_t n, double* deviation_m) {
    if (side > 1) throw std::invalid_argument("wheel side must be 0 (left) or 1 (right)");
    for (std::size_t i = 0; i < n; ++i) deviation_m[i] = 0.0;
    if (!wheels_[side] || n == 0) return;
    if (!spline_[side].empty()) {
      const PeriodicSpline& s = spline_[side].front();
      double mean = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        deviation_m[i] = s(360.0 * static_cast<double>(i) / static_cast<double>(n));
        mean += deviation_m[i];
      }
      mean = remove_mean_ ? mean / static_cast<double>(n) : 0.0;
      for (std::size_t i = 0; i < n; ++i) deviation_m[i] = scale_ * (deviation_m[i] - mean);
      return;
    }
    // sin(nθ_i + φ) = sin(θ_k) cos φ + cos(θ_k) sin φ with θ_k = 2πk/N, k = (n·i) mod N:
    // one table of N angles for every order, each as exact as order 1.
    if (table_points_ != n) {
      sin_table_.resize(n);
      cos_table_.resize(n);
      for (std::size_t k = 0; k < n; ++k) {
        const double theta = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(n);
        sin_table_[k] = std::sin(theta);
        cos_table_[k] = std::cos(theta);
      }
      table_points_ = n;
    }
    for (const Harmonic& h : harmonics_[side]) {
      if (2 * static_cast<std::size_t>(h.order) >= n)
        throw std::invalid_argument("order " + std::to_string(h.order) + " needs more than " +
                                    std::to_string(2 * h.order) + " points per revolution, got " +
                                    std::to_string(n));
      const auto order = static_cast<std::size_t>(h.order);
      const double a = scale_ * h.amplitude_m;
      const double ac = a * std::cos(h.phase_rad), as = a * std::sin(h.phase_rad);
      std::size_t k = 0;
      for (std::size_t i = 0; i < n; ++i) {
        deviation_m[i] += ac * sin_table_[k] + as * cos_table_[k];
        k += order;
        if (k >= n) k -= n;
      }
    }
  }

 private:
  std::size_t table_points_ = 0;
  std::vector<double> sin_table_, cos_table_;

  void readRadiusFile(const std::string& path, double tolerance_m) {
    const CsvFile f = readCsvFile(path, "file");
    const int ac = f.find("angle_deg");
    if (ac < 0) throw std::invalid_argument(f.where(f.header_line) + "no column 'angle_deg'");
    // Deviation columns: radius_deviation_<unit>, or left_ and right_radius_deviation_<unit>.
    int single = -1, left = -1, right = -1;
    double unit[3] = {0.0, 0.0, 0.0};
    for (std::size_t c = 0; c < f.header.size(); ++c) {
      if (static_cast<int>(c) == ac) continue;
      const std::string& name = f.header[c];
      bool known = false;
      const std::string prefixes[3] = {"radius_deviation_", "left_radius_deviation_",
                                       "right_radius_deviation_"};
      int* slots[3] = {&single, &left, &right};
      for (int k = 0; k < 3 && !known; ++k) {
        if (name.rfind(prefixes[k], 0) != 0) continue;
        const double factor = lengthUnitFactor(name.substr(prefixes[k].size()));
        if (factor <= 0.0) continue;
        if (*slots[k] >= 0)
          throw std::invalid_argument(f.where(f.header_line) + "two columns give '" + prefixes[k] +
                                      "...'");
        *slots[k] = static_cast<int>(c);
        unit[k] = factor;
        known = true;
      }
      if (!known)
        throw std::invalid_argument(f.where(f.header_line) + "unknown column '" + name +
                                    "'; allowed: angle_deg and radius_deviation_um, or "
                                    "left_radius_deviation_um and right_radius_deviation_um "
                                    "(unit suffix um, mm or m)");
    }
    if (single >= 0 && (left >= 0 || right >= 0))
      throw std::invalid_argument(
          f.where(f.header_line) +
          "give either radius_deviation_* or left_/right_radius_deviation_*, not both");
    if (single < 0 && (left < 0) != (right < 0))
      throw std::invalid_argument(
          f.where(f.header_line) +
          "left_radius_deviation_* and right_radius_deviation_* come together");
    if (single < 0 && left < 0)
      throw std::invalid_argument(f.where(f.header_line) + "no radius deviation column");

    const std::vector<double>& angle = f.columns[static_cast<std::size_t>(ac)];
    for (std::size_t r = 0; r < f.rows(); ++r) {
      if (angle[r] < 0.0 || angle[r] > 360.0)
        throw std::invalid_argument(f.whereRow(r) + "angle_deg " + num(angle[r]) +
                                    " is outside [0, 360]");
      if (r > 0 && !(angle[r] > angle[r - 1]))
        throw std::invalid_argument(f.whereRow(r) + "angle_deg " + num(angle[r]) +
                                    " is not greater than the previous " + num(angle[r - 1]) +
                                    ": angles must increase strictly");
    }
    // A value at 360° repeats the one at 0°: check it, then keep one of them.
    std::size_t used = f.rows();
    const bool has_360 = angle.back() == 360.0;
    if (has_360) --used;
    if (used < 4) throw std::invalid_argument(f.where() + "needs at least 4 distinct angles");
    double largest_step = 0.0;
    for (std::size_t r = 1; r < used; ++r)
      largest_step = std::max(largest_step, angle[r] - angle[r - 1]);
    const double gap = angle[0] + 360.0 - angle[used - 1];
    if (gap > 2.0 * largest_step * (1.0 + 1e-9))
      throw std::invalid_argument(f.where() + "the angles cover " + num(angle[0]) + " to " +
                                  num(angle[used - 1]) + " deg, leaving a gap of " + num(gap) +
                                  " deg across 0/360 deg (more than twice the largest spacing " +
                                  num(largest_step) + " deg): the file must cover one revolution");

    const int columns[3] = {single, left, right};
    for (int k = 0; k < 3; ++k) {
      if (columns[k] < 0) continue;
      const std::vector<double>& v = f.columns[static_cast<std::size_t>(columns[k])];
      if (has_360 && angle[0] == 0.0) {
        const double diff = std::abs(v.back() - v.front()) * unit[k];
        if (diff > tolerance_m)
          throw std::invalid_argument(
              f.whereRow(f.rows() - 1) + "column '" +
              f.header[static_cast<std::size_t>(columns[k])] +
              "': the value at 360 deg differs from the value at 0 deg (line " +
              std::to_string(f.lines.front()) + ") by " + num(diff * 1e6) +
              " um, more than periodic_tolerance_um = " + num(tolerance_m * 1e6) +
              " um: the data is not periodic");
      }
      std::vector<double> t(angle.begin(), angle.begin() + static_cast<std::ptrdiff_t>(used));
      std::vector<double> y(used);
      for (std::size_t r = 0; r < used; ++r) y[r] = v[r] * unit[k];
      if (has_360 && angle[0] > 0.0) {
        // The 360° value stands for 0°, which the file does not list.
        t.insert(t.begin(), 0.0);
        y.insert(y.begin(), v.back() * unit[k]);
      }
      const PeriodicSpline s(std::move(t), std::move(y), 360.0);
      if (k == 0 || k == 1) spline_[kLeft] = {s};
      if (k == 0 || k == 2) spline_[kRight] = {s};
    }
  }

  void readSpectrum(const nlohmann::json& p) {
    std::vector<std::pair<int, double>> levels;  // order, dB
    const bool has_list = !p.at("levels_dB").empty();
    if (has_list == p.contains("levels_file"))
      throw std::invalid_argument(
          "source 'spectrum' needs exactly one of 'levels_dB' (a non-empty list) "
          "and 'levels_file'");
    if (has_list) {
      int order = 1;
      for (const auto& l : p.at("levels_dB")) levels.push_back({order++, l.get<double>()});
    } else {
      const CsvFile f = readCsvFile(p.at("levels_file").get<std::string>(), "levels_file");
      const int oc = f.find("order"), lc = f.find("level_dB");
      if (oc < 0 || lc < 0 || f.header.size() != 2)
        throw std::invalid_argument(f.where(f.header_line) +
                                    "expected the columns order, level_dB");
      std::map<int, bool> seen;
      for (std::size_t r = 0; r < f.rows(); ++r) {
        const double o = f.columns[static_cast<std::size_t>(oc)][r];
        const double l = f.columns[static_cast<std::size_t>(lc)][r];
        if (!(o >= 1.0 && o <= 10000.0 && std::floor(o) == o))
          throw std::invalid_argument(f.whereRow(r) + "order " + num(o) +
                                      " is not an integer in [1, 10000]");
        if (l < -100.0 || l > 80.0)
          throw std::invalid_argument(f.whereRow(r) + "level_dB " + num(l) +
                                      " is outside [-100, 80] dB");
        const int order = static_cast<int>(o);
        if (seen[order])
          throw std::invalid_argument(f.whereRow(r) + "order " + std::to_string(order) +
                                      " is listed twice");
        seen[order] = true;
        levels.push_back({order, l});
      }
      std::sort(levels.begin(), levels.end());
    }
    const auto seed = p.at("seed").get<std::uint64_t>();
    const bool independent = p.at("independent_wheels").get<bool>();
    for (int side = 0; side < 2; ++side) {
      if (side == kRight && !independent) {
        harmonics_[kRight] = harmonics_[kLeft];
        break;
      }
      std::mt19937_64 rng(streamKey(seed, 0, 0, kTag, 0, static_cast<std::uint64_t>(side)));
      for (const auto& [order, dB] : levels) {
        Harmonic h;
        h.order = order;
        h.amplitude_m = 1e-6 * std::pow(10.0, dB / 20.0);
        h.phase_rad = 2.0 * kPi * uniform01(rng);
        harmonics_[side].push_back(h);
      }
    }
  }

  double scale_;
  bool remove_mean_ = true;
  bool wheels_[2] = {true, true};
  std::vector<Harmonic> harmonics_[2];
  std::vector<PeriodicSpline> spline_[2];  // empty or one spline
};

}  // namespace
}  // namespace polywear::track

POLYWEAR_EXCITATION_PLUGIN(
    polywear::track::Oor, "oor", "1.0.0",
    "initial wheel out-of-roundness: harmonics, measured radius file or roughness spectrum",
    polywear::track::kSchema)
