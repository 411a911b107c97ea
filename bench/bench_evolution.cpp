// Wall time per iteration of the evolution loop: the built-in default (5 revolutions)
// and one 1000-revolution iteration of the full FRA class 5 case, with --jobs 1 and 2;
// and the default by both methods (METHOD §3.1) in the same run, with their ratio: the
// methods run in turn, --rounds times (default 3), and the fastest run of each counts (the
// one the machine disturbed least).
//
//   bench_evolution [--skip-fra] [--methods-only] [--rounds N]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/json_io.h"
#include "core/paths.h"
#include "workflows/experiment.h"

using namespace polywear;
namespace fs = std::filesystem;

namespace {
/** Wall time of the whole run; `loop_s` (if not null) gets the summary's wall_time_s, the
time of the iterations without the writing of results and figures. **/
double runOnce(const PluginHost& host, const std::optional<fs::path>& file,
               std::vector<std::string> overrides, int jobs, double* loop_s = nullptr) {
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
  if (loop_s) *loop_s = readJsonFile(*opt.out_dir / "summary.json")["wall_time_s"].get<double>();
  std::error_code ec;
  fs::remove_all(*opt.out_dir, ec);
  return wall;
}
}  // namespace

int main(int argc, char** argv) {
  bool skip_fra = false, methods_only = false;
  int rounds = 3;
  for (int a = 1; a < argc; ++a) {
    skip_fra = skip_fra || !std::strcmp(argv[a], "--skip-fra");
    methods_only = methods_only || !std::strcmp(argv[a], "--methods-only");
    if (!std::strcmp(argv[a], "--rounds") && a + 1 < argc) rounds = std::atoi(argv[++a]);
  }
  if (rounds < 1 || rounds > 100) {
    std::fprintf(stderr, "bench_evolution: --rounds must be 1 to 100\n");
    return 2;
  }
  try {
    PluginHost host(pluginSearchPath({}));
    // Both methods on the default experiment, in turn in this process; the fastest of the
    // rounds of each.
    for (int jobs : {1, 2}) {
      double t = 1e300, f = 1e300, loop_t = 1e300, loop_f = 1e300;
      for (int r = 0; r < rounds; ++r) {
        double lt = 0, lf = 0;
        t = std::min(t, runOnce(host, std::nullopt, {"evolution.method=time_domain"}, jobs, &lt));
        f = std::min(f,
                     runOnce(host, std::nullopt, {"evolution.method=frequency_domain"}, jobs, &lf));
        loop_t = std::min(loop_t, lt);
        loop_f = std::min(loop_f, lf);
      }
      std::printf("default experiment, both methods in turn, the fastest of %d runs each:\n",
                  rounds);
      // One figure a line, "what: NUMBER unit", as bench/compare_with.sh reads them.
      std::printf("default experiment, --jobs %d, time domain, whole run with figures: %.2f s\n",
                  jobs, t);
      std::printf(
          "default experiment, --jobs %d, frequency domain, whole run with figures: %.2f s "
          "(%.1f times faster)\n",
          jobs, f, t / f);
      std::printf("default experiment, --jobs %d, time domain, iterations alone: %.3f s\n", jobs,
                  loop_t);
      std::printf("default experiment, --jobs %d, frequency domain, iterations alone: %.3f s\n",
                  jobs, loop_f);
      // A ratio, not a time: written so that compare_with.sh does not take it for a figure.
      std::printf(
          "default experiment, --jobs %d, iterations alone: the frequency domain %.1f times "
          "faster (target: >= 20)\n",
          jobs, loop_t / loop_f);
      std::fflush(stdout);
    }
    if (methods_only) return 0;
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
