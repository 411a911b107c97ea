/** @file
The frequency-domain form of the evolution loop (METHOD §3.1): per order n the wear of
the two wheels is linear in their OOR,

    W_L,n = H_LL,n X_L,n + H_LR,n X_R,n + E_L,n
    W_R,n = H_RL,n X_L,n + H_RR,n X_R,n + E_R,n

(c_n coefficients of analysis/fourier.h; E the wear the track causes on round wheels),
and one iteration is X_n ← X_n − k W_n with the truncation of the time-domain loop. The
2×2 matrix of each order comes from two multi-order probes of wear_frf: the OOR the same
on both wheels (kind `oor`) and in anti-phase (kind `oor_anti_phase`). With the half sum
S_n = (X_L,n + X_R,n)/2 and the half difference D_n = (X_L,n − X_R,n)/2 the wear is

    W_L,n = (H_LL,n + H_LR,n) S_n + (H_LL,n − H_LR,n) D_n + E_L,n   (right: H_RL, H_RR),

so while the two wheels carry the same OOR (D = 0) the in-phase probe alone gives it. **/
#pragma once

#include <array>
#include <complex>
#include <vector>

#include "workflows/frf_analysis.h"

namespace polywear {

/** The wear transfer of orders 0..max_order (index 0 unused). **/
struct WheelsetTransfer {
  enum Entry { LeftLeft = 0, LeftRight = 1, RightLeft = 2, RightRight = 3 };
  /** [n][Entry]: wear of the first wheel per OOR of the second, dimensionless. **/
  std::vector<std::array<frf::Complex, 4>> per_order;
  /** false: only the in-phase probe was run. per_order then holds H_LL and H_LR both
  equal to half the in-phase transfer H_LL + H_LR (and the right wheel's likewise): the
  matrix whose anti-phase part is zero, which is exact for wheels with the same OOR and
  leaves out the wear of their difference. **/
  bool has_anti_phase = true;
  int maxOrder() const { return static_cast<int>(per_order.size()) - 1; }
  /** The wear of wheel w (0 left, 1 right) per OOR X on both wheels (in phase) or X on the
  left and −X on the right (anti-phase): H_wL ± H_wR. **/
  frf::Complex inPhase(std::size_t n, int w) const;
  frf::Complex antiPhase(std::size_t n, int w) const;
};

/** The matrix of every order from the in-phase and anti-phase points of
frf::calcMultiOrderFrf with the probes of makeWearProbe: each point's transfer[0] is the
part the kind writes into, transfer[1] the other part (wear_inputs.h). With the OOR X on
the left and ±X on the right the left wheel wears (H_LL ± H_LR) X and the right one
(H_RL ± H_RR) X, so half the sum and half the difference of the two runs separate the
entries. The points must cover orders 1..max_order in increasing order. **/
WheelsetTransfer wheelsetTransferFrom(const std::vector<frf::FrfPoint>& in_phase,
                                      const std::vector<frf::FrfPoint>& anti_phase);

/** The transfer from the in-phase points alone (has_anti_phase false), for wheels that
carry the same OOR. **/
WheelsetTransfer wheelsetTransferInPhase(const std::vector<frf::FrfPoint>& in_phase);

/** Relative size of the half difference D_n of the two wheels' OOR below which they
count as carrying the same OOR (wheelsDiffer). The model's left and right arithmetic is
not mirror-exact: on the default case the in-phase probe wears the two wheels apart by
about 4e-12 of an order per iteration (3e-11 after ten iterations), far below this; a
measured or a worn difference is many orders of magnitude above it. **/
constexpr double kSameOorTolerance = 1e-9;

/** Whether the OOR of the two wheels differ in any order (coefficients c_n of
analysis::calcOrderCoefficients, index 0 ignored): |D_n| above kSameOorTolerance ·
max(|S_n|, floor_m). Only then does the anti-phase transfer enter the wear. **/
bool wheelsDiffer(const std::array<std::vector<frf::Complex>, 2>& oor_coefficients, double floor_m);

/** The wear of orders 1..max_order that the model gives for OOR of coefficients c_0..c_K
(K ≥ the transfer's max order; analysis::calcOrderCoefficients): H_n X_n + E_n per wheel
(E: `track_wear`, [wheel][n], may be empty for none). **/
std::array<std::vector<frf::Complex>, 2> calcModelWear(
    const std::array<std::vector<frf::Complex>, 2>& oor_coefficients,
    const WheelsetTransfer& transfer, const std::array<std::vector<frf::Complex>, 2>& track_wear);

/** One frequency-domain update of both wheels: the model wear synthesised on the grid
and taken off the OOR as analysis::updateOor takes the time-domain wear (amplification k,
Lanczos factors); the truncation that updateOor applies leaves the model wear, which has
no order above the transfer's, as it is, so it is not taken again. `wear` (if not null) receives the
synthesised wear, `filtered_wear` the truncated one that was removed; `oor_coefficients`, if given,
are those of `oor` (orders 0..max order at least), taken by the caller. **/
std::array<std::vector<double>, 2> updateOorFrequencyDomain(
    const std::array<std::vector<double>, 2>& oor, const WheelsetTransfer& transfer,
    const std::array<std::vector<frf::Complex>, 2>& track_wear, double amplification, bool lanczos,
    std::array<std::vector<double>, 2>* wear = nullptr,
    std::array<std::vector<double>, 2>* filtered_wear = nullptr,
    const std::array<std::vector<frf::Complex>, 2>* oor_coefficients = nullptr);

}  // namespace polywear
