#include "model/linearisation.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace polywear::model {

using namespace SimTK;

namespace {
constexpr double kTwoPi = 6.283185307179586476925;

bool isSpinAngle(const WheelsetSystem::Coordinate& c) {
  return c.body == "wheelset" && c.direction == "spin";
}

/** The entries of x = [q without the spin angle; u] of a system, and ẋ of a state. **/
struct StateEntries {
  struct Entry {
    bool q;
    int index;
    WheelsetSystem::Coordinate coordinate;
  };
  std::vector<Entry> entries;

  explicit StateEntries(const WheelsetSystem& system) {
    const std::vector<WheelsetSystem::Coordinate> coords = system.coordinates();
    for (const auto& c : coords)
      if (!isSpinAngle(c)) entries.push_back({true, c.q_index, c});
    for (const auto& c : coords) entries.push_back({false, c.u_index, c});
  }
  int size() const { return static_cast<int>(entries.size()); }

  /** ẋ of state s (realized here to Acceleration). **/
  void rates(const WheelsetSystem& system, State& s, ::Eigen::VectorXd& out,
             const char* what) const {
    system.system().realize(s, Stage::Acceleration);
    if (!system.failure().empty()) throw RunError(std::string(what) + ": " + system.failure());
    out.resize(size());
    for (int i = 0; i < size(); ++i) {
      const Entry& e = entries[static_cast<std::size_t>(i)];
      out[i] = e.q ? s.getQDot()[e.index] : s.getUDot()[e.index];
    }
  }

  /** s += dx, entry by entry. **/
  void add(const WheelsetSystem& system, State& s, const ::Eigen::VectorXd& dx) const {
    for (int i = 0; i < size(); ++i) {
      const Entry& e = entries[static_cast<std::size_t>(i)];
      system.addToCoordinate(s, e.coordinate, !e.q, dx[i]);
    }
  }
};

/** ẋ at a state near s: one entry of x displaced and the spin angle turned. With
`closed_form`, from the closed-form equations of motion (the same as Simbody's to
round-off, and cheaper; only where the system has them), else from Simbody's
realisation. `what` names the caller in errors. **/
class NearbyRates {
 public:
  NearbyRates(const WheelsetSystem& system, const StateEntries& x, const State& s, bool closed_form,
              const char* what)
      : system_(system), x_(x), s_(s), closed_form_(closed_form), what_(what) {
    for (const auto& c : system.coordinates())
      if (isSpinAngle(c)) spin_ = c;
    if (!closed_form_) return;
    const Vector& y = s.getY();
    y0_.resize(static_cast<std::size_t>(y.size()));
    for (int i = 0; i < y.size(); ++i) y0_[static_cast<std::size_t>(i)] = y[i];
    y_ = y0_;
    ydot_.resize(y0_.size());
    const int nq = s.getNQ();
    for (const StateEntries::Entry& e : x.entries) pos_.push_back(e.q ? e.index : nq + e.index);
  }

  /** ẋ with entry j (< 0: none) displaced by `step` and the spin angle by `phi`. **/
  void rates(int j, double step, double phi, ::Eigen::VectorXd& out) {
    if (!closed_form_) {
      State sn = s_;
      if (j >= 0) {
        const StateEntries::Entry& e = x_.entries[static_cast<std::size_t>(j)];
        system_.addToCoordinate(sn, e.coordinate, !e.q, step);
      }
      if (phi != 0.0) system_.addToCoordinate(sn, spin_, false, phi);
      x_.rates(system_, sn, out, what_);
      return;
    }
    y_ = y0_;
    if (j >= 0) y_[static_cast<std::size_t>(pos_[static_cast<std::size_t>(j)])] += step;
    y_[static_cast<std::size_t>(spin_.q_index)] += phi;
    system_.calcClosedFormDerivatives(s_.getTime(), y_.data(), ydot_.data());
    if (!system_.failure().empty()) throw RunError(std::string(what_) + ": " + system_.failure());
    out.resize(x_.size());
    for (int i = 0; i < x_.size(); ++i)
      out[i] = ydot_[static_cast<std::size_t>(pos_[static_cast<std::size_t>(i)])];
  }

