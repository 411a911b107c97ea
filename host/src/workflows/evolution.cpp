/** Experiment type `evolution`: the iterative OOR evolution loop (METHOD §3).

Per iteration: simulate the revolutions (in independent segments, each with its own
settling, when asked), turn every recorded contact state into instantaneous wear with
the wear plug-in, map it onto the uniform angle grid of each wheel and average over the
revolutions, remove the mean, Fourier-filter to max_order, multiply by the amplification
and subtract from that wheel's OOR. After every iteration the state is checkpointed and
all results so far are rewritten (atomically), so an interrupted run loses at most the
iteration in progress and `--resume` continues it bit for bit. **/
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "analysis/angle_grid.h"
#include "analysis/fourier.h"
#include "core/parallel.h"
#include "core/text.h"
#include "results/plots.h"
#include "results/report.h"
#include "workflows/registry.h"
#include "workflows/simulation_case.h"
#include "workflows/wear_evaluator.h"

namespace polywear {
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

Json schema() {
  return experimentSchema({{"wear", wearSectionSchema()},
                           {"evolution", Json::parse(R"json({"type": "object", "properties": {
          "iterations": {"type": "integer", "minimum": 1, "maximum": 100000, "default": 10,
                         "description": "OOR updates"},
          "revolutions": {"type": "integer", "minimum": 1, "maximum": 1000000, "default": 5,
                          "description": "wheel revolutions simulated and averaged per iteration"},
          "points_per_revolution": {"type": "integer", "minimum": 64, "maximum": 65536, "default": 4096,
                                    "description": "uniform angle grid of the wear and the OOR"},
          "amplification": {"type": "number", "exclusiveMinimum": 0, "default": 1e6,
                            "description": "k: the wear averaged per revolution, times k, is removed each iteration, so one iteration stands for k revolutions of running"},
          "max_order": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 40,
                        "description": "highest order kept by the Fourier filter"},
          "lanczos": {"type": "boolean", "default": false,
                      "description": "weight the orders by Lanczos sigma factors against ringing"},
          "settling_revolutions": {"type": "number", "minimum": 0, "maximum": 1000, "default": 1,
                                   "description": "revolutions run and discarded before each segment"},
          "segments": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 1,
                       "description": "independent segments per iteration (run in parallel with --jobs)"},
          "max_oor_peak_to_peak_um": {"type": "number", "exclusiveMinimum": 0, "maximum": 1e6, "default": 1000, "unit": "um",
                                      "description": "the run stops (exit 3) once a wheel's OOR exceeds this peak to peak: far beyond it the linear picture of the loop (METHOD §3) no longer holds"}}})json")}});
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  const Json& e = config["evolution"];
  const int M = e["points_per_revolution"], n = e["max_order"], revs = e["revolutions"],
            seg = e["segments"];
  if (n >= M / 2)
    diag.add("/evolution/max_order", "got " + std::to_string(n) +
                                         ", must be below points_per_revolution / 2 (" +
                                         std::to_string(M / 2) + ")");
  if (seg > revs)
    diag.add("/evolution/segments", "got " + std::to_string(seg) +
                                        ", must not exceed revolutions (" + std::to_string(revs) +
                                        ")");
}

/** Peak-to-peak of a periodic grid, in µm. **/
double peakToPeakUm(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return (*hi - *lo) * 1e6;
}

/** RMS of the difference of two grids, in µm. **/
double rmsDifferenceUm(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t j = 0; j < a.size() && j < b.size(); ++j) sum += (a[j] - b[j]) * (a[j] - b[j]);
  return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size())) * 1e6;
}

/** Results of one finished iteration i (i ≥ 1), or the initial state (i = 0). **/
struct IterationState {
  int iteration = 0;
  std::array<std::vector<double>, 2> oor;            ///< after the update (iteration 0: initial)
  std::array<std::vector<double>, 2> wear_average;   ///< averaged instantaneous wear (m/passage)
  std::array<std::vector<double>, 2> wear_filtered;  ///< mean removed, truncated series
  double wall_s = 0.0;
};

