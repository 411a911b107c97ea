#include "analysis/fourier.h"

#include <cmath>
#include <memory>

namespace polywear::analysis {

namespace {
constexpr double kPi = 3.14159265358979323846;

/** cos and sin of 2π k / M, k < M. **/
struct Twiddles {
  std::vector<double> c, s;
  explicit Twiddles(std::size_t M) : c(M), s(M) {
    for (std::size_t k = 0; k < M; ++k) {
      const long double th = 2.0L * kPi * static_cast<long double>(k) / static_cast<long double>(M);
      c[k] = static_cast<double>(std::cos(th));
      s[k] = static_cast<double>(std::sin(th));
    }
  }
};

/** The twiddles of M points, computed once per thread for the last M asked for (the
analyses take the coefficients of many channels on one grid). **/
const Twiddles& twiddlesOf(std::size_t M) {
  thread_local std::unique_ptr<Twiddles> last;
  if (!last || last->c.size() != M) last = std::make_unique<Twiddles>(M);
  return *last;
}

/** c_n of x on M = x.size() > 0 points. Direct sums with exact angle indices (j·n mod M):
for the few tens of orders kept this is as fast as an FFT and the angle carries no
accumulated round-off. **/
std::complex<double> coefficientOf(const std::vector<double>& x, const Twiddles& tw, int n) {
  const std::size_t M = x.size();
  long double re = 0, im = 0;
  std::size_t k = 0;
  for (std::size_t j = 0; j < M; ++j) {
    re += x[j] * tw.c[k];
    im -= x[j] * tw.s[k];
    k += static_cast<std::size_t>(n);
    if (k >= M) k %= M;
  }
  return {static_cast<double>(2.0L * re / M), static_cast<double>(2.0L * im / M)};
}
}  // namespace

std::vector<std::complex<double>> calcOrderCoefficients(const std::vector<double>& x,
                                                        int max_order) {
  std::vector<std::complex<double>> c(static_cast<std::size_t>(max_order) + 1, 0.0);
  if (x.empty()) return c;
  const std::size_t M = x.size();
  const Twiddles& tw = twiddlesOf(M);
  // Four orders per pass over x: their sums are independent chains that the processor
  // overlaps, and each is the same sequence of operations as coefficientOf (same bits).
  int n = 0;
  for (; n + 3 <= max_order && static_cast<std::size_t>(n + 3) < M; n += 4) {
    long double re[4] = {0, 0, 0, 0}, im[4] = {0, 0, 0, 0};
    std::size_t k[4] = {0, 0, 0, 0};
    for (std::size_t j = 0; j < M; ++j)
      for (int q = 0; q < 4; ++q) {
        re[q] += x[j] * tw.c[k[q]];
        im[q] -= x[j] * tw.s[k[q]];
        k[q] += static_cast<std::size_t>(n + q);  // n + q < M: one subtraction wraps it
        if (k[q] >= M) k[q] -= M;
      }
    for (int q = 0; q < 4; ++q)
      c[static_cast<std::size_t>(n + q)] = std::complex<double>(
          static_cast<double>(2.0L * re[q] / M), static_cast<double>(2.0L * im[q] / M));
  }
  for (; n <= max_order; ++n) c[static_cast<std::size_t>(n)] = coefficientOf(x, tw, n);
  return c;
}

std::complex<double> calcOrderCoefficient(const std::vector<double>& x, int order) {
  if (x.empty()) return 0.0;
  return coefficientOf(x, twiddlesOf(x.size()), order);
}

OrderSpectrum calcOrderSpectrum(const std::vector<double>& x, int max_order) {
  const auto c = calcOrderCoefficients(x, max_order);
  OrderSpectrum s;
  s.amplitude.assign(c.size(), 0.0);
  s.phase_rad.assign(c.size(), 0.0);
  for (std::size_t n = 1; n < c.size(); ++n) {
    s.amplitude[n] = std::abs(c[n]);
    // A sin(nθ + ϕ) = Re(A e^{i(ϕ − π/2)} e^{inθ}) ⇒ ϕ = arg(c_n) + π/2.
    double ph = std::arg(c[n]) + kPi / 2.0;
    if (ph > kPi) ph -= 2.0 * kPi;
    s.phase_rad[n] = s.amplitude[n] > 0.0 ? ph : 0.0;
  }
  return s;
}

double lanczosSigma(int order, int max_order) {
  const double u = kPi * static_cast<double>(order) / static_cast<double>(max_order + 1);
  return order == 0 ? 1.0 : std::sin(u) / u;
}

void applyLanczosSigma(std::vector<std::complex<double>>& c, int max_order) {
  for (int n = 1; n <= max_order && static_cast<std::size_t>(n) < c.size(); ++n)
    c[static_cast<std::size_t>(n)] *= lanczosSigma(n, max_order);
}

std::vector<double> synthesiseSeries(const std::vector<std::complex<double>>& c, std::size_t M) {
  std::vector<double> y(M, 0.0);
  if (M == 0) return y;
  const Twiddles& tw = twiddlesOf(M);
  std::size_t n = 1;
  // Four orders per pass over the grid, each point's terms added in order of n as one
  // order per pass would add them (the same bits).
  for (; n + 3 < c.size() && n + 3 < M; n += 4) {
    const std::complex<double> c0 = c[n], c1 = c[n + 1], c2 = c[n + 2], c3 = c[n + 3];
    std::size_t k0 = 0, k1 = 0, k2 = 0, k3 = 0;
    for (std::size_t j = 0; j < M; ++j) {
      double v = y[j];
      v += c0.real() * tw.c[k0] - c0.imag() * tw.s[k0];
      v += c1.real() * tw.c[k1] - c1.imag() * tw.s[k1];
      v += c2.real() * tw.c[k2] - c2.imag() * tw.s[k2];
      v += c3.real() * tw.c[k3] - c3.imag() * tw.s[k3];
      y[j] = v;
      // n + q < M: one subtraction wraps each index
      k0 += n;
      if (k0 >= M) k0 -= M;
      k1 += n + 1;
      if (k1 >= M) k1 -= M;
      k2 += n + 2;
      if (k2 >= M) k2 -= M;
      k3 += n + 3;
      if (k3 >= M) k3 -= M;
    }
  }
  for (; n < c.size(); ++n) {
    const std::complex<double> cn = c[n];
    std::size_t k = 0;
    for (std::size_t j = 0; j < M; ++j) {
      y[j] += cn.real() * tw.c[k] - cn.imag() * tw.s[k];
      k += n;
      if (k >= M) k %= M;
    }
  }
  return y;
}

std::vector<double> calcTruncatedSeries(const std::vector<double>& x, int max_order, bool lanczos) {
  std::vector<std::complex<double>> c = calcOrderCoefficients(x, max_order);
  if (lanczos) applyLanczosSigma(c, max_order);
  return synthesiseSeries(c, x.size());
}

double roughnessLevel_dB(double amplitude_m) {
  return 20.0 * std::log10(amplitude_m / 1e-6);
}

}  // namespace polywear::analysis

namespace polywear::analysis {

std::vector<double> updateOor(const std::vector<double>& oor, const std::vector<double>& wear,
                              double k, int max_order, bool lanczos,
                              std::vector<double>* filtered) {
  const std::vector<double> W = calcTruncatedSeries(wear, max_order, lanczos);
  std::vector<double> out(oor.size());
  for (std::size_t j = 0; j < oor.size(); ++j) out[j] = oor[j] - k * W[j];
  if (filtered) *filtered = W;
  return out;
}

}  // namespace polywear::analysis
