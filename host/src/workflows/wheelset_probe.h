/** @file
One run of the wheelset model for the analyses: settle, then record chosen contact
quantities (and the wear of the wear plug-in) against the wheel angle, averaged over
whole revolutions on a uniform grid (METHOD §3 steps 1–3), optionally also per
revolution. Also the excitation sections of a harmonic request (frf_analysis.h). **/
#pragma once

#include <array>
#include <atomic>
#include <string>
#include <vector>

#include "core/progress.h"
#include "workflows/frf_analysis.h"
#include "workflows/simulation_case.h"

namespace polywear {

/** Quantities a probe records at each contact, with their names and units. **/
enum class ProbeQuantity {
  Wear,
  Oor,
  RailVertical,
  NormalForce,
  CreepageLongitudinal,
  CreepageLateral,
  CreepageSpin,
  SemiAxisA,
  SemiAxisB,
  C11,
  C22,
  C23,
  ForceLongitudinal,
  ForceLateral,
  ContactPointShift,
  RailLateral
};
struct ProbeQuantityInfo {
  const char* name;  ///< column stem: "normal_force", "creepage_spin"
  const char* unit;  ///< "N", "1/m", "-"
  const char* label;
};
ProbeQuantityInfo probeQuantityInfo(ProbeQuantity q);

struct ProbeOptions {
  double settling_s = 0.5;      ///< simulated and discarded first
  int revolutions = 2;          ///< recorded and averaged
  std::size_t points = 4096;    ///< per revolution
  double track_offset_m = 0.0;  ///< start of this run relative to the case's track start
  std::uint32_t segment = 0;    ///< realisation segment handed to the excitations
  /** > 0: the excitations are prepared for the track [x_track0 − 1, x_track0 + this]
  and this run samples its stretch of it, so that runs at several offsets see one track. **/
  double prepared_length_m = 0.0;
  /** > 0: start on the periodic orbit of the wheels' OOR up to this order
  (RevolutionWindow::periodic_start_orders). **/
  int periodic_start_orders = 0;
  bool per_revolution = false;  ///< keep the wear of each revolution too
  std::vector<ProbeQuantity> quantities = {ProbeQuantity::Wear};
};

struct ProbeOutput {
  /** [wheel][quantity index of ProbeOptions::quantities]: averaged grid. **/
  std::array<std::vector<std::vector<double>>, 2> grids;
  /** [wheel][revolution]: wear per revolution (with per_revolution). **/
  std::array<std::vector<std::vector<double>>, 2> wear_per_revolution;
  long long steps = 0;
};

/** Runs case `c` (its speed, model, integrator; `excitations` replaces the case's
excitation list) with the wear section `wear`. The wheel starts at the material angle
(x_start − x_track0) / r0 so that runs of consecutive track stretches line up. **/
ProbeOutput runWheelsetProbe(const SimulationCase& c, const PluginHost& host, const Json& wear,
                             const Json& excitations, const ProbeOptions& options,
                             std::atomic<double>* revolutions_done = nullptr);

/** Excitation sections (validated, defaults filled) for a harmonic request on both
wheels (`oor`) or as vertical irregularity of both rails (`rail`, wavelength C/n); with
`anti_phase` the right side gets every harmonic shifted by 180°. **/
Json harmonicExcitationSections(const PluginHost& host, const std::string& channel,
                                const frf::HarmonicExcitation& e, double circumference_m,
                                bool anti_phase = false);

/** Validates a {plugin, params} excitation section built in code; throws RunError. **/
Json resolvedExcitationSection(const PluginHost& host, Json section);

/** A probe runner for frf::calcSpeedSweepFrf / calcMultiOrderFrf that runs the probes as
a sweep (runSweep: threads and MPI ranks) and reports them done on `progress`. **/
frf::ProbeRunner makeSweepRunner(int jobs, Progress& progress, const std::string& task);

/** Half the sum of the two wheels' grids, (left + right)/2; with right_sign = −1 half
their difference, (left − right)/2. **/
std::vector<double> wheelAverage(const ProbeOutput& out, std::size_t quantity,
                                 double right_sign = 1.0);

}  // namespace polywear
