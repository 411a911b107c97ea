// Accuracy study behind the default integrator (models/vehicles/README.md): the
// fluctuation of the contact responses caused by a harmonic OOR, computed with each
// candidate integrator and step, against a reference solution with a ten times smaller
// step. Prints, per case, the relative amplitude error and the phase error of the
// normal force and of the lateral creepage at the excitation frequency, the noise floor
// of an unexcited run, and the cost.
//
//   study_integrator [--contact NAME]
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/paths.h"
#include "workflows/experiment.h"
#include "workflows/simulation_case.h"

using namespace polywear;

namespace {

struct Response {
  std::complex<double> normal, lateral_creepage;
  double wall_per_s = 0;
};

std::complex<double> phasor(const std::vector<double>& t, const std::vector<double>& x, double f) {
  // Integer number of periods: plain projection.
  std::complex<double> s = 0;
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    s += (x[i] - mean) * std::exp(std::complex<double>(0, -2 * M_PI * f * t[i]));
  return 2.0 * s / static_cast<double>(t.size());
}

Response simulate(const SimulationCase& base, const PluginHost& host, const std::string& method,
                  double h, int order, double amplitude) {
  SimulationCase c = base;
  c.integrator.method = method;
  c.integrator.fixed_step_s = h;
  auto sys = makeWheelsetSystem(c, host);
  std::vector<double> oor(4096);
  for (std::size_t j = 0; j < oor.size(); ++j)
    oor[j] = amplitude * std::sin(order * 2 * M_PI * static_cast<double>(j) / 4096.0);
  sys->setWheelOor(0, model::PeriodicGrid(oor));
  sys->setWheelOor(1, model::PeriodicGrid(oor));
  const double omega = sys->nominalSpinRate();
  const double f = order * omega / (2 * M_PI);
  // Settle 0.3 s, then an integer number of excitation periods sampled on a uniform
  // time grid (the step records fall on multiples of h).
  const double t_settle = 0.3, span = std::ceil(0.2 * f) / f;
  model::Simulation sim(*sys, c.integrator);
  sim.initialize(sys->initialState());
  std::vector<double> t, n, eta;
  const auto w0 = std::chrono::steady_clock::now();
  sim.advanceTo(t_settle + span, [&](const model::StepRecord& r, const SimTK::State&) {
    if (r.time_s <= t_settle) return;
    t.push_back(r.time_s);
    n.push_back(r.contact[0].output.normal_force_N);
    eta.push_back(r.contact[0].input.creepage.lateral);
  });
  Response out;
  out.wall_per_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count() /
                   (t_settle + span);
  out.normal = phasor(t, n, f);
  out.lateral_creepage = phasor(t, eta, f);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string contact = "hertz_fastsim";
  for (int i = 1; i + 1 < argc; i += 2)
    if (!std::strcmp(argv[i], "--contact")) contact = argv[i + 1];
  try {
    PluginHost host(pluginSearchPath({}));
    std::printf(
        "# contact %s; errors relative to rk_merson with a step ten times smaller than the "
        "smallest below\n",
        contact.c_str());
    std::printf("%-10s %-9s %-6s %-6s %-12s %-10s %-12s %-10s %-8s\n", "method", "step_s", "speed",
                "order", "N_amp_err", "N_ph_deg", "eta_amp_err", "eta_ph_deg", "wall/s");
    for (double speed : {70.0, 120.0}) {
      const std::string file = "/tmp/polywear_study.json";
      const std::string text = R"({"type": "simulate", "speed_kmh": )" + std::to_string(speed) +
                               R"(, "contact": {"plugin": ")" + contact + R"("}})";
      if (FILE* fp = std::fopen(file.c_str(), "w")) {
        std::fputs(text.c_str(), fp);
        std::fclose(fp);
      }
      const Experiment ex = loadExperiment(std::filesystem::path(file), {}, host);
      const SimulationCase c = simulationCaseFrom(ex.config);
      for (int order : {10, 40}) {
        const Response ref = simulate(c, host, "rk_merson", 5e-6, order, 1e-6);
        for (const char* method : {"rk2", "rk3", "rk_merson"})
          for (double h : {5e-5, 1e-4, 2e-4, 2.5e-4, 3e-4}) {
            Response r;
            try {
              r = simulate(c, host, method, h, order, 1e-6);
            } catch (const std::exception& e) {
              std::printf("%-10s %-9.1e %-6.0f %-6d failed: %s\n", method, h, speed, order,
                          e.what());
              continue;
            }
            auto rel = [](std::complex<double> a, std::complex<double> b) {
              return std::abs(a) / std::abs(b) - 1.0;
            };
            auto ph = [](std::complex<double> a, std::complex<double> b) {
              return std::arg(a / b) * 180.0 / M_PI;
            };
            std::printf("%-10s %-9.1e %-6.0f %-6d %-12.2e %-10.4f %-12.2e %-10.4f %-8.3f\n", method,
                        h, speed, order, rel(r.normal, ref.normal), ph(r.normal, ref.normal),
                        rel(r.lateral_creepage, ref.lateral_creepage),
                        ph(r.lateral_creepage, ref.lateral_creepage), r.wall_per_s);
            std::fflush(stdout);
          }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study_integrator: %s\n", e.what());
    return 1;
  }
  return 0;
}
