// Wall time of the speed map of the reference wheelset
// (models/experiments/wear_map_reference_40_200kmh.json: 33 speeds, 40-200 km/h, orders
// 1-40, one linearisation per speed) with --jobs 2 (target <= 120 s). The machine's load
// average is printed before and after: on a machine shared with other work the time is an
// upper bound.
//
//   bench_wear_map [--jobs N]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>

#include <sys/resource.h>

#include "core/json_io.h"
#include "core/paths.h"
#include "workflows/experiment.h"

using namespace polywear;
namespace fs = std::filesystem;

namespace {

double cpuSeconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

}  // namespace

int main(int argc, char** argv) {
  int jobs = 2;
  for (int i = 1; i + 1 < argc; i += 2)
    if (!std::strcmp(argv[i], "--jobs")) jobs = std::atoi(argv[i + 1]);
  try {
    PluginHost host(pluginSearchPath({}));
    const fs::path out = fs::temp_directory_path() / "polywear_bench_wear_map";
    std::error_code ec;
    fs::remove_all(out, ec);
    std::printf("hardware threads %u, load average before (1/5/15 min): %s\n",
                std::thread::hardware_concurrency(), loadAverage().c_str());
    const Experiment ex =
        loadExperiment(modelsDir() / "experiments" / "wear_map_reference_40_200kmh.json", {}, host);
    RunOptions options;
    options.out_dir = out;
    options.jobs = jobs;
    options.quiet = true;
    Progress progress(true);
    const double c0 = cpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    runExperiment(ex, host, options, progress);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpuSeconds() - c0;
    const Json s = readJsonFile(out / "summary.json");
    std::printf(
        "wear_map, %zu speeds x orders %d-%d, --jobs %d: %.1f s wall (target <= 120 s), %.1f s "
        "CPU (%.2f threads busy on average)\n",
        s["speeds_kmh"].size(), s["first_order"].get<int>(), s["last_order"].get<int>(), jobs, wall,
        cpu, cpu / wall);
    std::printf("load average after: %s\n", loadAverage().c_str());
    fs::remove_all(out, ec);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_wear_map: %s\n", e.what());
    return 1;
  }
  return 0;
}