Json toJson(const IterationState& s) {
  Json j = {{"iteration", s.iteration}, {"wall_s", s.wall_s}};
  const char* names[2] = {"left", "right"};
  for (int w = 0; w < 2; ++w) {
    j["oor_m"][names[w]] = s.oor[w];
    j["wear_average_m"][names[w]] = s.wear_average[w];
    j["wear_filtered_m"][names[w]] = s.wear_filtered[w];
  }
  return j;
}

IterationState fromJson(const Json& j) {
  IterationState s;
  s.iteration = j["iteration"];
  s.wall_s = j["wall_s"];
  const char* names[2] = {"left", "right"};
  for (int w = 0; w < 2; ++w) {
    s.oor[w] = j["oor_m"][names[w]].get<std::vector<double>>();
    s.wear_average[w] = j["wear_average_m"][names[w]].get<std::vector<double>>();
    s.wear_filtered[w] = j["wear_filtered_m"][names[w]].get<std::vector<double>>();
  }
  return s;
}

std::string checkpointName(int i) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "checkpoint/iteration_%05d.json", i);
  return buf;
}

/** Writes every result file from the history (iterations 0..k). **/
void writeResults(RunContext& ctx, const std::vector<IterationState>& history, int max_order,
                  const Json& status, bool figures) {
  const std::size_t M = history.front().oor[0].size();
  const char* wheels[2] = {"left", "right"};
  std::vector<double> orders;
  for (int n = 1; n <= max_order; ++n) orders.push_back(n);

  // Per-order spectra.
  Json amp[2], lev[2], phs[2];
  std::vector<double> o_it, o_ord, o_amp, o_lev, o_ph;
  std::vector<std::string> o_wheel;
  for (int w = 0; w < 2; ++w) {
    amp[w] = lev[w] = phs[w] = Json::array();
    for (const IterationState& s : history) {
      const analysis::OrderSpectrum sp = analysis::calcOrderSpectrum(s.oor[w], max_order);
      Json a = Json::array(), l = Json::array(), p = Json::array();
      for (int n = 1; n <= max_order; ++n) {
        const double A = sp.amplitude[static_cast<std::size_t>(n)];
        a.push_back(A * 1e6);
        l.push_back(analysis::roughnessLevel_dB(A));
        p.push_back(sp.phase_rad[static_cast<std::size_t>(n)] * 180.0 / kPi);
        o_it.push_back(s.iteration);
        o_wheel.push_back(wheels[w]);
        o_ord.push_back(n);
        o_amp.push_back(A * 1e6);
        o_lev.push_back(analysis::roughnessLevel_dB(A));
        o_ph.push_back(sp.phase_rad[static_cast<std::size_t>(n)] * 180.0 / kPi);
      }
      amp[w].push_back(a);
      lev[w].push_back(l);
      phs[w].push_back(p);
    }
  }
  CsvTable orders_table;
  orders_table.add("iteration", o_it)
      .addText("wheel", o_wheel)
      .add("order", o_ord)
      .add("amplitude_um", o_amp)
      .add("level_dB", o_lev)
      .add("phase_deg", o_ph);
  ctx.results.writeCsv("oor_orders.csv", orders_table);

  // OOR and wear versus angle, long format.
  std::vector<double> it, ang, oor_um, wear, wearf;
  std::vector<std::string> wh;
  for (const IterationState& s : history)
    for (int w = 0; w < 2; ++w)
      for (std::size_t j = 0; j < M; ++j) {
        it.push_back(s.iteration);
        wh.push_back(wheels[w]);
        ang.push_back(360.0 * static_cast<double>(j) / static_cast<double>(M));
        oor_um.push_back(s.oor[w][j] * 1e6);
        wear.push_back(s.wear_average[w].empty() ? NAN : s.wear_average[w][j]);
        wearf.push_back(s.wear_filtered[w].empty() ? NAN : s.wear_filtered[w][j]);
      }
  CsvTable oor_table;
  oor_table.add("iteration", it).addText("wheel", wh).add("angle_deg", ang).add("oor_um", oor_um);
  ctx.results.writeCsv("oor_vs_angle.csv", oor_table);
  CsvTable wear_table;
  wear_table.add("iteration", it)
      .addText("wheel", wh)
      .add("angle_deg", ang)
      .add("wear_depth_m", wear)
      .add("wear_fluctuation_m", wearf);
  ctx.results.writeCsv("wear_vs_angle.csv", wear_table);

  Json summary = {
      {"type", "evolution"},
      {"orders", orders},
      {"iterations_done", history.back().iteration},
      {"left", {{"amplitude_um", amp[0]}, {"level_dB", lev[0]}, {"phase_deg", phs[0]}}},
      {"right", {{"amplitude_um", amp[1]}, {"level_dB", lev[1]}, {"phase_deg", phs[1]}}}};
  for (const auto& [k, v] : status.items()) summary[k] = v;
  double wall = 0;
  for (const IterationState& s : history) wall += s.wall_s;
  summary["wall_time_s"] = wall;
  ctx.results.writeJson("summary.json", summary);
  if (!figures) {
    writeReportOrWarn(ctx.results);  // a running or killed run shows how far it got
    return;
  }

  // Roughness level per order, one curve per iteration, one panel per wheel.
  {
    Figure fig("roughness_levels", 1100, 800);
    std::string script =
        "set multiplot layout 2,1\nset key outside right top\nset xlabel \"order\"\n"
        "set ylabel \"roughness level [dB re 1 µm]\"\nset xrange [0.5:" +
        std::to_string(max_order) + ".5]\nset xtics 2\n";
    for (int w = 0; w < 2; ++w) {
      CsvTable t;
      t.add("order", orders);
      for (std::size_t k = 0; k < history.size(); ++k) {
        std::vector<double> col;
        for (const Json& x : lev[w][k]) col.push_back(x.get<double>());
        t.add("iteration_" + std::to_string(history[k].iteration), col);
      }
      const std::string file = fig.addData(wheels[w], t);
      script += std::string("set title \"OOR roughness level per order, ") + wheels[w] +
                " wheel\"\nplot ";
      for (std::size_t k = 0; k < history.size(); ++k) {
        if (k) script += ", ";
        script += gnuplotQuote(file) + " using 1:" + std::to_string(k + 2) +
                  " with linespoints pt 7 ps 0.5 title " +
                  gnuplotQuote("iteration " + std::to_string(history[k].iteration));
      }
      script += "\n";
    }
    script += "unset multiplot\n";
    fig.setScript(script);
    fig.render(ctx.results);
  }
  // Initial and final OOR as polar plots around a reference circle.
  {
    Figure fig("oor_polar", 1100, 560);
    double peak = 0;
    for (int w = 0; w < 2; ++w)
      for (const IterationState* s : {&history.front(), &history.back()})
        for (double v : s->oor[w]) peak = std::max(peak, std::abs(v) * 1e6);
    const double offset = std::max(1.0, std::ceil(2.0 * peak / 10.0) * 10.0);  // a round radius
    std::string script =
        "set multiplot layout 1,2\nset polar\nset angles degrees\nset size square\n"
        "unset border\nunset xtics\nunset ytics\nset grid polar 30\nset key bottom center\n"
        "set rrange [0:" +
        formatNumber(offset + 1.2 * peak) + "]\n";
    for (int w = 0; w < 2; ++w) {
      CsvTable t;
      std::vector<double> a, r0, r1;
      for (std::size_t j = 0; j <= M; ++j) {
        const std::size_t jj = j % M;
        a.push_back(360.0 * static_cast<double>(j) / static_cast<double>(M));
        r0.push_back(offset + history.front().oor[w][jj] * 1e6);
        r1.push_back(offset + history.back().oor[w][jj] * 1e6);
      }
      t.add("angle_deg", a).add("initial_um_plus_offset", r0).add("final_um_plus_offset", r1);
      const std::string file = fig.addData(wheels[w], t);
      script += std::string("set title \"") + wheels[w] +
                " wheel: radius deviation [µm] on a circle of " + formatNumber(offset) +
                " µm\"\nplot " + gnuplotQuote(file) +
                " using 1:2 with lines lw 1.5 title \"initial\", " + gnuplotQuote(file) +
                " using 1:3 with lines lw 1.5 title " +
                gnuplotQuote("after iteration " + std::to_string(history.back().iteration)) + "\n";
    }
    script += "unset multiplot\n";
    fig.setScript(script);
    fig.render(ctx.results);
  }
  // Averaged wear fluctuation per iteration.
  if (history.size() > 1) {
    Figure fig("wear_per_iteration", 1100, 800);
    std::string script =
        "set multiplot layout 2,1\nset key outside right top\nset xlabel \"wheel angle [deg]\"\n"
        "set ylabel \"wear fluctuation [m per passage]\"\nset xrange [0:360]\nset xtics 30\n";
    for (int w = 0; w < 2; ++w) {
      CsvTable t;
      std::vector<double> a;
      for (std::size_t j = 0; j < M; ++j)
        a.push_back(360.0 * static_cast<double>(j) / static_cast<double>(M));
      t.add("angle_deg", a);
      for (std::size_t k = 1; k < history.size(); ++k)
        t.add("iteration_" + std::to_string(history[k].iteration), history[k].wear_filtered[w]);
      const std::string file = fig.addData(wheels[w], t);
      script +=
          std::string("set title \"Averaged instantaneous wear, mean removed and filtered, ") +
          wheels[w] + " wheel\"\nplot ";
      for (std::size_t k = 1; k < history.size(); ++k) {
        if (k > 1) script += ", ";
        script += gnuplotQuote(file) + " using 1:" + std::to_string(k + 1) + " with lines title " +
                  gnuplotQuote("iteration " + std::to_string(history[k].iteration));
      }
      script += "\n";
    }
    script += "unset multiplot\n";
    fig.setScript(script);
    fig.render(ctx.results);
  }
}

