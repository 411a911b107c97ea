/** @file
Interface of an excitation plug-in: wheel out-of-roundness, rail irregularity, support
variation. The host samples an excitation onto its own grids once per realisation and
interpolates from those grids during the simulation, so an excitation is never called
from inside a force evaluation. **/
#pragma once

#include "polywear/plugin.h"
#include "polywear/values.h"

namespace polywear {

class Excitation : public PluginObject {
 public:
  /** Bit mask of ExcitationChannel values this excitation acts on. **/
  virtual std::uint32_t channels() const noexcept = 0;

  /** Draws the realisation used until the next call (random excitations derive their
  stream from setup.seed, setup.iteration and setup.segment, reproducibly). **/
  virtual bool prepare(const ExcitationSetup& setup) noexcept = 0;

  /** Radius deviation of wheel `side` (positive = larger radius), at n angles
  θ_i = 2π i / n of the wheel's material angle. **/
  virtual bool sampleWheel(std::uint32_t side, std::size_t n, double* deviation_m) noexcept = 0;

  /** Displacement of rail `side` at track positions x_i = x0 + i·dx, i < n:
  vertical (positive up) and lateral (positive to the left). **/
  virtual bool sampleRail(std::uint32_t side, double x0_m, double dx_m, std::size_t n,
                          double* vertical_m, double* lateral_m) noexcept = 0;

  /** Relative support stiffness under the co-running sleeper at x_i = x0 + i·dx
  (1 = nominal). **/
  virtual bool sampleSupport(double x0_m, double dx_m, std::size_t n,
                             double* stiffness_factor) noexcept = 0;

 protected:
  ~Excitation() = default;
};

}  // namespace polywear
