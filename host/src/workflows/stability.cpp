#include "workflows/stability.h"

#include "model/linearisation.h"

namespace polywear {

double calcRunningGrowthRate(const SimulationCase& c0, const PluginHost& host, double speed_m_s) {
  SimulationCase c = c0;
  c.run.speed_m_s = speed_m_s;
  c.excitations = Json::array();
  const auto system = makeWheelsetSystem(c, host);
  return model::calcLargestGrowthRate(model::calcLinearisation(*system, system->initialState()));
}

std::optional<double> calcCriticalSpeed(const SimulationCase& c, const PluginHost& host,
                                        double v_min, double v_max) {
  auto unstable = [&](double v) {
    return calcRunningGrowthRate(c, host, v) > kUnstableGrowthRate_1_per_s;
  };
  if (unstable(v_min)) return v_min;
  double lo = v_min, hi = 0.0;
  for (double v = v_min * 1.05; v <= v_max * (1.0 + 1e-12); v *= 1.05) {
    if (unstable(v)) {
      hi = v;
      break;
    }
    lo = v;
  }
  if (hi == 0.0) return std::nullopt;
  while (hi - lo > 1e-3 * hi) {
    const double mid = 0.5 * (lo + hi);
    (unstable(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace polywear
