#include "model/excitation_set.h"

#include <cmath>

#include "core/text.h"
#include "model/watchdog.h"

namespace polywear::model {

namespace {
/** A non-finite sample would reach the contact as a NaN penetration and be blamed on
the contact plug-in (or, for the OOR, end up in the results): stop at its source. **/
void checkFinite(const ExcitationHandle& e, const char* call, const char* quantity, const double* v,
                 std::size_t n, double x0_m, double dx_m) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) {
      std::string where =
          dx_m > 0.0
              ? " at track position " + formatNumber(x0_m + static_cast<double>(i) * dx_m) + " m"
              : " at sample " + std::to_string(i) + " of " + std::to_string(n);
      throw PluginError(e.info(), call,
                        "returned a non-finite " + std::string(quantity) + " (" +
                            formatNumber(v[i]) + ")" + where);
    }
}
}  // namespace

ExcitationSet::ExcitationSet(const PluginHost& host, const Json& sections) {
  for (const Json& s : sections) {
    items_.push_back(host.createExcitation(s));
    channels_ |= items_.back()->channels();
  }
}

void ExcitationSet::prepare(const ExcitationSetup& setup) {
  for (ExcitationHandle& e : items_) {
    const watchdog::Scope watch(e.info(), "prepare", NAN, setup.track_start_m);
    e.check(e->prepare(setup), "prepare");
  }
}

std::shared_ptr<TrackInputs> ExcitationSet::sampleTrack(const ExcitationSetup& setup,
                                                        double dx) const {
  auto inputs = std::make_shared<TrackInputs>();
  const double x0 = setup.track_start_m;
  const std::size_t n = static_cast<std::size_t>(std::ceil((setup.track_end_m - x0) / dx)) + 1;
  if (acts(kRailIrregularity)) {
    for (std::uint32_t side = 0; side < 2; ++side) {
      std::vector<double> vz(n, 0.0), vy(n, 0.0), z(n), y(n);
      for (const ExcitationHandle& e : items_) {
        if (!(e->channels() & kRailIrregularity)) continue;
        {
          const watchdog::Scope watch(e.info(), "sampleRail", NAN, x0);
          e.check(e->sampleRail(side, x0, dx, n, z.data(), y.data()), "sampleRail");
        }
        checkFinite(e, "sampleRail", "vertical rail irregularity", z.data(), n, x0, dx);
        checkFinite(e, "sampleRail", "lateral rail irregularity", y.data(), n, x0, dx);
        for (std::size_t i = 0; i < n; ++i) {
          vz[i] += z[i];
          vy[i] += y[i];
        }
      }
      inputs->rail_vertical_m[side] = TrackGrid(x0, dx, std::move(vz));
      inputs->rail_lateral_m[side] = TrackGrid(x0, dx, std::move(vy));
    }
  }
  if (acts(kSupportStiffness)) {
    std::vector<double> f(n, 1.0), part(n);
    for (const ExcitationHandle& e : items_) {
      if (!(e->channels() & kSupportStiffness)) continue;
      {
        const watchdog::Scope watch(e.info(), "sampleSupport", NAN, x0);
        e.check(e->sampleSupport(x0, dx, n, part.data()), "sampleSupport");
      }
      checkFinite(e, "sampleSupport", "support stiffness factor", part.data(), n, x0, dx);
      for (std::size_t i = 0; i < n; ++i) f[i] *= part[i];
    }
    inputs->support_factor = TrackGrid(x0, dx, std::move(f));
  }
  return inputs;
}

std::array<std::vector<double>, 2> ExcitationSet::sampleWheels(std::size_t n) const {
  std::array<std::vector<double>, 2> out{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  std::vector<double> part(n);
  for (const ExcitationHandle& e : items_) {
    if (!(e->channels() & kWheelRadius)) continue;
    for (std::uint32_t side = 0; side < 2; ++side) {
      {
        const watchdog::Scope watch(e.info(), "sampleWheel", NAN, NAN);
        e.check(e->sampleWheel(side, n, part.data()), "sampleWheel");
      }
      checkFinite(e, "sampleWheel",
                  side == 0 ? "left wheel radius deviation" : "right wheel radius deviation",
                  part.data(), n, 0.0, 0.0);
      for (std::size_t i = 0; i < n; ++i) out[side][i] += part[i];
    }
  }
  return out;
}

}  // namespace polywear::model
