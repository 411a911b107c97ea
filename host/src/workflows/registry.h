/** @file Constructors of the experiment types; experimentTypes() lists them. **/
#pragma once

#include "workflows/experiment.h"

namespace polywear {

ExperimentType growthRatioExperiment();
ExperimentType simulateExperiment();
ExperimentType evolutionExperiment();
ExperimentType excitationSampleExperiment();
ExperimentType compareWearExperiment();
ExperimentType compareContactExperiment();
ExperimentType profileCheckExperiment();
ExperimentType wearFrfExperiment();
ExperimentType convergenceExperiment();
ExperimentType linearityExperiment();
ExperimentType contactPhaseExperiment();
ExperimentType wearMapExperiment();
ExperimentType modesExperiment();
ExperimentType trackTendencyExperiment();

}  // namespace polywear
