/** @file
The wheelset–track system linearised about a running state, and its modes.

On a perfect track with round wheels, steady rolling at speed V is an equilibrium of
the system in the frame running with the bogie: every coordinate is constant except the
wheel's spin angle, which grows at Ω and on which nothing depends. Linearising
ẋ = f(x) about that state (x = the generalised coordinates without the spin angle, and
all generalised speeds) by central differences of Simbody's own accelerations gives the
first-order system ẋ = A x; its eigenvalues are the modes of the running wheelset with
the contact linearised as it runs (Hertzian contact stiffness, creep damping, the
geometry's gravitational and kinematic couplings, gyroscopic terms). A mode with a
positive real part grows: above the critical speed the lateral (hunting) mode does. **/
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <string>
#include <vector>

#include "model/wheelset_system.h"

namespace polywear::model {

struct LinearisedSystem {
  /** ẋ = A x about the running state. **/
  ::Eigen::MatrixXd A;
  /** Names of the entries of x: "wheelset_lateral_m", "wheelset_lateral_m_per_s", … **/
  std::vector<std::string> state_names;
  /** For each entry of x, the body and direction it belongs to, and whether it is a
  coordinate (false: its rate). **/
  std::vector<std::string> body, direction;
  std::vector<bool> is_coordinate;
};

/** Linearises `system` about state `s` (e.g. WheelsetSystem::initialState() on a
perfect track). Steps: `position_step` (m or rad) for the coordinates, the same
divided by 1 ms for the speeds. **/
LinearisedSystem calcLinearisation(const WheelsetSystem& system, const SimTK::State& s,
                                   double position_step = 1e-7);

/** The state at t = 0, wheel at material angle theta0_rad, on the periodic orbit that
the wheels' OOR (as set on `system`) forces on a smooth track, to first order: the
running state with round wheels (WheelsetSystem::initialState, moved by one Newton step
−A⁻¹ ẋ_round onto the running equilibrium, which initialState misses by a small
fore-and-aft and spin residual) plus Σ_n (inΩ − A)⁻¹ F_n over the orders n = ±1 …
±orders. A is the system linearised there, by central differences as calcLinearisation
takes them but from the closed-form equations of motion where the system has them; F_n
are the Fourier coefficients of the OOR's forcing ẋ(x_run, θ) − ẋ_round(x_run) over one
turn of the spin angle θ (`samples` points, > 2·orders; 0: 2·orders + 2). A run started
here has no transient to settle but what the first-order picture leaves out (METHOD §3.1). **/
SimTK::State calcPeriodicState(WheelsetSystem& system, double theta0_rad, int orders,
                               int samples = 0, double position_step = 1e-7);

struct Mode {
  std::complex<double> eigenvalue;     ///< 1/s
  double frequency_Hz = 0.0;           ///< damped frequency |Im λ| / 2π
  double undamped_frequency_Hz = 0.0;  ///< |λ| / 2π
  double damping_ratio = 0.0;          ///< −Re λ / |λ| (negative: the mode grows)
  /** The coordinate part of the eigenvector, scaled so that its largest entry is 1 with
  phase 0; one entry per coordinate of LinearisedSystem (is_coordinate). **/
  std::vector<std::complex<double>> shape;
  std::vector<std::string> shape_names;
};

/** Every mode: the eigenvalues with Im λ ≥ 0 (one of each complex pair) and the real
ones, ordered by undamped frequency. **/
std::vector<Mode> calcModes(const LinearisedSystem& lin);

/** Largest real part of the eigenvalues of A (1/s): > 0 means the running state is
unstable. **/
double calcLargestGrowthRate(const LinearisedSystem& lin);

}  // namespace polywear::model