/** One segment of one iteration: its own system, plug-in objects and settling. **/
struct Segment {
  double revolutions_before = 0;  ///< revolutions of the iteration before this segment
  double revolutions = 0;
  std::shared_ptr<const model::TrackInputs> inputs;
  std::unique_ptr<model::WheelsetSystem> system;
  std::unique_ptr<WearEvaluator> wear[2];
  std::unique_ptr<analysis::AngleAccumulator> acc[2];
  std::atomic<double> progress{
      0.0};  ///< revolutions done (settling included), read by the reporter
};

}  // namespace

namespace {

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const Json& e = ctx.config["evolution"];
  const int iterations = e["iterations"], revolutions = e["revolutions"],
            max_order = e["max_order"];
  const std::size_t M = e["points_per_revolution"].get<std::size_t>();
  const double k = e["amplification"], settle = e["settling_revolutions"];
  const bool lanczos = e["lanczos"];
  const int segments = e["segments"];
  const double r0 = c.model.geometry->centredRollingRadius();
  const double C = 2 * kPi * r0;
  const double x0 = c.run.track_start_m;

  model::ExcitationSet excitations(ctx.plugins, c.excitations);
  std::vector<IterationState> history;

  // Resume: every finished iteration is in checkpoint/.
  int first = 1;
  if (ctx.options.resume) {
    for (int i = 0;; ++i) {
      const fs::path p = ctx.results.path(checkpointName(i));
      std::error_code ec;
      if (!fs::exists(p, ec)) break;
      history.push_back(fromJson(readJsonFile(p)));
    }
    if (!history.empty()) first = history.back().iteration + 1;
    if (!ctx.progress.quiet() && !history.empty())
      ctx.progress.note("evolution: resuming after iteration " +
                        std::to_string(history.back().iteration));
  }
  if (history.empty()) {
    // A fresh run: checkpoints of an earlier run in this folder must not be resumed later.
    std::error_code ec;
    fs::remove_all(ctx.results.checkpointDir(), ec);
    IterationState s0;
    ExcitationSetup setup = excitationSetup(c, 0, 0, x0, x0 + 1.0);
    excitations.prepare(setup);
    auto wheels = excitations.sampleWheels(M);
    s0.oor[0] = wheels[0];
    s0.oor[1] = wheels[1];
    history.push_back(s0);
    ctx.results.writeJson(checkpointName(0), toJson(s0));
  }

