/** @file
Integration of a WheelsetSystem with one of Simbody's integrators, reporting the state
at every accepted step (never interpolated with stepTo: that costs about 90 µs per
sample here, and the angle grid is filled by interpolation afterwards). **/
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/parameters.h"
#include "model/wheelset_system.h"

namespace polywear::model {

/** Filled from the `integrator` section, whose declaration (integratorParameters())
holds the defaults (the accuracy study's choice); in code, start from
defaultIntegratorSettings(). **/
struct IntegratorSettings {
  /** rk2 | rk3 | rk_merson | rk_feldberg | verlet | euler | semi_explicit_euler2 | cpodes **/
  std::string method;
  double fixed_step_s{};  ///< > 0: fixed step; 0: error-controlled
  double accuracy{};      ///< relative accuracy when error-controlled
  double max_step_s{};    ///< 0: no limit
  double min_step_s{};    ///< 0: no limit; else a smaller step needed is a run error
  int internal_step_limit{};
  /** closed_form | simbody (see integratorParameters()) **/
  std::string equations_of_motion;
};

/** The declaration of the `integrator` section (core/parameters.h). **/
const ParameterTable<IntegratorSettings>& integratorParameters();
/** The settings an experiment gets when its `integrator` section is left out. **/
IntegratorSettings defaultIntegratorSettings();

/** Contact lost at a step while flight phases are not allowed. **/
class ContactLossError : public RunError {
 public:
  ContactLossError(const std::string& message, double time, double track_position,
                   std::uint32_t wheel)
      : RunError(message), time_s(time), track_position_m(track_position), side(wheel) {}
  double time_s;
  double track_position_m;
  std::uint32_t side;
};

class Simulation {
 public:
  Simulation(WheelsetSystem& system, const IntegratorSettings& settings);
  ~Simulation();

  /** Starts from `state` (e.g. WheelsetSystem::initialState()). **/
  void initialize(const SimTK::State& state);

  using StepCallback = std::function<void(const StepRecord&, const SimTK::State&)>;

  /** Integrates to t_end; after every accepted step computes the StepRecord and calls
  onStep. Throws RunError (with the time and track position) when a force element
  failed, the state is not finite or the integrator gives up; ContactLossError when a
  wheel leaves its rail and flight is not allowed. **/
  void advanceTo(double t_end_s, const StepCallback& onStep);

  const SimTK::State& state() const;
  long long stepsTaken() const;
  /** Whether this run steps the closed-form equations of motion (equations_of_motion). **/
  bool usesClosedForm() const;

 private:
  /** Failure, contact loss, then onStep, for one reported state. **/
  void report(const StepRecord& rec, const SimTK::State& s, const StepCallback& onStep) const;
  void advanceClosedForm(double t_end_s, const StepCallback& onStep);
  void stepClosedForm();
  void interpolateClosedForm(double t_s);

  WheelsetSystem& system_;
  IntegratorSettings settings_;
  std::unique_ptr<SimTK::Integrator> integrator_;
  /** Closed form: the state y at the end of the last step t_ and its derivative f_, the
  step's start t_start_, y0_, f0_, stage scratch, the last reported time and whether the last step
  has yet to be reported (a report time fell inside it). **/
  bool closed_form_ = false;
  SimTK::State state_;
  double t_ = 0.0, t_start_ = 0.0, t_reported_ = 0.0;
  bool pending_ = false;
  std::vector<double> y_, f_, y0_, f0_, stage_, fa_, fb_, y_report_;
  long long steps_ = 0;
  /** Consecutive steps at the minimum step size (error control only). **/
  int forced_steps_ = 0;
  static constexpr int kForcedStepLimit = 100;
};

}  // namespace polywear::model