 private:
  const WheelsetSystem& system_;
  const StateEntries& x_;
  const State& s_;
  bool closed_form_;
  const char* what_;
  WheelsetSystem::Coordinate spin_;
  std::vector<double> y0_, y_, ydot_;
  std::vector<int> pos_;
};

/** A = ∂ẋ/∂x by central differences: steps of position_step for the coordinates, the
same per millisecond for the speeds. **/
::Eigen::MatrixXd centralDifferences(NearbyRates& near, const StateEntries& x,
                                     double position_step) {
  const int n = x.size();
  ::Eigen::MatrixXd A(n, n);
  ::Eigen::VectorXd fp, fm;
  for (int j = 0; j < n; ++j) {
    const double step =
        x.entries[static_cast<std::size_t>(j)].q ? position_step : position_step / 1e-3;
    near.rates(j, step, 0.0, fp);
    near.rates(j, -step, 0.0, fm);
    A.col(j) = (fp - fm) / (2.0 * step);
  }
  return A;
}

/** Sets both wheels round for its lifetime, and gives them back their OOR on every way
out. **/
class RoundWheels {
 public:
  explicit RoundWheels(WheelsetSystem& system)
      : system_(system), oor_{system.wheelOor(0), system.wheelOor(1)} {
    system_.setWheelOor(0, PeriodicGrid());
    system_.setWheelOor(1, PeriodicGrid());
  }
  ~RoundWheels() {
    system_.setWheelOor(0, oor_[0]);
    system_.setWheelOor(1, oor_[1]);
  }
  RoundWheels(const RoundWheels&) = delete;
  RoundWheels& operator=(const RoundWheels&) = delete;

 private:
  WheelsetSystem& system_;
  PeriodicGrid oor_[2];
};
}  // namespace

LinearisedSystem calcLinearisation(const WheelsetSystem& system, const State& s0,
                                   double position_step) {
  const StateEntries x(system);
  LinearisedSystem lin;
  for (const StateEntries::Entry& e : x.entries) {
    const WheelsetSystem::Coordinate& c = e.coordinate;
    lin.state_names.push_back(c.body + "_" + c.direction + "_" + c.unit + (e.q ? "" : "_per_s"));
    lin.body.push_back(c.body);
    lin.direction.push_back(c.direction);
    lin.is_coordinate.push_back(e.q);
  }
  // Simbody's realisation, whatever the system: the modes are Simbody's.
  NearbyRates near(system, x, s0, false, "linearisation");
  lin.A = centralDifferences(near, x, position_step);
  return lin;
}

State calcPeriodicState(WheelsetSystem& system, double theta0_rad, int orders, int samples,
                        double position_step) {
  if (orders < 1) return system.initialState(0.0, theta0_rad);
  if (samples <= 2 * orders) samples = 2 * orders + 2;
  const StateEntries x(system);
  const int n = x.size();
  const bool closed_form = system.hasClosedFormDynamics();
  // The running state with round wheels, and the system linearised about it.
  State s;
  ::Eigen::MatrixXd A;
  ::Eigen::VectorXd round;
  {
    const RoundWheels round_wheels(system);
    s = system.initialState(0.0, theta0_rad);
    NearbyRates near(system, x, s, closed_form, "periodic start");
    near.rates(-1, 0.0, 0.0, round);
    A = centralDifferences(near, x, position_step);
  }

  // The forcing of the OOR at the running state, F(θ) = ẋ(x_run, θ) − ẋ_round(x_run),
  // sampled over one turn of the spin angle (θ = θ0 + Ωt), and its Fourier coefficients
  // F_n (F = Σ F_n e^{inΩt}, n = ±1, ±2, …).
  std::vector<::Eigen::VectorXcd> Fn(static_cast<std::size_t>(orders) + 1,
                                     ::Eigen::VectorXcd::Zero(n));
  {
    NearbyRates near(system, x, s, closed_form, "periodic start");
    ::Eigen::VectorXd f;
    for (int k = 0; k < samples; ++k) {
      const double phi = kTwoPi * k / samples;
      near.rates(-1, 0.0, phi, f);
      f -= round;
      const ::Eigen::VectorXcd fc = f.cast<std::complex<double>>();
      for (int m = 1; m <= orders; ++m)
        Fn[static_cast<std::size_t>(m)] += fc * std::polar(1.0 / samples, -m * phi);
    }
  }

  // The periodic response of ẋ = A x + F(t): x(t) = Σ (inΩ − A)⁻¹ F_n e^{inΩt}; at t = 0
  // its real sum over ±n.
  double omega = 0.0;
  for (const auto& c : system.coordinates())
    if (isSpinAngle(c)) omega = s.getU()[c.u_index];
  // Plus one Newton step from the round wheels' initial state to their running
  // equilibrium: initialState leaves a small fore-and-aft and spin residual (ẋ_round ≠ 0)
  // that would otherwise drift on as a slow transient of its own.
  ::Eigen::VectorXd x0 = (-A).partialPivLu().solve(round);
  const ::Eigen::MatrixXcd Ac = A.cast<std::complex<double>>();
  for (int m = 1; m <= orders; ++m) {
    ::Eigen::MatrixXcd Z = -Ac;
    Z.diagonal().array() += std::complex<double>(0.0, m * omega);
    x0 += 2.0 * Z.partialPivLu().solve(Fn[static_cast<std::size_t>(m)]).real();
  }
  x.add(system, s, x0);
  return s;
}

