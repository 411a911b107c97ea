/** @file
The modes of the running wheelset–track system at a speed (model/linearisation.h),
described for a reader: which bodies and directions move and in what proportion (their
shares of the mode's kinetic energy), whether the mode is symmetric or antisymmetric
left–right, and a name ("P2: wheelset and sleeper in phase on the ballast"). The wear
analyses label each boundary frequency with the mode nearest to it (METHOD §12). **/
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/linearisation.h"
#include "plugins/plugin_host.h"
#include "workflows/simulation_case.h"

namespace polywear {

struct RunningMode {
  model::Mode mode;
  /** "wheelset vertical", … with its share of the kinetic energy (sum 1), largest first;
  shares below 1e-4 left out. **/
  std::vector<std::pair<std::string, double>> energy_shares;
  bool antisymmetric = false;  ///< most of its energy in lateral, roll and yaw
  bool oscillatory = false;    ///< a complex pair with damping ratio below 1
  std::string name;            ///< what moves, on what
  std::string label;           ///< name and frequency: "P2: …, 56.4 Hz"
};

struct RunningModes {
  double speed_m_s = 0.0;
  double growth_rate_1_per_s = 0.0;  ///< largest real part: > 0 unstable
  std::vector<RunningMode> modes;    ///< by undamped frequency
};

/** Linearises case c about steady rolling at `speed_m_s` on a perfect track with round
wheels (the case's excitations left out) and describes every mode. **/
RunningModes calcRunningModes(const SimulationCase& c, const PluginHost& host, double speed_m_s);

/** Describes the modes of a linearisation of a system with model `m`. **/
std::vector<RunningMode> describeModes(const model::LinearisedSystem& lin,
                                       const model::VehicleModel& m);

/** The oscillatory mode whose undamped frequency is nearest to f (relative distance),
among the antisymmetric ones or the symmetric ones; empty when there is none. **/
std::optional<RunningMode> findModeNear(const std::vector<RunningMode>& modes, double f_Hz,
                                        bool antisymmetric);

/** What a boundary at f is labelled with: the label of the nearest mode of the symmetry
when it lies within 30 % of f, else "between <mode below> and <mode above>" (the
boundary is then no resonance of its own: the phase turns between two modes); empty
when there is no mode of the symmetry. **/
std::string describeBoundary(const std::vector<RunningMode>& modes, double f_Hz,
                             bool antisymmetric);

}  // namespace polywear
