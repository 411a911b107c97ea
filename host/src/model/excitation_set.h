/** @file
The excitation plug-ins of an experiment, sampled into what the dynamics reads. Wheel
and rail contributions of all excitations add up; support factors multiply. **/
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "model/track_inputs.h"
#include "plugins/plugin_host.h"

namespace polywear::model {

class ExcitationSet {
 public:
  ExcitationSet() = default;
  /** `sections`: the resolved array of {plugin, params} sections. **/
  ExcitationSet(const PluginHost& host, const Json& sections);

  /** Prepares every excitation for this realisation. **/
  void prepare(const ExcitationSetup& setup);

  /** Rail displacement and support factor over [setup.track_start_m, track_end_m]
  sampled every dx_m (after prepare). **/
  std::shared_ptr<TrackInputs> sampleTrack(const ExcitationSetup& setup, double dx_m) const;

  /** Radius deviation of both wheels at n uniform angles (after prepare). **/
  std::array<std::vector<double>, 2> sampleWheels(std::size_t n) const;

  bool acts(std::uint32_t channel) const { return (channels_ & channel) != 0; }
  std::size_t size() const { return items_.size(); }

 private:
  std::vector<ExcitationHandle> items_;
  std::uint32_t channels_ = 0;
};

}  // namespace polywear::model
