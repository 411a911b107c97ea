/** @file
Creep curves of contact models at one contact, and what they are compared with: Kalker's
linear theory on the same ellipse (Kalker 1990; METHOD §9).

For one ContactInput (its creepage ignored) a curve solves the contact along a straight
path of creepages s · end, s = 0 … 1. The natural scale of a path is where Kalker's
linear force alone would reach μN:
    ξ* = μN / (G a b C11),   η* = μN / (G a b C22),   φ* = μN / (G (ab)^1.5 C23),
so that a curve to a few times ξ* runs from adhesion to full slip for every model that
saturates like the simplified theory (FASTSIM slides fully at 32/(3π) ξ* ≈ 3.4 ξ* in pure
longitudinal creepage, the cubic of Shen, Hedrick and Elkins at 3 ξ*).

The initial slope of a model is its force at a creepage of 1e-3 of that scale divided by
the creepage, written as an effective coefficient (C11 = −Fx / (G a b ξ), ...) on the
model's own ellipse; Kalker's coefficients at the model's a/b and ν are the reference. **/
#pragma once

#include <string>
#include <vector>

#include "plugins/plugin_host.h"
#include "polywear/mechanics/kalker.h"
#include "polywear/values.h"

namespace polywear::creep {

/** Kalker's linear theory on the Hertz ellipse of a contact input. **/
struct LinearReference {
  double normal_force_N = 0.0;
  double a_m = 0.0;  ///< semi-axis along the rolling direction
  double b_m = 0.0;
  double shear_modulus_Pa = 0.0;
  double poisson_ratio = 0.0;
  double friction_coefficient = 0.0;
  mechanics::KalkerCoefficients kalker;  ///< C11, C22, C23, C33 at a/b and ν
  double muN() const { return friction_coefficient * normal_force_N; }
  /** The creepages at which the linear force alone reaches μN (ξ*, η*, φ*). **/
  Creepage saturationScale() const;
};

/** Hertz (mechanics/hertz.h) and Kalker's coefficients of `in`. Throws
std::invalid_argument for an input Hertz refuses. **/
LinearReference calcLinearReference(const ContactInput& in);

/** The same on a given ellipse (a model's own a, b, N). **/
LinearReference calcLinearReference(const ContactInput& in, double a_m, double b_m,
                                    double normal_force_N);

struct CreepPoint {
  double s = 0.0;  ///< position on the path, creepage = s · end
  Creepage creepage;
  ContactOutput out;
};

/** Solves `model` at creepages s · end for `points` values of s evenly from 0 to 1
(points ≥ 2). Throws PluginError when the model fails. **/
std::vector<CreepPoint> calcCreepCurve(const ContactHandle& model, ContactInput in,
                                       const Creepage& end, int points);

/** |(Fx, Fy)| / μN of a solution (μ of the input, N of the solution). **/
double resultantOverMuN(const ContactOutput& out, double friction_coefficient);

/** Effective linear coefficients of a model at small creepage, each from the creepage
acting alone at `fraction` of its scale (ξ*, η*, φ*), on the model's own ellipse; NaN
where the model does not compute the quantity (Polach's spin moment). **/
struct InitialSlopes {
  double c11 = 0.0;                ///< −Fx / (G a b ξ)
  double c22 = 0.0;                ///< −Fy / (G a b η)
  double c23_lateral_force = 0.0;  ///< −Fy / (G (ab)^1.5 φ)
  double c23_spin_moment = 0.0;    ///< Mz / (G (ab)^1.5 η)
  double c33 = 0.0;                ///< −Mz / (G (ab)² φ)
  LinearReference reference;       ///< Kalker on the model's ellipse
};
InitialSlopes calcInitialSlopes(const ContactHandle& model, const ContactInput& in,
                                double fraction = 1e-3);

/** Median wall time of one solve() (no patch buffer, as in the dynamics) at the
creepage of `in`, over `batches` batches of at least `batch_s` seconds each. **/
double calcSolveTime_s(const ContactHandle& model, const ContactInput& in, int batches = 5,
                       double batch_s = 0.02);

}  // namespace polywear::creep
