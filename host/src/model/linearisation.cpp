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
}  // namespace

LinearisedSystem calcLinearisation(const WheelsetSystem& system, const State& s0,
                                   double position_step) {
  const std::vector<WheelsetSystem::Coordinate> coords = system.coordinates();
  LinearisedSystem lin;
  // x = [q without the spin angle; u]
  struct Entry {
    bool q;
    int index;
    double step;
    WheelsetSystem::Coordinate coordinate;
  };
  std::vector<Entry> entries;
  for (const auto& c : coords) {
    if (isSpinAngle(c)) continue;
    entries.push_back({true, c.q_index, position_step, c});
    lin.state_names.push_back(c.body + "_" + c.direction + "_" + c.unit);
    lin.body.push_back(c.body);
    lin.direction.push_back(c.direction);
    lin.is_coordinate.push_back(true);
  }
  for (const auto& c : coords) {
    entries.push_back({false, c.u_index, position_step / 1e-3, c});
    lin.state_names.push_back(c.body + "_" + c.direction + "_" + c.unit + "_per_s");
    lin.body.push_back(c.body);
    lin.direction.push_back(c.direction);
    lin.is_coordinate.push_back(false);
  }
  const int n = static_cast<int>(entries.size());
  const MultibodySystem& mbs = system.system();

  auto rates = [&](State& s, ::Eigen::VectorXd& out) {
    mbs.realize(s, Stage::Acceleration);
    if (!system.failure().empty()) throw RunError("linearisation: " + system.failure());
    out.resize(n);
    for (int i = 0; i < n; ++i)
      out[i] = entries[static_cast<std::size_t>(i)].q
                   ? s.getQDot()[entries[static_cast<std::size_t>(i)].index]
                   : s.getUDot()[entries[static_cast<std::size_t>(i)].index];
  };

  lin.A.resize(n, n);
  ::Eigen::VectorXd fp, fm;
  for (int j = 0; j < n; ++j) {
    const Entry& e = entries[static_cast<std::size_t>(j)];
    State sp = s0, sm = s0;
    system.addToCoordinate(sp, e.coordinate, !e.q, e.step);
    system.addToCoordinate(sm, e.coordinate, !e.q, -e.step);
    rates(sp, fp);
    rates(sm, fm);
    lin.A.col(j) = (fp - fm) / (2.0 * e.step);
  }
  return lin;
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
  const ::Eigen::VectorXcd values = ::Eigen::EigenSolver<::Eigen::MatrixXd>(lin.A, false).eigenvalues();
  double largest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < values.size(); ++i) largest = std::max(largest, values[i].real());
  return largest;
}

}  // namespace polywear::model