  const double revs_per_iteration = settle * segments + revolutions;
  ctx.progress.start("evolution", iterations * revs_per_iteration);
  auto done_before = [&](int i) { return (i - 1) * revs_per_iteration; };
  Json status = {{"status", "running"}, {"contact_loss", nullptr}, {"circumference_m", C}};
  writeResults(ctx, history, max_order, status, false);

  const double oor_limit_um = e["max_oor_peak_to_peak_um"];
  // Stops the run once a wheel's OOR is beyond the limit: after an update, and on resume.
  auto checkOorLimit = [&]() {
    const IterationState& last = history.back();
    for (int w = 0; w < 2; ++w) {
      const double pp = peakToPeakUm(last.oor[w]);
      if (pp <= oor_limit_um) continue;
      const char* wheel = w == 0 ? "left" : "right";
      const double update = history.size() > 1
                                ? rmsDifferenceUm(last.oor[w], history[history.size() - 2].oor[w])
                                : 0.0;
      status["status"] = "failed";
      status["oor_limit"] = {{"iteration", last.iteration},
                             {"wheel", wheel},
                             {"peak_to_peak_um", pp},
                             {"update_rms_um", update},
                             {"limit_um", oor_limit_um}};
      writeResults(ctx, history, max_order, status, true);
      throw RunError("iteration " + std::to_string(last.iteration) + ": the OOR of the " + wheel +
                     " wheel is " + formatNumber(std::round(pp * 10.0) / 10.0) +
                     " um peak to peak, beyond evolution.max_oor_peak_to_peak_um (" +
                     formatNumber(oor_limit_um) + " um); the last update changed it by " +
                     formatNumber(std::round(update * 10.0) / 10.0) +
                     " um RMS. The linear picture of the loop does not hold there: use a "
                     "smaller evolution.amplification (now " +
                     formatNumber(k) + ") with more iterations. Iterations 0.." +
                     std::to_string(last.iteration) + " are kept in " +
                     ctx.results.root().string());
    }
  };
  checkOorLimit();