std::vector<Mode> calcModes(const LinearisedSystem& lin) {
  ::Eigen::EigenSolver<::Eigen::MatrixXd> solver(lin.A, true);
  if (solver.info() != ::Eigen::Success)
    throw RunError("linearisation: the eigenvalue solver failed");
  const ::Eigen::VectorXcd values = solver.eigenvalues();
  const ::Eigen::MatrixXcd vectors = solver.eigenvectors();
  const int n = static_cast<int>(values.size());

  // The coordinates of a mode shape: every q entry, and the spin angle from the spin
  // rate (angle = rate / λ).
  std::vector<int> shape_rows;
  std::vector<std::string> shape_names;
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const bool spin_rate =
        !lin.is_coordinate[k] && lin.body[k] == "wheelset" && lin.direction[k] == "spin";
    if (lin.is_coordinate[k] || spin_rate) {
      shape_rows.push_back(i);
      shape_names.push_back(lin.body[k] + "_" + lin.direction[k]);
    }
  }

  std::vector<Mode> modes;
  for (int i = 0; i < n; ++i) {
    const std::complex<double> l = values[i];
    if (l.imag() < 0.0) continue;
    Mode m;
    m.eigenvalue = l;
    m.frequency_Hz = std::abs(l.imag()) / kTwoPi;
    m.undamped_frequency_Hz = std::abs(l) / kTwoPi;
    m.damping_ratio = std::abs(l) > 0.0 ? -l.real() / std::abs(l) : 0.0;
    m.shape_names = shape_names;
    double largest = 0.0;
    std::complex<double> ref = 1.0;
    for (std::size_t r = 0; r < shape_rows.size(); ++r) {
      const int row = shape_rows[r];
      std::complex<double> v = vectors(row, i);
      if (!lin.is_coordinate[static_cast<std::size_t>(row)])
        v = std::abs(l) > 0.0 ? v / l : std::complex<double>(0.0);
      m.shape.push_back(v);
      if (std::abs(v) > largest) {
        largest = std::abs(v);
        ref = v;
      }
    }
    if (largest > 0.0)
      for (std::complex<double>& v : m.shape) v /= ref;
    modes.push_back(std::move(m));
  }
  std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) {
    return a.undamped_frequency_Hz < b.undamped_frequency_Hz;
  });
  return modes;
}

double calcLargestGrowthRate(const LinearisedSystem& lin) {
  const ::Eigen::VectorXcd values =
      ::Eigen::EigenSolver<::Eigen::MatrixXd>(lin.A, false).eigenvalues();
  double largest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < values.size(); ++i) largest = std::max(largest, values[i].real());
  return largest;
}

}  // namespace polywear::model
