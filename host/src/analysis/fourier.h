/** @file
Circumferential Fourier analysis of a quantity sampled on M uniform wheel angles
θ_j = 2π j / M: the per-order coefficients and the truncated series of METHOD §3
step 4 (mean removed, orders 1..max_order kept, optional Lanczos σ factors). **/
#pragma once

#include <complex>
#include <vector>

namespace polywear::analysis {

/** c_n = (2/M) Σ_j x_j e^{−i n θ_j} for n = 0..max_order (c_0 is twice the mean), so that
x(θ) ≈ c_0/2 + Σ_n Re(c_n e^{i n θ}). Amplitude of order n: |c_n|; the signal
A sin(nθ + ϕ) has c_n = A e^{i(ϕ − π/2)}. **/
std::vector<std::complex<double>> calcOrderCoefficients(const std::vector<double>& x,
                                                        int max_order);

/** c_n of one order alone: the same value as calcOrderCoefficients(x, n)[n], in the time
of one order. **/
std::complex<double> calcOrderCoefficient(const std::vector<double>& x, int order);

/** Amplitude and phase of each order of A_n sin(nθ + ϕ_n), n = 1..max_order (index 0 unused). **/
struct OrderSpectrum {
  std::vector<double> amplitude;  ///< A_n
  std::vector<double> phase_rad;  ///< ϕ_n in (−π, π]
};
OrderSpectrum calcOrderSpectrum(const std::vector<double>& x, int max_order);

/** Lanczos σ factor of order n for a series truncated at max_order:
σ_n = sinc(n / (max_order + 1)) (Lanczos, Applied Analysis, 1956, ch. IV). **/
double lanczosSigma(int order, int max_order);
/** Weights the coefficients c_1..c_max_order by σ_n (the rest as they are). **/
void applyLanczosSigma(std::vector<std::complex<double>>& c, int max_order);

/** The series of x truncated at max_order with the mean removed, on the same M points;
exactly periodic. With `lanczos`, each order is weighted by σ_n to damp the ringing
(Gibbs) of the truncation. **/
std::vector<double> calcTruncatedSeries(const std::vector<double>& x, int max_order, bool lanczos);

/** The series Σ_{n ≥ 1} Re(c_n e^{i n θ_j}) on M uniform angles (c_0 ignored), with the
angle table of calcOrderCoefficients: the inverse of that function for the orders c holds. **/
std::vector<double> synthesiseSeries(const std::vector<std::complex<double>>& c, std::size_t M);

/** Roughness level of an amplitude: 20 log10(A / 1 µm) dB (10 µm ↔ 20 dB). **/
double roughnessLevel_dB(double amplitude_m);

}  // namespace polywear::analysis

namespace polywear::analysis {

/** One update of METHOD §3 step 4: W = truncated series of the averaged wear (mean
removed, orders ≤ max_order, optional Lanczos), OOR_new = OOR − k·W. Returns OOR_new;
`filtered_wear` (if not null) receives W. **/
std::vector<double> updateOor(const std::vector<double>& oor,
                              const std::vector<double>& averaged_wear, double amplification,
                              int max_order, bool lanczos,
                              std::vector<double>* filtered_wear = nullptr);

}  // namespace polywear::analysis
