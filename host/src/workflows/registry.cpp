#include "workflows/registry.h"

namespace polywear {

const std::vector<ExperimentType>& experimentTypes() {
  static const std::vector<ExperimentType> types = {
      evolutionExperiment(),     simulateExperiment(),         growthRatioExperiment(),
      compareWearExperiment(),   excitationSampleExperiment(), profileCheckExperiment(),
      wearFrfExperiment(),       convergenceExperiment(),      linearityExperiment(),
      contactPhaseExperiment(),  wearMapExperiment(),          modesExperiment(),
      trackTendencyExperiment(), compareContactExperiment(),
  };
  return types;
}

}  // namespace polywear
