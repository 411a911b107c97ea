// Wall seconds per simulated second of the reference wheelset at 70 km/h with the
// hertz_fastsim contact and the default integrator, single thread; and the number of
// force evaluations per simulated second. `--equations simbody` runs the same case on
// Simbody's realisation and integrator instead of the closed-form equations of motion.
//
//   bench_model [--contact NAME] [--seconds S] [--speed-kmh V] [--equations closed_form|simbody]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/paths.h"
#include "workflows/experiment.h"
#include "workflows/simulation_case.h"

using namespace polywear;

int main(int argc, char** argv) {
  std::string contact = "hertz_fastsim";
  std::string equations = "closed_form";
  double seconds = 2.0, speed = 70.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--contact")) contact = argv[i + 1];
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--speed-kmh")) speed = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--equations")) equations = argv[i + 1];
  }
  try {
    PluginHost host(pluginSearchPath({}));
    // The reference model with a 10 µm order-10 OOR so that the contact works.
    const std::string text = R"({"type": "simulate", "speed_kmh": )" + std::to_string(speed) +
                             R"(, "contact": {"plugin": ")" + contact + R"("}})";
    const std::string file = "/tmp/polywear_bench_model.json";
    if (FILE* f = std::fopen(file.c_str(), "w")) {
      std::fputs(text.c_str(), f);
      std::fclose(f);
    }
    const Experiment ex = loadExperiment(std::filesystem::path(file), {}, host);
    SimulationCase c = simulationCaseFrom(ex.config);
    c.integrator.equations_of_motion = equations;
    auto sys = makeWheelsetSystem(c, host);
    std::vector<double> oor(4096);
    for (std::size_t j = 0; j < oor.size(); ++j)
      oor[j] = 10e-6 * std::sin(10 * 2 * M_PI * static_cast<double>(j) / 4096.0);
    sys->setWheelOor(0, model::PeriodicGrid(oor));
    sys->setWheelOor(1, model::PeriodicGrid(oor));
    model::Simulation sim(*sys, c.integrator);
    sim.initialize(sys->initialState());
    const auto t0 = std::chrono::steady_clock::now();
    sim.advanceTo(seconds, [](const model::StepRecord&, const SimTK::State&) {});
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("reference wheelset, %s, %.0f km/h, integrator %s fixed step %g s, %s\n",
                contact.c_str(), speed, c.integrator.method.c_str(), c.integrator.fixed_step_s,
                sim.usesClosedForm() ? "closed-form equations of motion"
                                     : "Simbody's realisation and integrator");
    std::printf("simulated %.3f s in %.3f s wall: %.3f wall s per simulated s (target <= 0.5)\n",
                seconds, wall, wall / seconds);
    std::printf(
        "steps per simulated s: %.0f; contact force evaluations per simulated s: %.0f (both wheels "
        "counted)\n",
        static_cast<double>(sim.stepsTaken()) / seconds,
        static_cast<double>(sys->forceEvaluations()) / seconds);
    std::printf("contact solutions shared by a step record and a force evaluation: %lld of %lld\n",
                sys->recordCacheHits(), 2 * sim.stepsTaken());
    std::printf("wall time per contact force evaluation incl. Simbody overhead: %.2f us\n",
                1e6 * wall / static_cast<double>(sys->forceEvaluations()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_model: %s\n", e.what());
    return 1;
  }
  return 0;
}
