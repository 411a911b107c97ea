// Wall time per iteration of the evolution loop: the built-in default (5 revolutions)
// and one 1000-revolution iteration of the full FRA class 5 case, with --jobs 1 and 2.
//
//   bench_evolution [--skip-fra]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>

#include "core/paths.h"
#include "workflows/experiment.h"

using namespace polywear;
namespace fs = std::filesystem;

namespace {
double runOnce(const PluginHost& host, const std::optional<fs::path>& file,
               std::vector<std::string> overrides, int jobs) {
  const Experiment ex = loadExperiment(file, overrides, host);
  RunOptions opt;
  opt.jobs = jobs;
  opt.quiet = true;
  opt.out_dir =
      fs::temp_directory_path() / ("polywear_bench_evolution_" + std::to_string(::getpid()));
  Progress progress(true);
  const auto t0 = std::chrono::steady_clock::now();
  runExperiment(ex, host, opt, progress);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::error_code ec;
  fs::remove_all(*opt.out_dir, ec);
  return wall;
}
}  // namespace

int main(int argc, char** argv) {
  const bool skip_fra = argc > 1 && !std::strcmp(argv[1], "--skip-fra");
  try {
    PluginHost host(pluginSearchPath({}));
    for (int jobs : {1, 2}) {
      const double w = runOnce(host, std::nullopt, {}, jobs);
      std::printf(
          "default experiment (10 iterations of 5 revolutions, 70 km/h), --jobs %d: %.2f s in all, "
          "%.2f s per "
          "iteration (target: whole run under 120 s)\n",
          jobs, w, w / 10.0);
      std::fflush(stdout);
    }
    if (!skip_fra) {
      const fs::path fra =
          modelsDir() / "experiments" / "evolution_fra5_full_sleepers_1000rev.json";
      for (int jobs : {1, 2}) {
        const double w = runOnce(host, fra, {"evolution.iterations=1"}, jobs);
        std::printf(
            "full FRA class 5 + sleepers + 1%% OOR, one iteration of 1000 revolutions (4 "
            "segments), --jobs %d: "
            "%.1f s (target with --jobs 2: <= 180 s)\n",
            jobs, w);
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_evolution: %s\n", e.what());
    return 1;
  }
  return 0;
}
