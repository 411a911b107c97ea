/** @file
The kinds of input whose wear transfer the analyses measure (METHOD §5, §12): the wheel's
OOR and the four components of track irregularity, each applied on its own as harmonics
of the wheel angle, and the probe that measures the wear they cause.

A kind fixes three things: the excitation sections that make it (one plug-in section per
harmonic), the quantity at the contact that is its measure (the radius deviation, the
rail height or the rail's lateral position, combined over the two wheels as the track
component is defined: vertical profile (z_L + z_R)/2, cross level z_L − z_R, alignment
(y_L + y_R)/2, gauge y_L − y_R; METHOD §8), and the part of the wear it writes into by
the left–right symmetry of the wheelset: the mean of the two wheels (W_L + W_R)/2 for
the symmetric inputs (vertical profile, gauge, in-phase OOR), half their difference
(W_L − W_R)/2 for the antisymmetric ones (cross level, alignment, anti-phase OOR). The
probe measures both parts; the other one is a check that the symmetry holds. **/
#pragma once

#include <string>
#include <vector>

#include "workflows/frf_analysis.h"
#include "workflows/simulation_case.h"
#include "workflows/wheelset_probe.h"

namespace polywear {

/** The kinds an experiment file may name (`track_tendency.inputs`), in a fixed order. **/
const std::vector<std::string>& wearInputKindNames();

/** A kind of input, and the wear_frf channels (oor | rail, in or anti-phase). **/
struct WearInputKind {
  std::string name;            ///< "oor", "oor_anti_phase", "vertical", "cross_level", ...
  std::string label;           ///< "vertical rail irregularity"
  bool antisymmetric = false;  ///< writes into (W_L − W_R)/2
  /** The track component of track_psd.h it is (−1: a wheel OOR, or the rail-height
  half-difference of wear_frf's anti-phase rail). **/
  int track_component = -1;
};

/** The kind of that name; throws RunError for an unknown one. wear_frf's channels are
the kinds "oor", "oor_anti_phase", "vertical" and "rail_anti_phase" (the same vertical
harmonic on both rails, the right one shifted by 180°, measured by the half-difference of
the rail heights). **/
WearInputKind findWearInputKind(const std::string& name);

/** The kind of a wear_frf channel ("oor" | "rail") and wheel setting. **/
std::string wearFrfKindName(const std::string& channel, bool anti_phase);

/** Excitation sections (validated, defaults filled) that apply the harmonics of `e` as
input kind `kind` (a track kind at wavelength C/n for order n). **/
Json wearInputSections(const PluginHost& host, const std::string& kind,
                       const frf::HarmonicExcitation& e, double circumference_m);

struct WearProbeSettings {
  double settling_s = 0.5;
  int revolutions = 2;
  std::size_t points = 4096;
  /** Start each run on the periodic orbit of its OOR harmonics (a smooth track, no
  background) instead of at the static equilibrium. **/
  bool periodic_start = false;
  /** Further excitation sections running under the harmonics (e.g. a random track: the
  transfer is then measured about the running state on that track). **/
  Json background = Json::array();
};

/** The probe of wear_frf and of the analyses built on it: one run of case `c` at the
request's speed with the kind's excitation (and the background), returning as excitation
the kind's measure at the contact and as responses [0] the wear part the kind writes
into, [1] the other part (frf_analysis.h). **/
frf::Probe makeWearProbe(const SimulationCase& c, const PluginHost& host, const Json& wear,
                         const std::string& kind, const WearProbeSettings& settings);

}  // namespace polywear