  for (int i = first; i <= iterations; ++i) {
    const auto wall0 = std::chrono::steady_clock::now();
    const IterationState& prev = history.back();
    // This iteration's realisation of the track, for the whole distance it covers.
    const double distance = (revolutions + settle * segments + 2.0) * C;
    const double xa = x0 + (i - 1) * distance - 1.0, xb = xa + distance + 2.0;
    ExcitationSetup setup = excitationSetup(c, static_cast<std::uint32_t>(i), 0, xa, xb);
    excitations.prepare(setup);

    std::vector<Segment> segs(static_cast<std::size_t>(segments));
    double before = 0;
    for (int s = 0; s < segments; ++s) {
      Segment& g = segs[static_cast<std::size_t>(s)];
      g.revolutions_before = before;
      g.revolutions = revolutions / segments + (s < revolutions % segments ? 1 : 0);
      before += g.revolutions;
      // Track range of the segment, its settling included.
      const double seg_x0 = xa + 1.0 + (g.revolutions_before + settle * s) * C;
      const double seg_x1 = seg_x0 + (settle + g.revolutions + 0.5) * C;
      ExcitationSetup ss = setup;
      ss.track_start_m = seg_x0 - 0.5 - trackNeededBehind_m(c);
      ss.track_end_m = seg_x1 + 0.5;
      g.inputs = excitations.sampleTrack(ss, c.rail_sample_step_m);
      SimulationCase cs = c;
      cs.run.track_start_m = seg_x0;
      g.system = std::make_unique<model::WheelsetSystem>(cs.model, cs.run,
                                                         ctx.plugins.createContact(c.contact),
                                                         ctx.plugins.createContact(c.contact));
      g.system->setTrackInputs(g.inputs);
      for (int w = 0; w < 2; ++w) {
        g.system->setWheelOor(static_cast<std::uint32_t>(w), model::PeriodicGrid(prev.oor[w]));
        g.wear[w] = std::make_unique<WearEvaluator>(ctx.plugins, ctx.config["wear"], c.contact);
      }
    }

    // Each segment starts where a continuous run would have the wheel: θ ≈ (x − x0)/r0.
    auto runSegment = [&](std::size_t si) {
      Segment& g = segs[si];
      const double theta0 = std::fmod((g.system->run().track_start_m - x0) / r0, 2 * kPi);
      const double window_start = theta0 + 2 * kPi * settle;
      for (int w = 0; w < 2; ++w)
        g.acc[w] = std::make_unique<analysis::AngleAccumulator>(M, window_start, g.revolutions);
      model::Simulation sim(*g.system, c.integrator);
      sim.initialize(g.system->initialState(0.0, theta0));
      const double omega = g.system->nominalSpinRate();
      double t_target = (settle + g.revolutions) * 2 * kPi / omega;
      for (int guard = 0; guard < 1000 && !(g.acc[0]->complete() && g.acc[1]->complete());
           ++guard) {
        sim.advanceTo(t_target, [&](const model::StepRecord& r, const SimTK::State&) {
          const double theta = r.contact[0].wheel_angle_rad;
          for (int w = 0; w < 2; ++w) {
            if (theta < window_start - 0.1) continue;  // settling: no wear needed
            g.acc[w]->add(theta,
                          g.wear[w]->evaluate(r.contact[static_cast<std::size_t>(w)]).depth_m);
          }
          g.progress = (theta - theta0) / (2 * kPi);
        });
        t_target += 0.05 * 2 * kPi / omega;  // the last samples past the window's end
      }
      if (!(g.acc[0]->complete() && g.acc[1]->complete()))
        throw RunError("iteration " + std::to_string(i) +
                       ": the wheel did not turn through its revolutions");
    };
    // Progress of all segments, reported from a thread of its own; joined on every way out.
    struct Reporter {
      std::atomic<bool> running{true};
      std::thread thread;
      ~Reporter() { stop(); }
      void stop() {
        running = false;
        if (thread.joinable()) thread.join();
      }
    } reporter;
    reporter.thread = std::thread([&] {
      while (reporter.running) {
        double p = 0;
        for (const Segment& g : segs) p += g.progress.load();
        ctx.progress.update(done_before(i) + p, "iteration " + std::to_string(i) + "/" +
                                                    std::to_string(iterations) + ", revolution " +
                                                    formatNumber(std::floor(p * 10) / 10) + "/" +
                                                    formatNumber(revs_per_iteration));
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    });
    try {
      parallelFor(segs.size(), ctx.options.jobs, runSegment);
    } catch (const model::ContactLossError& err) {
      reporter.stop();
      status["status"] = "failed";
      status["contact_loss"] = {{"iteration", i},
                                {"time_s", err.time_s},
                                {"track_position_m", err.track_position_m},
                                {"wheel", err.side == 0 ? "left" : "right"}};
      writeResults(ctx, history, max_order, status, true);
      // In the first iteration the OOR is the initial one: the excitation itself throws the
      // wheel off; later it is the OOR the amplification has grown.
      const std::string hint =
          i == 1 ? "; the excitation lifts the wheel off the rail before any wear was applied. "
                   "Reduce the "
                   "excitation, or let the wheel fly with simulation.allow_flight = true"
                 : "; the OOR grew too large for the wheel to stay on the rail. Try a smaller "
                   "evolution.amplification (now " +
                       formatNumber(k) + ") with more iterations";
      throw RunError(std::string(err.what()) + " in iteration " + std::to_string(i) + hint +
                     ". Iterations 0.." + std::to_string(i - 1) + " are kept in " +
                     ctx.results.root().string());
    } catch (const RunError& err) {
      reporter.stop();
      status["status"] = "failed";
      status["error"] = err.what();
      writeResults(ctx, history, max_order, status, true);
      throw;
    }
    reporter.stop();

    IterationState next;
    next.iteration = i;
    for (int w = 0; w < 2; ++w) {
      analysis::AngleAccumulator total(M, 0.0, 0.0);
      for (const Segment& g : segs) total.merge(*g.acc[w]);  // fixed order: independent of --jobs
      next.wear_average[w] = total.average();
      next.oor[w] = analysis::updateOor(prev.oor[w], next.wear_average[w], k, max_order, lanczos,
                                        &next.wear_filtered[w]);
    }
    next.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    ctx.results.writeJson(checkpointName(i), toJson(next));
    history.push_back(std::move(next));
    writeResults(ctx, history, max_order, status, false);
    checkOorLimit();
  }
  status["status"] = "done";
  ctx.progress.finish();
  writeResults(ctx, history, max_order, status, true);
}

}  // namespace

ExperimentType evolutionExperiment() {
  return {"evolution", "the iterative OOR evolution loop (the main job)", &schema, &check, &run};
}

}  // namespace polywear
