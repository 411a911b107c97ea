#include "model/simulation.h"

#include <cmath>
#include <cstdio>

#include "core/schema.h"
#include "core/text.h"
#include "model/watchdog.h"

namespace polywear::model {

using namespace SimTK;

const ParameterTable<IntegratorSettings>& integratorParameters() {
  static const ParameterTable<IntegratorSettings> table = [] {
    using P = IntegratorSettings;
    ParameterTable<P> t;
    t.add("method", &P::method)
        .keyword("enum", Json::array({"rk2", "rk3", "rk_merson", "rk_feldberg", "verlet", "euler",
                                      "semi_explicit_euler2", "cpodes"}))
        .def("rk_merson")
        .describe(
            "Simbody integrator (the default follows the accuracy study in "
            "models/vehicles/README.md)");
    t.add("fixed_step_s", &P::fixed_step_s)
        .min(0)
        .max(0.01)
        .def(2.5e-4)
        .unit("s")
        .describe("fixed step size; 0 selects error control with `accuracy`");
    t.add("accuracy", &P::accuracy)
        .above(0)
        .max(0.1)
        .def(1e-6)
        .describe("relative accuracy of the error-controlled integrators");
    t.add("max_step_s", &P::max_step_s)
        .min(0)
        .def(0)
        .unit("s")
        .describe("largest step of the error-controlled integrators (0: none)");
    t.add("min_step_s", &P::min_step_s)
        .min(0)
        .max(1e-3)
        .def(1e-8)
        .unit("s")
        .describe(
            "smallest step of the error-controlled integrators; 100 steps in a row at this size "
            "mean the accuracy cannot be met, which stops the run (exit 3) instead of crawling "
            "on (0: no limit)");
    t.add("internal_step_limit", &P::internal_step_limit)
        .min(10)
        .def(100000)
        .describe("steps per call before an integrator reports back");
    t.add("equations_of_motion", &P::equations_of_motion)
        .keyword("enum", Json::array({"closed_form", "simbody"}))
        .def("closed_form")
        .describe(
            "closed_form: rk_merson at a fixed step evaluates the model's equations of motion "
            "written out (the wheelset on the sleeper's vertical slider; the same forces, "
            "equal to Simbody's realisation to round-off) and steps as Simbody's integrator "
            "does, without Simbody's realisation chain; any other method or model runs on "
            "Simbody. simbody: always Simbody's realisation and integrator");
    return t;
  }();
  return table;
}

IntegratorSettings defaultIntegratorSettings() {
  return integratorParameters().defaults();
}

namespace {
std::unique_ptr<Integrator> makeIntegrator(const std::string& m, const MultibodySystem& sys) {
  if (m == "rk2") return std::make_unique<RungeKutta2Integrator>(sys);
  if (m == "rk3") return std::make_unique<RungeKutta3Integrator>(sys);
  if (m == "rk_merson") return std::make_unique<RungeKuttaMersonIntegrator>(sys);
  if (m == "rk_feldberg") return std::make_unique<RungeKuttaFeldbergIntegrator>(sys);
  if (m == "verlet") return std::make_unique<VerletIntegrator>(sys);
  if (m == "euler") return std::make_unique<ExplicitEulerIntegrator>(sys);
  if (m == "semi_explicit_euler2") return std::make_unique<SemiExplicitEuler2Integrator>(sys);
  if (m == "cpodes") return std::make_unique<CPodesIntegrator>(sys);
  throw InputError("", {{"/integrator/method", "unknown integrator '" + m + "'"}});
}
}  // namespace

Simulation::Simulation(WheelsetSystem& system, const IntegratorSettings& settings)
    : system_(system), settings_(settings) {
  closed_form_ = settings_.equations_of_motion == "closed_form" &&
                 settings_.method == "rk_merson" && settings_.fixed_step_s > 0.0 &&
                 system_.hasClosedFormDynamics();
  if (closed_form_) return;
  integrator_ = makeIntegrator(settings_.method, system_.system());
  if (settings_.fixed_step_s > 0.0) {
    integrator_->setFixedStepSize(settings_.fixed_step_s);
  } else {
    integrator_->setAccuracy(settings_.accuracy);
    if (settings_.max_step_s > 0.0) integrator_->setMaximumStepSize(settings_.max_step_s);
    if (settings_.min_step_s > 0.0) integrator_->setMinimumStepSize(settings_.min_step_s);
  }
  integrator_->setInternalStepLimit(settings_.internal_step_limit);
  integrator_->setReturnEveryInternalStep(true);
}

Simulation::~Simulation() = default;

namespace {
std::string significant(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/** Extent of the stability region of each explicit method on the negative real axis
(Hairer & Wanner, Solving ODEs II, §IV.2; Merson from its stability polynomial). **/
double realStabilityLimit(const std::string& method) {
  if (method == "euler" || method == "rk2") return 2.0;
  if (method == "rk3") return 2.51;
  if (method == "rk_merson") return 3.5;
  if (method == "rk_feldberg") return 3.0;
  return 0.0;  // implicit or not characterised here
}
}  // namespace

void Simulation::initialize(const State& state) {
  system_.clearFailure();
  // The creep forces damp the wheelset's spin and translations with rates ∝ 1/V; at low
  // speed they make the system stiff for an explicit fixed step. Refuse a step that would
  // blow up instead of failing later with contact loss.
  const double limit = realStabilityLimit(settings_.method);
  if (settings_.fixed_step_s > 0.0 && limit > 0.0) {
    const double rate = system_.calcCreepDampingRate(state);
    if (rate * settings_.fixed_step_s > 0.9 * limit)
      throw InputError(
          "", {{"/integrator/fixed_step_s",
                "a fixed step of " + formatNumber(settings_.fixed_step_s) +
                    " s is unstable here: the creep "
                    "forces damp the wheelset at up to " +
                    formatNumber(std::round(rate)) + " 1/s at " +
                    formatNumber(system_.run().speed_m_s * 3.6) + " km/h, and " + settings_.method +
                    " needs step × rate < " + formatNumber(limit) +
                    "; use fixed_step_s <= " + significant(0.9 * limit / rate) + " s"}});
  }
  if (closed_form_) {
    const int n = system_.stateSize();
    state_ = state;
    const Vector& y = state.getY();
    t_ = state.getTime();
    y_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) y_[static_cast<std::size_t>(i)] = y[i];
    f_.resize(y_.size());
    for (std::vector<double>* v : {&y0_, &f0_, &stage_, &fa_, &fb_, &y_report_})
      v->resize(y_.size());
    system_.calcClosedFormDerivatives(t_, y_.data(), f_.data());
    t_reported_ = t_;
    pending_ = false;
    return;
  }
  integrator_->initialize(state);
}

const State& Simulation::state() const {
  if (closed_form_) return state_;
  return integrator_->getState();
}

bool Simulation::usesClosedForm() const {
  return closed_form_;
}

void Simulation::stepClosedForm() {
  // Runge–Kutta–Merson, as Simbody's RungeKuttaMersonIntegrator takes a fixed step (Hairer,
  // Nørsett & Wanner, Solving ODEs I, table 4.1): stages at h/3, h/3, h/2 and h, the 4th
  // order solution propagated, f0 the derivative left from the end of the last step.
  const double h = settings_.fixed_step_s;
  const double t0 = t_;
  t_start_ = t0;
  const std::size_t n = y_.size();
  y0_.swap(y_);
  f0_.swap(f_);
  const std::vector<double>& y0 = y0_;
  const std::vector<double>& f0 = f0_;
  for (std::size_t i = 0; i < n; ++i) stage_[i] = y0[i] + (h / 3) * f0[i];
  system_.calcClosedFormDerivatives(t0 + h / 3, stage_.data(), fa_.data());  // f1
  for (std::size_t i = 0; i < n; ++i) stage_[i] = y0[i] + (h / 6) * (f0[i] + fa_[i]);
  system_.calcClosedFormDerivatives(t0 + h / 3, stage_.data(), fa_.data());  // f2
  for (std::size_t i = 0; i < n; ++i) stage_[i] = y0[i] + (h / 8) * (f0[i] + 3 * fa_[i]);
  system_.calcClosedFormDerivatives(t0 + h / 2, stage_.data(), fb_.data());  // f3
  for (std::size_t i = 0; i < n; ++i)
    stage_[i] = y0[i] + (h / 2) * (f0[i] - 3 * fa_[i] + 4 * fb_[i]);
  const double t1 = t0 + h;
  system_.calcClosedFormDerivatives(t1, stage_.data(), fa_.data());  // f4
  y_.resize(n);
  for (std::size_t i = 0; i < n; ++i) y_[i] = y0[i] + (h / 6) * (f0[i] + 4 * fb_[i] + fa_[i]);
  t_ = t1;
  f_.resize(n);
  system_.calcClosedFormDerivatives(t_, y_.data(), f_.data());  // f0 of the next step
}

void Simulation::interpolateClosedForm(double t) {
  // Cubic Hermite between the step's ends (Hairer, Nørsett & Wanner, Solving ODEs I,
  // p. 190), as Simbody reports a time inside a step.
  const double t0 = t_start_;
  const double h = t_ - t0, d = (t - t0) / h;
  const double cy1 = d * d * (3 - 2 * d), cy0 = 1 - cy1;
  const double hdd1 = h * d * (d - 1), cf1 = hdd1 * d, cf0 = cf1 - hdd1;
  for (std::size_t i = 0; i < y_.size(); ++i)
    y_report_[i] = cy0 * y0_[i] + cy1 * y_[i] + cf0 * f0_[i] + cf1 * f_[i];
}
long long Simulation::stepsTaken() const {
  return steps_;
}

void Simulation::advanceTo(double t_end, const StepCallback& onStep) {
  if (closed_form_) {
    advanceClosedForm(t_end, onStep);
    return;
  }
  StepRecord rec;
  const double V = system_.run().speed_m_s;
  auto position = [&](double t) { return system_.run().track_start_m + V * t; };
  while (integrator_->getTime() < t_end - 1e-12 * std::max(1.0, t_end)) {
    const double t_before = integrator_->getTime();
    Integrator::SuccessfulStepStatus status;
    try {
      const watchdog::Scope watch("integrator step", t_before, position(t_before));
      status = integrator_->stepTo(t_end);
    } catch (const std::exception& e) {
      if (!system_.failure().empty()) throw RunError(system_.failure());
      throw RunError("the integrator failed at t = " + formatNumber(t_before) +
                     " s, track position " + formatNumber(position(t_before)) + " m: " + e.what());
    }
    if (!system_.failure().empty()) throw RunError(system_.failure());
    const State& s = integrator_->getState();
    if (status == Integrator::StartOfContinuousInterval) continue;
    if (s.getTime() <= t_before) {
      if (status == Integrator::ReachedStepLimit) continue;
      throw RunError("the integrator made no progress at t = " + formatNumber(t_before) + " s (" +
                     Integrator::getSuccessfulStepStatusString(status) + ")");
    }
    const Vector& y = s.getY();
    for (int i = 0; i < y.size(); ++i)
      if (!std::isfinite(y[i]))
        throw RunError("the state became non-finite at t = " + formatNumber(s.getTime()) +
                       " s, track position " + formatNumber(position(s.getTime())) +
                       " m (a force or the step size is out of hand)");
    // Simbody clamps the step to the minimum and goes on, however far from the accuracy
    // it is; a run of such forced steps is how a failure to converge shows.
    if (settings_.fixed_step_s <= 0.0 && settings_.min_step_s > 0.0) {
      const bool forced =
          s.getTime() - t_before <= settings_.min_step_s * (1.0 + 1e-6) && s.getTime() < t_end;
      forced_steps_ = forced ? forced_steps_ + 1 : 0;
      if (forced_steps_ >= kForcedStepLimit)
        throw RunError(
            "the integrator did not converge at t = " + formatNumber(s.getTime()) +
            " s, track position " + formatNumber(position(s.getTime())) +
            " m: " + std::to_string(kForcedStepLimit) +
            " steps in a row at integrator.min_step_s = " + formatNumber(settings_.min_step_s) +
            " s could not meet the accuracy " + formatNumber(settings_.accuracy) +
            " (a force that jumps, or one out of hand)");
    }
    ++steps_;
    system_.calcStepRecord(s, rec);
    report(rec, s, onStep);
    if (integrator_->isSimulationOver()) break;
  }
}

void Simulation::report(const StepRecord& rec, const State& s, const StepCallback& onStep) const {
  if (!system_.failure().empty()) throw RunError(system_.failure());
  if (!system_.run().allow_flight)
    for (std::uint32_t side = 0; side < 2; ++side)
      if (!rec.contact[side].in_contact) {
        onStep(rec, s);
        throw ContactLossError(std::string(side == 0 ? "left" : "right") +
                                   " wheel lost contact at t = " + formatNumber(rec.time_s) +
                                   " s, track position " +
                                   formatNumber(rec.contact[side].track_position_m) + " m",
                               rec.time_s, rec.contact[side].track_position_m, side);
      }
  onStep(rec, s);
}

void Simulation::advanceClosedForm(double t_end, const StepCallback& onStep) {
  StepRecord rec;
  const double V = system_.run().speed_m_s;
  auto position = [&](double t) { return system_.run().track_start_m + V * t; };
  // Steps of the fixed size from the start, whatever the report times; a report time
  // inside a step is reported by interpolation and the step itself at the next call,
  // which is how Simbody's integrator returns every internal step.
  while (t_reported_ < t_end - 1e-12 * std::max(1.0, t_end)) {
    if (!pending_) {
      const double t_before = t_;
      {
        const watchdog::Scope watch("integrator step", t_before, position(t_before));
        stepClosedForm();
      }
      if (!system_.failure().empty()) throw RunError(system_.failure());
      for (double v : y_)
        if (!std::isfinite(v))
          throw RunError("the state became non-finite at t = " + formatNumber(t_) +
                         " s, track position " + formatNumber(position(t_)) +
                         " m (a force or the step size is out of hand)");
      pending_ = true;
    }
    const double* y = y_.data();
    double t = t_;
    if (t_end < t_) {  // inside the step: an interpolated report, the step stays pending
      interpolateClosedForm(t_end);
      y = y_report_.data();
      t = t_end;
    } else {
      pending_ = false;
    }
    ++steps_;  // every report, as on the Simbody path
    t_reported_ = t;
    system_.setStateY(state_, t, y);
    system_.calcStepRecord(t, y, rec);
    report(rec, state_, onStep);
  }
}

}  // namespace polywear::model
