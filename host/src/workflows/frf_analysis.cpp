#include "workflows/frf_analysis.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "analysis/fourier.h"

namespace polywear::frf {

namespace {
constexpr double kPi = 3.14159265358979323846;

Complex orderCoefficient(const std::vector<double>& x, int order) {
  return analysis::calcOrderCoefficient(x, order);
}
}  // namespace

std::vector<ProbeGrids> runProbesInOrder(const std::vector<HarmonicExcitation>& requests,
                                         const Probe& probe) {
  std::vector<ProbeGrids> out;
  out.reserve(requests.size());
  for (const HarmonicExcitation& r : requests) out.push_back(probe(r));
  return out;
}

std::vector<Complex> calcOrderTransfers(const ProbeGrids& g, int order) {
  const Complex x = orderCoefficient(g.excitation, order);
  if (std::abs(x) == 0.0)
    throw std::invalid_argument("the excitation has no order " + std::to_string(order));
  std::vector<Complex> h;
  for (const std::vector<double>& r : g.responses) h.push_back(orderCoefficient(r, order) / x);
  return h;
}

std::vector<FrfPoint> calcSpeedSweepFrf(const SpeedSweepSettings& s, const Probe& probe,
                                        const ProbeRunner& runner) {
  std::vector<HarmonicExcitation> requests;
  for (double f : s.frequencies_Hz) {
    HarmonicExcitation e;
    e.speed_m_s = f * s.circumference_m / s.order;
    e.orders = {s.order};
    e.amplitudes_m = {s.amplitude_m};
    e.phases_rad = {0.0};
    requests.push_back(e);
  }
  const std::vector<ProbeGrids> grids = runner(requests, probe);
  std::vector<FrfPoint> points;
  for (std::size_t i = 0; i < requests.size(); ++i)
    points.push_back({s.frequencies_Hz[i], requests[i].speed_m_s, s.order,
                      calcOrderTransfers(grids[i], s.order)});
  return points;
}

std::vector<FrfPoint> calcMultiOrderFrf(const MultiOrderSettings& s, const Probe& probe,
                                        const ProbeRunner& runner) {
  std::vector<HarmonicExcitation> requests;
  for (int r = 0; r < s.realisations; ++r) {
    std::mt19937_64 rng(s.seed + static_cast<std::uint64_t>(r));
    HarmonicExcitation e;
    e.speed_m_s = s.speed_m_s;
    for (int n = s.first_order; n <= s.last_order; ++n) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      e.orders.push_back(n);
      e.amplitudes_m.push_back(
          s.amplitudes_m.empty() ? s.amplitude_m
                                 : s.amplitudes_m.at(static_cast<std::size_t>(n - s.first_order)));
      e.phases_rad.push_back(2.0 * kPi * u);
    }
    requests.push_back(e);
  }
  const std::vector<ProbeGrids> grids = runner(requests, probe);
  // The coefficients of every grid, orders 0..last_order, taken once.
  struct Coefficients {
    std::vector<Complex> excitation;
    std::vector<std::vector<Complex>> responses;
  };
  std::vector<Coefficients> coeffs;
  for (const ProbeGrids& g : grids) {
    Coefficients k;
    k.excitation = analysis::calcOrderCoefficients(g.excitation, s.last_order);
    for (const std::vector<double>& r : g.responses)
      k.responses.push_back(analysis::calcOrderCoefficients(r, s.last_order));
    coeffs.push_back(std::move(k));
  }
  std::vector<FrfPoint> points;
  for (int n = s.first_order; n <= s.last_order; ++n) {
    const std::size_t responses = grids.front().responses.size();
    const std::size_t un = static_cast<std::size_t>(n);
    std::vector<Complex> cross(responses, 0.0);
    double power = 0.0;
    for (const Coefficients& g : coeffs) {
      const Complex x = g.excitation[un];
      power += std::norm(x);
      for (std::size_t k = 0; k < responses; ++k) cross[k] += g.responses[k][un] * std::conj(x);
    }
    if (power == 0.0)
      throw std::invalid_argument("the excitation has no order " + std::to_string(n));
    for (Complex& c : cross) c /= power;
    points.push_back({n * s.speed_m_s / s.circumference_m, s.speed_m_s, n, cross});
  }
  return points;
}

double amplitudeOf(Complex h) {
  return std::abs(h);
}

