/** @file
The instantaneous-wear FRF of METHOD §5 as pure functions, so that they can be driven by
any system that maps a harmonic excitation to a response around the wheel (the Simbody
wheelset in wear_frf.cpp, a synthetic linear system in the tests).

Convention (analysis/fourier.h): an excitation A sin(nθ) and a response B sin(nθ + ϕ)
give the order-n transfer H_n = c_n(response) / c_n(excitation) = (B/A) e^{iϕ}. For the
wear depth per passage against a radius deviation (or rail height) in metres, |H| is
dimensionless: metres of wear per passage per metre of excitation. The order grows when
cos ϕ < 0 (METHOD §4). **/
#pragma once

#include <complex>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace polywear::frf {

using Complex = std::complex<double>;

/** One excitation request: harmonics of the wheel angle at one speed. **/
struct HarmonicExcitation {
  double speed_m_s = 0.0;
  std::vector<int> orders;
  std::vector<double> amplitudes_m;
  std::vector<double> phases_rad;  ///< of A sin(nθ + φ)
};

/** What a probe returns: the excitation as the contact saw it and the responses (index 0
is the wear), each averaged onto the same uniform grid of the wheel angle. **/
struct ProbeGrids {
  std::vector<double> excitation;
  std::vector<std::vector<double>> responses;
};

/** The system under test. Called concurrently from several threads. **/
using Probe = std::function<ProbeGrids(const HarmonicExcitation&)>;

/** Runs the independent probes of a method (in parallel, across ranks); the default runs
them one after the other. **/
using ProbeRunner =
    std::function<std::vector<ProbeGrids>(const std::vector<HarmonicExcitation>&, const Probe&)>;
std::vector<ProbeGrids> runProbesInOrder(const std::vector<HarmonicExcitation>& requests,
                                         const Probe& probe);

/** Transfer of every response at order n (c_n(response) / c_n(excitation)). **/
std::vector<Complex> calcOrderTransfers(const ProbeGrids& grids, int order);

/** One point of an FRF. **/
struct FrfPoint {
  double frequency_Hz = 0.0;
  double speed_m_s = 0.0;
  int order = 0;
  std::vector<Complex> transfer;  ///< per response; [0] the wear
};

/** The published method: one harmonic of order n, the speed set so that the excitation
frequency f = n V / C takes each of `frequencies_Hz`. **/
struct SpeedSweepSettings {
  int order = 5;
  double amplitude_m = 10e-6;
  std::vector<double> frequencies_Hz;
  double circumference_m = 0.0;
};
std::vector<FrfPoint> calcSpeedSweepFrf(const SpeedSweepSettings& s, const Probe& probe,
                                        const ProbeRunner& runner = runProbesInOrder);

/** One speed, orders first..last at once with equal small amplitudes and random phases
(std::mt19937_64 seeded with seed + realisation, φ = 2πU in increasing order). With
several realisations each order's transfer is the H1 estimate Σ W X* / Σ |X|². **/
struct MultiOrderSettings {
  double speed_m_s = 0.0;
  int first_order = 1, last_order = 60;
  double amplitude_m = 0.2e-6;
  /** If not empty: the amplitude of each order first..last, in place of amplitude_m (a
  transfer measured about amplitudes that differ from order to order). **/
  std::vector<double> amplitudes_m;
  int realisations = 1;
  std::uint64_t seed = 1;
  double circumference_m = 0.0;
};
std::vector<FrfPoint> calcMultiOrderFrf(const MultiOrderSettings& s, const Probe& probe,
                                        const ProbeRunner& runner = runProbesInOrder);

/** Amplitude |H| and phase arg H in degrees, (−180, 180]. **/
double amplitudeOf(Complex h);
double phaseDegOf(Complex h);

/** Evolution tendency ET = −cos(ϕ)·|H| = −Re H, normalised by its largest magnitude so
that it lies in [−1, 1] (METHOD §5). All zeros stay zero. **/
std::vector<double> calcTendency(const std::vector<Complex>& transfer);

/** Frequencies where the tendency changes sign, by linear interpolation between the
points of the curve (frequencies increasing). **/
std::vector<double> findBoundaryFrequencies(const std::vector<double>& frequency_Hz,
                                            const std::vector<double>& tendency);

/** Tendency at a frequency by linear interpolation; empty outside the curve. **/
std::optional<double> interpolateTendency(const std::vector<double>& frequency_Hz,
                                          const std::vector<double>& tendency, double f_Hz);

/** The orders at one speed: order n sits at f = n V / C; orders up to max_order whose
frequency lies on the curve are reported; boundary orders are all those on the curve. **/
struct SpeedReport {
  double speed_m_s = 0.0;
  std::vector<double> boundary_orders;  ///< f_b C / V for each boundary frequency
  std::vector<int> orders;              ///< orders whose frequency lies on the curve
  std::vector<double> tendency;         ///< at those orders
  std::vector<int> growing_orders;      ///< tendency > 0
  std::optional<int> dominant_order;    ///< largest positive tendency
};
SpeedReport calcSpeedReport(const std::vector<double>& frequency_Hz,
                            const std::vector<double>& tendency, double speed_m_s,
                            double circumference_m, int max_order = 1000000);

/** Smallest number of revolutions after which a harmonic of wavelength L repeats on a
wheel of circumference C: L/C = n/m in lowest terms gives n (METHOD §6). The ratio is
matched by a continued fraction within `tolerance` (relative); empty when no n up to
max_revolutions matches. **/
std::optional<long long> calcRepeatRevolutions(double wavelength_over_circumference,
                                               double tolerance = 1e-9,
                                               long long max_revolutions = 1000000);

/** Standard deviation around the circumference (population, the grid's mean removed) of
the average of the first N per-revolution grids, for N = 1..size (METHOD §6). **/
std::vector<double> calcConvergence(const std::vector<std::vector<double>>& per_revolution);

}  // namespace polywear::frf
