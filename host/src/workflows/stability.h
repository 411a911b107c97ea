/** @file
Stability of the running wheelset: the growth rate of its linearised modes at a speed on
a perfect track with round wheels (model/linearisation.h), and the critical speed above
which the lateral motion grows by itself (hunting). A sweep point above it has no
steady running state to measure a transfer function about, so the analyses flag it. **/
#pragma once

#include <optional>

#include "plugins/plugin_host.h"
#include "workflows/simulation_case.h"

namespace polywear {

/** A growth rate above this (1/s) is an instability: a time constant under 1000 s. **/
constexpr double kUnstableGrowthRate_1_per_s = 1e-3;

/** Largest real part (1/s) of the eigenvalues of case c linearised about steady rolling
at `speed_m_s` on a perfect track with round wheels (the case's excitations left out). **/
double calcRunningGrowthRate(const SimulationCase& c, const PluginHost& host, double speed_m_s);

/** The lowest speed in [v_min, v_max] at which the running state is unstable: a scan in
steps of 5 %, then bisection to 0.1 %; empty when it is stable throughout. **/
std::optional<double> calcCriticalSpeed(const SimulationCase& c, const PluginHost& host,
                                        double v_min_m_s, double v_max_m_s);

}  // namespace polywear