double phaseDegOf(Complex h) {
  double p = std::arg(h) * 180.0 / kPi;
  if (p <= -180.0) p += 360.0;
  return p;
}

std::vector<double> calcTendency(const std::vector<Complex>& transfer) {
  std::vector<double> et;
  double peak = 0.0;
  for (Complex h : transfer) {
    et.push_back(-h.real());  // −cos(ϕ)·|H|
    peak = std::max(peak, std::abs(h.real()));
  }
  if (peak > 0.0)
    for (double& v : et) v /= peak;
  return et;
}

std::vector<double> findBoundaryFrequencies(const std::vector<double>& f,
                                            const std::vector<double>& et) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < f.size() && i + 1 < et.size(); ++i) {
    const double a = et[i], b = et[i + 1];
    if (a == 0.0 && i > 0 && (et[i - 1] > 0.0) != (b > 0.0) && b != 0.0) out.push_back(f[i]);
    if (a == 0.0 || b == 0.0 || (a > 0.0) == (b > 0.0)) continue;
    out.push_back(f[i] + (f[i + 1] - f[i]) * a / (a - b));
  }
  return out;
}

std::optional<double> interpolateTendency(const std::vector<double>& f,
                                          const std::vector<double>& et, double x) {
  if (f.empty() || x < f.front() || x > f.back()) return std::nullopt;
  const auto it = std::lower_bound(f.begin(), f.end(), x);
  const std::size_t j = static_cast<std::size_t>(it - f.begin());
  if (j == 0 || f[j] == x) return et[j];
  const double w = (x - f[j - 1]) / (f[j] - f[j - 1]);
  return et[j - 1] + w * (et[j] - et[j - 1]);
}

SpeedReport calcSpeedReport(const std::vector<double>& f, const std::vector<double>& et, double V,
                            double C, int max_order) {
  SpeedReport r;
  r.speed_m_s = V;
  for (double fb : findBoundaryFrequencies(f, et)) r.boundary_orders.push_back(fb * C / V);
  if (f.empty()) return r;
  double best = 0.0;
  for (int n = 1; n <= max_order && n * V / C <= f.back() * (1.0 + 1e-12); ++n) {
    const std::optional<double> t = interpolateTendency(f, et, std::min(n * V / C, f.back()));
    if (!t) continue;
    r.orders.push_back(n);
    r.tendency.push_back(*t);
    if (*t > 0.0) {
      r.growing_orders.push_back(n);
      if (*t > best) {
        best = *t;
        r.dominant_order = n;
      }
    }
  }
  return r;
}

std::optional<long long> calcRepeatRevolutions(double q, double tolerance,
                                               long long max_revolutions) {
  if (!(q > 0.0) || !std::isfinite(q)) return std::nullopt;
  // Convergents h/k of the continued fraction of q; the first within tolerance is n/m in
  // lowest terms (convergents are always coprime).
  long long h0 = 1, h1 = 0, k0 = 0, k1 = 1;  // h_{-1}, h_{-2}, k_{-1}, k_{-2}
  double x = q;
  for (int it = 0; it < 64; ++it) {
    const double a_d = std::floor(x);
    if (a_d > 1e15) break;
    const long long a = static_cast<long long>(a_d);
    const long long h = a * h0 + h1, k = a * k0 + k1;
    if (h > max_revolutions) break;
    if (std::abs(static_cast<double>(h) / static_cast<double>(k) - q) <= tolerance * q) return h;
    h1 = h0;
    h0 = h;
    k1 = k0;
    k0 = k;
    const double frac = x - a_d;
    if (frac <= 0.0) break;
    x = 1.0 / frac;
  }
  return std::nullopt;
}

std::vector<double> calcConvergence(const std::vector<std::vector<double>>& per_rev) {
  std::vector<double> out;
  if (per_rev.empty()) return out;
  const std::size_t M = per_rev.front().size();
  std::vector<double> sum(M, 0.0);
  for (std::size_t k = 0; k < per_rev.size(); ++k) {
    for (std::size_t j = 0; j < M; ++j) sum[j] += per_rev[k][j];
    double mean = 0.0;
    for (double v : sum) mean += v;
    mean /= static_cast<double>(M);
    double var = 0.0;
    for (double v : sum) var += (v - mean) * (v - mean);
    out.push_back(std::sqrt(var / static_cast<double>(M)) / static_cast<double>(k + 1));
  }
  return out;
}

}  // namespace polywear::frf
