/** Experiment type `evolution`: the iterative OOR evolution loop (METHOD §3).

Per iteration: simulate the revolutions (in independent segments, each with its own
settling, when asked), turn every recorded contact state into instantaneous wear with
the wear plug-in, map it onto the uniform angle grid of each wheel and average over the
revolutions, remove the mean, Fourier-filter to max_order, multiply by the amplification
and subtract from that wheel's OOR. After every iteration the state is checkpointed and
all results so far are rewritten (atomically), so an interrupted run loses at most the
iteration in progress and `--resume` continues it bit for bit.

With `evolution.method = frequency_domain` (METHOD §3.1) the wear of each iteration is
not simulated but taken as linear in the OOR, order by order: the wheelset's wear
transfer matrix H_n (wheelset_transfer.h) from two multi-order probes of wear_frf, plus
the wear the track causes on round wheels, simulated as in the time-domain loop with the
same realisation of the track. H is derived again when an order's amplitude has moved
too far from the amplitude it was derived at. **/
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <thread>

#include "analysis/angle_grid.h"
#include "analysis/fourier.h"
#include "core/json_io.h"
#include "core/parallel.h"
#include "core/parameters.h"
#include "core/text.h"
#include "results/figure.h"
#include "results/plots.h"
#include "results/report.h"
#include "workflows/registry.h"
#include "workflows/revolutions.h"
#include "workflows/simulation_case.h"
#include "workflows/wear_evaluator.h"
#include "workflows/wear_inputs.h"
#include "workflows/wheelset_probe.h"
#include "workflows/wheelset_transfer.h"

namespace polywear {
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

/** The `evolution` section. **/
struct EvolutionSettings {
  int iterations{};
  int revolutions{};
  std::size_t points_per_revolution{};
  double amplification{};
  int max_order{};
  bool lanczos{};
  double settling_revolutions{};
  int segments{};
  double max_oor_peak_to_peak_um{};
  std::string method;
  struct FrequencyDomain {
    double refresh_factor{};
    double min_probe_amplitude_um{};
    int probe_revolutions{};
    double probe_settling_revolutions{};
    std::string probe_start;
    std::string track_wear;
    std::string anti_phase_probe;
  } frequency_domain;
};

const ParameterTable<EvolutionSettings>& evolutionParameters() {
  static const ParameterTable<EvolutionSettings> table = [] {
    using P = EvolutionSettings;
    ParameterTable<P> t;
    t.add("iterations", &P::iterations).min(1).max(100000).def(10).describe("OOR updates");
    t.add("revolutions", &P::revolutions)
        .min(1)
        .max(1000000)
        .def(5)
        .describe("wheel revolutions simulated and averaged per iteration");
    t.add("points_per_revolution", &P::points_per_revolution)
        .min(64)
        .max(65536)
        .def(4096)
        .describe("uniform angle grid of the wear and the OOR");
    t.add("amplification", &P::amplification)
        .above(0)
        .def(1e6)
        .describe(
            "k: the wear averaged per revolution, times k, is removed each iteration, so one "
            "iteration stands for k revolutions of running");
    t.add("max_order", &P::max_order)
        .min(1)
        .max(1000)
        .def(40)
        .describe("highest order kept by the Fourier filter");
    t.add("lanczos", &P::lanczos)
        .def(false)
        .describe("weight the orders by Lanczos sigma factors against ringing");
    t.add("settling_revolutions", &P::settling_revolutions)
        .min(0)
        .max(1000)
        .def(1)
        .describe("revolutions run and discarded before each segment");
    t.add("segments", &P::segments)
        .min(1)
        .max(1000)
        .def(1)
        .describe("independent segments per iteration (run in parallel with --jobs)");
    t.add("max_oor_peak_to_peak_um", &P::max_oor_peak_to_peak_um)
        .above(0)
        .max(1e6)
        .def(1000)
        .unit("um")
        .describe(
            "the run stops (exit 3) once a wheel's OOR exceeds this peak to peak: far beyond it "
            "the linear picture of the loop (METHOD §3) no longer holds");
    t.add("method", &P::method)
        .keyword("enum", Json::array({"time_domain", "frequency_domain", "compare_methods"}))
        .def("time_domain")
        .describe(
            "time_domain: every iteration simulated with the OOR so far; frequency_domain: the "
            "wear per order from the wheelset's wear transfer H_n and the track-only wear "
            "(METHOD §3.1); compare_methods: both, in folders of their own, with the final "
            "levels per order compared");
    using F = EvolutionSettings::FrequencyDomain;
    ParameterTable<F> fd;
    fd.add("refresh_factor", &F::refresh_factor)
        .above(1)
        .max(1e6)
        .def(3)
        .describe(
            "H_n is derived again once any order's OOR amplitude differs from the amplitude it "
            "was derived at by more than this factor");
    fd.add("min_probe_amplitude_um", &F::min_probe_amplitude_um)
        .above(0)
        .max(100)
        .def(0.1)
        .unit("um")
        .describe(
            "an order smaller than this is probed at this amplitude, and counts as this large "
            "for the refresh");
    fd.add("probe_revolutions", &F::probe_revolutions)
        .min(1)
        .max(10000)
        .def(1)
        .describe(
            "revolutions recorded per probe run of H_n (on a smooth track the wear of a settled "
            "wheelset repeats every revolution)");
    fd.add("probe_settling_revolutions", &F::probe_settling_revolutions)
        .min(0)
        .max(1000)
        .def(0.1)
        .describe(
            "revolutions run and discarded before each probe run (from a periodic start little "
            "is left to settle; from the static equilibrium the spin mode needs many: "
            "METHOD §3.1)");
    fd.add("probe_start", &F::probe_start)
        .keyword("enum", Json::array({"periodic", "static_equilibrium"}))
        .def("periodic")
        .describe(
            "periodic: each probe run starts on the periodic orbit its OOR forces, from the "
            "system linearised about the running state (METHOD §3.1); static_equilibrium: at "
            "the static equilibrium of round wheels, as the time-domain loop starts");
    fd.add("track_wear", &F::track_wear)
        .keyword("enum", Json::array({"each_iteration", "first_iteration"}))
        .def("each_iteration")
        .describe(
            "each_iteration: the wear of the track on round wheels simulated for every "
            "iteration's realisation (as the time-domain loop draws them); first_iteration: that "
            "of iteration 1 stands for all (a track that is the same in every iteration)");
    fd.add("anti_phase_probe", &F::anti_phase_probe)
        .keyword("enum", Json::array({"when_wheels_differ", "always"}))
        .def("when_wheels_differ")
        .describe(
            "when_wheels_differ: the anti-phase probe is run once the two wheels' OOR differ "
            "(beyond 1e-9 of an order) and from then on; while they are the same the in-phase "
            "probe alone gives their wear exactly (METHOD §3.1). always: both probes at every "
            "derivation, so that the transfer of an anti-symmetric OOR is known (and grows a "
            "round-off difference where it is unstable, as the time-domain loop does)");
    t.section("frequency_domain", &P::frequency_domain, fd);
    return t;
  }();
  return table;
}

Json schema() {
  return experimentSchema(
      {{"wear", wearSectionSchema()}, {"evolution", evolutionParameters().schema()}});
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  const EvolutionSettings e = evolutionParameters().fill(config["evolution"]);
  const int M = static_cast<int>(e.points_per_revolution);
  if (e.max_order >= M / 2)
    diag.add("/evolution/max_order", "got " + std::to_string(e.max_order) +
                                         ", must be below points_per_revolution / 2 (" +
                                         std::to_string(M / 2) + ")");
  if (e.segments > e.revolutions)
    diag.add("/evolution/segments", "got " + std::to_string(e.segments) +
                                        ", must not exceed revolutions (" +
                                        std::to_string(e.revolutions) + ")");
}

/** Names of the entries of WheelsetTransfer in files: wear of the first wheel per OOR of
the second. **/
constexpr const char* kTransferEntryNames[4] = {"left_left", "left_right", "right_left",
                                                "right_right"};

Json complexJson(const std::vector<frf::Complex>& c) {
  Json re = Json::array(), im = Json::array();
  for (std::size_t n = 1; n < c.size(); ++n) {
    re.push_back(c[n].real());
    im.push_back(c[n].imag());
  }
  return {{"real", re}, {"imag", im}};
}

std::vector<frf::Complex> complexFromJson(const Json& j) {
  std::vector<frf::Complex> c(j["real"].size() + 1, 0.0);
  for (std::size_t n = 0; n < j["real"].size(); ++n)
    c[n + 1] = {j["real"][n].get<double>(), j["imag"][n].get<double>()};
  return c;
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

/** What the frequency-domain loop carries from iteration to iteration. **/
struct FrequencyDomainState {
  bool have_transfer = false;
  WheelsetTransfer transfer;
  std::vector<double> probe_amplitude_m;  ///< [n − 1]: the amplitude H_n was derived at
  bool have_track = false;
  std::array<std::vector<frf::Complex>, 2> track_wear;  ///< [wheel][n], empty: no track
  std::array<double, 2> track_mean_wear_m = {0.0, 0.0};

  Json toJson(bool derived) const {
    Json j = {{"transfer_derived", derived},
              {"anti_phase_derived", transfer.has_anti_phase},
              {"probe_amplitude_m", probe_amplitude_m}};
    for (int e = 0; e < 4; ++e) {
      std::vector<frf::Complex> h(transfer.per_order.size());
      for (std::size_t n = 0; n < h.size(); ++n)
        h[n] = transfer.per_order[n][static_cast<std::size_t>(e)];
      j["transfer"][kTransferEntryNames[e]] = complexJson(h);
    }
    if (have_track) {
      j["track_wear_m"] = {{"left", complexJson(track_wear[0])},
                           {"right", complexJson(track_wear[1])}};
      j["track_mean_wear_m"] = {track_mean_wear_m[0], track_mean_wear_m[1]};
    }
    return j;
  }
  static FrequencyDomainState fromJson(const Json& j) {
    FrequencyDomainState st;
    st.have_transfer = true;
    st.probe_amplitude_m = j["probe_amplitude_m"].get<std::vector<double>>();
    st.transfer.per_order.assign(st.probe_amplitude_m.size() + 1, {0.0, 0.0, 0.0, 0.0});
    st.transfer.has_anti_phase = j.value("anti_phase_derived", true);
    for (int e = 0; e < 4; ++e) {
      const std::vector<frf::Complex> h = complexFromJson(j["transfer"][kTransferEntryNames[e]]);
      for (std::size_t n = 0; n < h.size(); ++n)
        st.transfer.per_order[n][static_cast<std::size_t>(e)] = h[n];
    }
    if (j.contains("track_wear_m")) {
      st.have_track = true;
      st.track_wear = {complexFromJson(j["track_wear_m"]["left"]),
                       complexFromJson(j["track_wear_m"]["right"])};
      st.track_mean_wear_m = {j["track_mean_wear_m"][0].get<double>(),
                              j["track_mean_wear_m"][1].get<double>()};
    }
    return st;
  }
};

/** Results of one finished iteration i (i ≥ 1), or the initial state (i = 0). **/
struct IterationState {
  int iteration = 0;
  std::array<std::vector<double>, 2> oor;            ///< after the update (iteration 0: initial)
  std::array<std::vector<double>, 2> wear_average;   ///< averaged instantaneous wear (m/passage)
  std::array<std::vector<double>, 2> wear_filtered;  ///< mean removed, truncated series
  double wall_s = 0.0;
  /** frequency_domain: the transfer and track wear this iteration used (null otherwise). **/
  Json frequency_domain;
  /** This iteration's rows of oor_vs_angle.csv and wear_vs_angle.csv, header first,
  rendered once (the tables are written again after every iteration). **/
  mutable std::string oor_rows, wear_rows;
  /** Order spectra of `oor`, per wheel, computed once (empty: not yet). **/
  mutable std::array<analysis::OrderSpectrum, 2> spectrum;
};

Json toJson(const IterationState& s) {
  Json j = {{"iteration", s.iteration}, {"wall_s", s.wall_s}};
  const char* names[2] = {"left", "right"};
  for (int w = 0; w < 2; ++w) {
    j["oor_m"][names[w]] = s.oor[w];
    j["wear_average_m"][names[w]] = s.wear_average[w];
    j["wear_filtered_m"][names[w]] = s.wear_filtered[w];
  }
  if (!s.frequency_domain.is_null()) j["frequency_domain"] = s.frequency_domain;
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
  if (j.contains("frequency_domain")) s.frequency_domain = j["frequency_domain"];
  return s;
}

std::string checkpointName(int i) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "checkpoint/iteration_%05d.json", i);
  return buf;
}

/** Writes the result files from the history (iterations 0..k): with `figures` (the run
ended, done or failed) every one, figures included; else the summary, the status and the
order table and the report, and with `tables` also the angle tables. **/
void writeResults(RunContext& ctx, const std::vector<IterationState>& history, int max_order,
                  const Json& status, bool figures, bool tables = true) {
  tables = tables || figures;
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
      if (s.spectrum[w].amplitude.size() != static_cast<std::size_t>(max_order) + 1)
        s.spectrum[w] = analysis::calcOrderSpectrum(s.oor[w], max_order);
      const analysis::OrderSpectrum& sp = s.spectrum[w];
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

  // OOR and wear versus angle, long format, written after every iteration so that a run
  // stopped hard keeps the tables of the iterations it finished; each iteration's rows are
  // rendered once.
  std::string oor_csv, wear_csv;
  if (tables)
    for (const IterationState& s : history) {
      if (s.oor_rows.empty()) {
        std::vector<double> it, ang, oor_um, wear, wearf;
        std::vector<std::string> wh;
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
        oor_table.add("iteration", it)
            .addText("wheel", wh)
            .add("angle_deg", ang)
            .add("oor_um", oor_um);
        s.oor_rows = oor_table.csv();
        CsvTable wear_table;
        wear_table.add("iteration", it)
            .addText("wheel", wh)
            .add("angle_deg", ang)
            .add("wear_depth_m", wear)
            .add("wear_fluctuation_m", wearf);
        s.wear_rows = wear_table.csv();
      }
      // The header line once, from the first iteration.
      auto append = [&](std::string& out, const std::string& rows) {
        out.append(rows, out.empty() ? 0 : rows.find('\n') + 1, std::string::npos);
      };
      if (oor_csv.empty()) {
        oor_csv.reserve(s.oor_rows.size() * history.size());
        wear_csv.reserve(s.wear_rows.size() * history.size());
      }
      append(oor_csv, s.oor_rows);
      append(wear_csv, s.wear_rows);
    }
  if (tables) {
    ctx.results.writeText("oor_vs_angle.csv", oor_csv);
    ctx.results.writeText("wear_vs_angle.csv", wear_csv);
  }

  // frequency_domain: every derived wear transfer, by the iteration it was derived for.
  {
    std::vector<double> t_it, t_ord, t_amp, t_re, t_im, t_abs, t_ph;
    std::vector<std::string> t_entry;
    for (const IterationState& s : history) {
      if (s.frequency_domain.is_null() || !s.frequency_domain.value("transfer_derived", false))
        continue;
      const Json& fd = s.frequency_domain;
      const FrequencyDomainState st = FrequencyDomainState::fromJson(fd);
      // The in-phase transfer of each wheel; the anti-phase one and the matrix entries
      // when the anti-phase probe was run.
      auto addEntry = [&](const std::string& entry, auto value) {
        for (std::size_t n = 1; n <= st.probe_amplitude_m.size(); ++n) {
          const frf::Complex z = value(n);
          t_it.push_back(s.iteration);
          t_ord.push_back(static_cast<double>(n));
          t_entry.push_back(entry);
          t_amp.push_back(st.probe_amplitude_m[n - 1] * 1e6);
          t_re.push_back(z.real());
          t_im.push_back(z.imag());
          t_abs.push_back(frf::amplitudeOf(z));
          t_ph.push_back(frf::phaseDegOf(z));
        }
      };
      for (int w = 0; w < 2; ++w)
        addEntry(std::string(wheels[w]) + "_in_phase",
                 [&](std::size_t n) { return st.transfer.inPhase(n, w); });
      if (st.transfer.has_anti_phase) {
        for (int w = 0; w < 2; ++w)
          addEntry(std::string(wheels[w]) + "_anti_phase",
                   [&](std::size_t n) { return st.transfer.antiPhase(n, w); });
        for (std::size_t e = 0; e < 4; ++e)
          addEntry(kTransferEntryNames[e],
                   [&](std::size_t n) { return st.transfer.per_order[n][e]; });
      }
    }
    if (!t_it.empty()) {
      CsvTable t;
      t.add("iteration", t_it)
          .add("order", t_ord)
          .addText("entry", t_entry)
          .add("probe_amplitude_um", t_amp)
          .add("transfer_real", t_re)
          .add("transfer_imag", t_im)
          .add("amplitude", t_abs)
          .add("phase_deg", t_ph);
      ctx.results.writeCsv("wear_transfer.csv", t);
    }
  }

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

  std::vector<Figure> drawn;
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
    drawn.push_back(std::move(fig));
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
    drawn.push_back(std::move(fig));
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
    drawn.push_back(std::move(fig));
  }
  renderFigures(ctx.results, drawn);
}

/** One segment of one iteration: its own system, plug-in objects and settling. **/
struct Segment {
  double revolutions_before = 0;  ///< revolutions of the iteration before this segment
  double revolutions = 0;
  std::shared_ptr<const model::TrackInputs> inputs;
  std::unique_ptr<model::WheelsetSystem> system;
  std::unique_ptr<WearEvaluator> wear[2];
  RevolutionGrids grids;
  std::atomic<double> progress{
      0.0};  ///< revolutions done (settling included), read by the reporter
};

}  // namespace

namespace {

using WheelGrids = std::array<std::vector<double>, 2>;

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const EvolutionSettings e = evolutionParameters().fill(ctx.config["evolution"]);
  const int iterations = e.iterations, revolutions = e.revolutions, max_order = e.max_order;
  const std::size_t M = e.points_per_revolution;
  const double k = e.amplification, settle = e.settling_revolutions;
  const bool lanczos = e.lanczos;
  const int segments = e.segments;
  const std::string method = e.method;
  const bool frequency_domain = method == "frequency_domain";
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
  Json status = {
      {"status", "running"}, {"contact_loss", nullptr}, {"circumference_m", C}, {"method", method}};
  if (frequency_domain) {
    // The iterations at the start of which H was derived (the first one always).
    status["refreshed_iterations"] = Json::array();
    for (const IterationState& s : history)
      if (!s.frequency_domain.is_null() && s.frequency_domain.value("transfer_derived", false))
        status["refreshed_iterations"].push_back(s.iteration);
  }
  writeResults(ctx, history, max_order, status, false);

  const double oor_limit_um = e.max_oor_peak_to_peak_um;
  // Stops the run once a wheel's OOR is beyond the limit: after an update, and on resume.
  // The angle tables grow with every iteration: while the run goes on they are rewritten
  // at most every two seconds (and at its start and its end); the summary, the status, the
  // order table and the report after every iteration. Every iteration is in its
  // checkpoint, which a resumed run and the report read.
  auto last_tables = std::chrono::steady_clock::now();
  auto writeIteration = [&] {
    const bool tables = std::chrono::steady_clock::now() - last_tables >= std::chrono::seconds(2);
    writeResults(ctx, history, max_order, status, false, tables);
    if (tables) last_tables = std::chrono::steady_clock::now();
  };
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

  // The averaged wear of both wheels over iteration i's realisation of the track, the
  // wheels carrying `oor`; `report` gets the revolutions done so far.
  auto simulateWear = [&](int i, const WheelGrids& oor,
                          const std::function<void(double)>& report) -> WheelGrids {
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
        g.system->setWheelOor(static_cast<std::uint32_t>(w), model::PeriodicGrid(oor[w]));
        g.wear[w] = std::make_unique<WearEvaluator>(ctx.plugins, ctx.config["wear"], c.contact);
      }
    }

    // Each segment starts where a continuous run would have the wheel: θ ≈ (x − x0)/r0.
    auto runSegment = [&](std::size_t si) {
      Segment& g = segs[si];
      RevolutionWindow window;
      window.start_angle_rad = std::fmod((g.system->run().track_start_m - x0) / r0, 2 * kPi);
      window.settling_revolutions = settle;
      window.revolutions = g.revolutions;
      window.points_per_revolution = M;
      window.what = "iteration " + std::to_string(i);
      g.grids = runRevolutions(
          *g.system, c.integrator, window,
          [&](std::uint32_t w, const model::ContactRecord& rec, double* v) {
            v[0] = g.wear[w]->evaluate(rec).depth_m;
          },
          [&](double done) { g.progress = done; });
    };
    // Progress of all segments, reported from a thread of its own; joined on every way out.
    PeriodicTask reporter(std::chrono::milliseconds(200), [&] {
      double p = 0;
      for (const Segment& g : segs) p += g.progress.load();
      report(p);
    });
    parallelFor(segs.size(), ctx.options.jobs, runSegment);
    reporter.stop();

    WheelGrids wear;
    for (int w = 0; w < 2; ++w) {
      analysis::AngleAccumulator total(M, 0.0, 0.0);
      for (const Segment& g : segs) total.merge(g.grids.window[w][0]);  // fixed order: any --jobs
      wear[w] = total.average();
    }
    return wear;
  };

  // Runs the work of iteration i; a contact loss or a failed run ends the run (exit 3)
  // with the iterations so far written. `hint` follows the contact loss's message.
  auto guarded = [&](int i, const std::string& hint, const std::function<void()>& work) {
    try {
      work();
    } catch (const model::ContactLossError& err) {
      status["status"] = "failed";
      status["contact_loss"] = {{"iteration", i},
                                {"time_s", err.time_s},
                                {"track_position_m", err.track_position_m},
                                {"wheel", err.side == 0 ? "left" : "right"}};
      writeResults(ctx, history, max_order, status, true);
      throw RunError(std::string(err.what()) + " in iteration " + std::to_string(i) + hint +
                     ". Iterations 0.." + std::to_string(i - 1) + " are kept in " +
                     ctx.results.root().string());
    } catch (const RunError& err) {
      status["status"] = "failed";
      status["error"] = err.what();
      writeResults(ctx, history, max_order, status, true);
      throw;
    }
  };
  const std::string lift_hint =
      "; the excitation lifts the wheel off the rail before any wear was applied. Reduce the "
      "excitation, or let the wheel fly with simulation.allow_flight = true";
  const std::string grown_hint =
      "; the OOR grew too large for the wheel to stay on the rail. Try a smaller "
      "evolution.amplification (now " +
      formatNumber(k) + ") with more iterations";

  if (!frequency_domain) {
    ctx.progress.start("evolution", iterations * revs_per_iteration);
    auto done_before = [&](int i) { return (i - 1) * revs_per_iteration; };
    for (int i = first; i <= iterations; ++i) {
      const auto wall0 = std::chrono::steady_clock::now();
      const IterationState& prev = history.back();
      WheelGrids wear;
      // In the first iteration the OOR is the initial one: the excitation itself throws the
      // wheel off; later it is the OOR the amplification has grown.
      guarded(i, i == 1 ? lift_hint : grown_hint, [&] {
        wear = simulateWear(i, prev.oor, [&](double p) {
          ctx.progress.update(done_before(i) + p, "iteration " + std::to_string(i) + "/" +
                                                      std::to_string(iterations) + ", revolution " +
                                                      formatNumber(std::floor(p * 10) / 10) + "/" +
                                                      formatNumber(revs_per_iteration));
        });
      });
      IterationState next;
      next.iteration = i;
      for (int w = 0; w < 2; ++w) {
        next.wear_average[w] = wear[w];
        next.oor[w] = analysis::updateOor(prev.oor[w], next.wear_average[w], k, max_order, lanczos,
                                          &next.wear_filtered[w]);
      }
      next.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      ctx.results.writeJson(checkpointName(i), toJson(next));
      history.push_back(std::move(next));
      writeIteration();
      checkOorLimit();
    }
  } else {
    const EvolutionSettings::FrequencyDomain& f = e.frequency_domain;
    const double refresh = f.refresh_factor;
    const double floor_m = f.min_probe_amplitude_um * 1e-6;
    const bool track_each = f.track_wear == "each_iteration";
    const bool has_track = excitations.acts(kRailIrregularity | kSupportStiffness);
    FrequencyDomainState st;
    if (!history.back().frequency_domain.is_null())
      st = FrequencyDomainState::fromJson(history.back().frequency_domain);

    // The probes of wear_frf's multi-order mode.
    WearProbeSettings ps;
    ps.settling_s = f.probe_settling_revolutions * C / c.speed_m_s();
    ps.revolutions = f.probe_revolutions;
    ps.points = M;
    ps.periodic_start = f.probe_start == "periodic";
    const frf::Probe in_phase = makeWearProbe(c, ctx.plugins, ctx.config["wear"], "oor", ps),
                     anti_phase =
                         makeWearProbe(c, ctx.plugins, ctx.config["wear"], "oor_anti_phase", ps);

    using Coefficients = std::array<std::vector<frf::Complex>, 2>;
    // Per order, the mean of the two wheels' amplitudes, not below the floor.
    auto probeAmplitudes = [&](const Coefficients& oc) {
      std::vector<double> a;
      for (std::size_t n = 1; n <= static_cast<std::size_t>(max_order); ++n)
        a.push_back(std::max(0.5 * (std::abs(oc[0][n]) + std::abs(oc[1][n])), floor_m));
      return a;
    };
    // The anti-phase transfer multiplies the half difference of the two wheels' OOR: it is
    // probed once the wheels differ (wheelset_transfer.h), and at every derivation after;
    // or always, if asked.
    const bool anti_always = f.anti_phase_probe == "always";
    auto needAntiPhase = [&](const Coefficients& oc) {
      return anti_always || (st.have_transfer && st.transfer.has_anti_phase) ||
             wheelsDiffer(oc, floor_m);
    };
    auto leftRange = [&](const std::vector<double>& a) {
      if (!st.have_transfer) return true;
      for (std::size_t n = 0; n < a.size(); ++n)
        if (a[n] > refresh * st.probe_amplitude_m[n] || st.probe_amplitude_m[n] > refresh * a[n])
          return true;
      return false;
    };

    ctx.progress.start("evolution (frequency domain)", iterations);
    for (int i = first; i <= iterations; ++i) {
      const auto wall0 = std::chrono::steady_clock::now();
      const IterationState& prev = history.back();
      const std::string it_label =
          "iteration " + std::to_string(i) + "/" + std::to_string(iterations);
      // The OOR's coefficients, taken once for the amplitudes, the test and the update.
      const Coefficients oor_c = {analysis::calcOrderCoefficients(prev.oor[0], max_order),
                                  analysis::calcOrderCoefficients(prev.oor[1], max_order)};
      const std::vector<double> amplitudes = probeAmplitudes(oor_c);
      const bool anti = needAntiPhase(oor_c);
      const bool derive = leftRange(amplitudes) || (anti && !st.transfer.has_anti_phase);
      if (derive) {
        const std::size_t probes = anti ? 2 : 1;
        ctx.progress.update(i - 1, it_label + ": wear transfer, " + std::to_string(probes) +
                                       (probes == 1 ? " probe run" : " probe runs"));
        frf::MultiOrderSettings ms;
        ms.speed_m_s = c.speed_m_s();
        ms.first_order = 1;
        ms.last_order = max_order;
        ms.amplitudes_m = amplitudes;
        ms.seed = c.seed;
        ms.circumference_m = C;
        std::array<std::vector<frf::FrfPoint>, 2> points;
        guarded(i, i == 1 ? lift_hint : grown_hint, [&] {
          parallelFor(probes, ctx.options.jobs, [&](std::size_t r) {
            points[r] = frf::calcMultiOrderFrf(ms, r == 0 ? in_phase : anti_phase);
          });
        });
        st.transfer =
            anti ? wheelsetTransferFrom(points[0], points[1]) : wheelsetTransferInPhase(points[0]);
        st.probe_amplitude_m = amplitudes;
        st.have_transfer = true;
        status["refreshed_iterations"].push_back(i);
      }
      if (has_track && (track_each || !st.have_track)) {
        const WheelGrids round = {std::vector<double>(M, 0.0), std::vector<double>(M, 0.0)};
        WheelGrids wear;
        guarded(i, lift_hint, [&] {
          wear = simulateWear(i, round, [&](double p) {
            ctx.progress.update(i - 1 + p / revs_per_iteration,
                                it_label + ": track-only wear, revolution " +
                                    formatNumber(std::floor(p * 10) / 10) + "/" +
                                    formatNumber(revs_per_iteration));
          });
        });
        for (int w = 0; w < 2; ++w) {
          st.track_wear[w] = analysis::calcOrderCoefficients(wear[w], max_order);
          st.track_mean_wear_m[w] = 0.5 * st.track_wear[w][0].real();
          st.track_wear[w][0] = 0.0;
        }
        st.have_track = true;
      }
      IterationState next;
      next.iteration = i;
      WheelGrids wear;
      next.oor = updateOorFrequencyDomain(prev.oor, st.transfer, st.track_wear, k, lanczos, &wear,
                                          &next.wear_filtered, &oor_c);
      for (int w = 0; w < 2; ++w) {
        next.wear_average[w] = wear[w];
        for (double& x : next.wear_average[w]) x += st.track_mean_wear_m[w];
      }
      next.frequency_domain = st.toJson(derive);
      next.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      ctx.results.writeJson(checkpointName(i), toJson(next));
      history.push_back(std::move(next));
      ctx.progress.update(i, it_label + " done");
      writeIteration();
      checkOorLimit();
    }
  }
  status["status"] = "done";
  ctx.progress.finish();
  writeResults(ctx, history, max_order, status, true);
}

/** The levels of both wheels after the last iteration, [wheel][n − 1], from a summary. **/
std::array<std::vector<double>, 2> finalLevels(const Json& summary) {
  std::array<std::vector<double>, 2> l;
  const char* wheels[2] = {"left", "right"};
  for (int w = 0; w < 2; ++w)
    for (const Json& v : summary[wheels[w]]["level_dB"].back())  // null: a zero amplitude
      l[w].push_back(v.is_number() ? v.get<double>() : -std::numeric_limits<double>::infinity());
  return l;
}

/** Orders whose time-domain level is at or below this are left out of the comparison:
there the level is that of numerical noise, not of a polygon. **/
constexpr double kCompareFloor_dB = -20.0;

/** `compare_methods`: the same evolution by both methods, each a results folder of its
own (time_domain/, frequency_domain/), and the levels per order after the last iteration
side by side with their difference. **/
void runCompareMethods(RunContext& ctx) {
  const int max_order = ctx.config["evolution"]["max_order"];
  const char* methods[2] = {"time_domain", "frequency_domain"};
  Json sub_summary[2];
  double wall[2] = {0.0, 0.0};
  for (int m = 0; m < 2; ++m) {
    Json config = ctx.config;
    config["evolution"]["method"] = methods[m];
    config["title"] = ctx.config.value("title", std::string("evolution")) + " (" + methods[m] + ")";
    const ResultsDir sub(ctx.results, methods[m]);
    sub.writeJson("resolved.json", config);
    RunContext c{config, ctx.plugins, sub, ctx.options, ctx.progress};
    RunStatus status{"running", "", "", -1};
    writeRunStatus(sub, status);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      run(c);
      status.status = "done";
    } catch (const RunError& err) {
      status.status = "failed";
      status.error = err.what();
    }
    wall[m] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    status.wall_time_s = wall[m];
    writeRunStatus(sub, status);
    writeReportOrWarn(sub);
    if (status.status != "done")
      throw RunError(std::string("the ") + methods[m] + " run failed: " + status.error +
                     " (its results are in " + sub.root().string() + ")");
    sub_summary[m] = readJsonFile(sub.path("summary.json"));
  }

  const auto td = finalLevels(sub_summary[0]), fd = finalLevels(sub_summary[1]);
  const char* wheels[2] = {"left", "right"};
  std::vector<double> c_order, c_td, c_fd, c_diff, c_compared;
  std::vector<std::string> c_wheel;
  double max_diff = 0.0;
  Json worst = nullptr;
  Json per_wheel;
  for (int w = 0; w < 2; ++w) {
    Json diff = Json::array();
    for (int n = 1; n <= max_order; ++n) {
      const std::size_t i = static_cast<std::size_t>(n - 1);
      const double d = fd[w][i] - td[w][i];
      const bool compared = td[w][i] > kCompareFloor_dB;
      c_wheel.push_back(wheels[w]);
      c_order.push_back(n);
      c_td.push_back(td[w][i]);
      c_fd.push_back(fd[w][i]);
      c_diff.push_back(d);
      c_compared.push_back(compared ? 1.0 : 0.0);
      diff.push_back(d);
      if (compared && std::abs(d) > max_diff) {
        max_diff = std::abs(d);
        worst = {{"wheel", wheels[w]}, {"order", n}, {"difference_dB", d}};
      }
    }
    per_wheel[wheels[w]] = {{"level_time_domain_dB", td[w]},
                            {"level_frequency_domain_dB", fd[w]},
                            {"difference_dB", diff}};
  }
  CsvTable t;
  t.addText("wheel", c_wheel)
      .add("order", c_order)
      .add("level_time_domain_dB", c_td)
      .add("level_frequency_domain_dB", c_fd)
      .add("difference_dB", c_diff)
      .add("compared", c_compared);
  ctx.results.writeCsv("methods_comparison.csv", t);

  std::vector<double> orders;
  for (int n = 1; n <= max_order; ++n) orders.push_back(n);
  Json summary = {{"type", "evolution"},
                  {"method", "compare_methods"},
                  {"status", "done"},
                  {"orders", orders},
                  {"iterations_done", sub_summary[0]["iterations_done"]},
                  {"compared_above_dB", kCompareFloor_dB},
                  {"max_abs_difference_dB", max_diff},
                  {"worst", worst},
                  {"left", per_wheel["left"]},
                  {"right", per_wheel["right"]},
                  {"refreshed_iterations", sub_summary[1]["refreshed_iterations"]},
                  {"wall_time_time_domain_s", wall[0]},
                  {"wall_time_frequency_domain_s", wall[1]},
                  {"speed_ratio", wall[1] > 0.0 ? Json(wall[0] / wall[1]) : Json(nullptr)},
                  {"wall_time_s", wall[0] + wall[1]}};
  ctx.results.writeJson("summary.json", summary);

  // Levels of both methods per wheel (top) and their difference (bottom).
  Figure fig("methods_levels", 1200, 800);
  std::string script =
      "set multiplot layout 2,2\nset grid\nset xlabel \"order\"\nset xrange [0.5:" +
      std::to_string(max_order) + ".5]\nset key bottom left\nset offsets 0, 0, 3, 3\n";
  std::string files[2];
  for (int w = 0; w < 2; ++w) {
    CsvTable d;
    std::vector<double> dw(c_diff.begin() + w * max_order, c_diff.begin() + (w + 1) * max_order),
        cw(c_compared.begin() + w * max_order, c_compared.begin() + (w + 1) * max_order);
    d.add("order", orders)
        .add("level_time_domain_dB", td[w])
        .add("level_frequency_domain_dB", fd[w])
        .add("difference_dB", dw)
        .add("compared", cw);
    files[w] = fig.addData(wheels[w], d);
  }
  const std::string it = sub_summary[0]["iterations_done"].dump();
  for (int w = 0; w < 2; ++w)
    script += std::string("set title \"") + wheels[w] + " wheel, after iteration " + it +
              "\"\nset ylabel \"roughness level [dB re 1 µm]\"\nplot " + gnuplotQuote(files[w]) +
              " using 1:2 with linespoints pt 7 ps 0.6 title \"time domain\", " +
              gnuplotQuote(files[w]) +
              " using 1:3 with linespoints pt 6 ps 0.9 title \"frequency domain\", " +
              formatNumber(kCompareFloor_dB) +
              " with lines dt 3 lc rgb \"#777777\" title \"compared above\"\n";
  script += "set yrange [*<-1.5:1.5<*]\nset offsets 0, 0, 0.2, 0.2\n";
  for (int w = 0; w < 2; ++w)
    script += std::string("set title \"") + wheels[w] +
              " wheel: frequency − time domain (dashed: ±1 dB)\"\nset ylabel \"difference "
              "[dB]\"\nplot " +
              gnuplotQuote(files[w]) +
              " using 1:($5 > 0 ? $4 : 1/0) with impulses lw 3 lc rgb \"#1f77b4\" title "
              "\"compared\", " +
              gnuplotQuote(files[w]) +
              " using 1:($5 > 0 ? 1/0 : $4) with impulses lw 3 lc rgb \"#bbbbbb\" title \"level "
              "below the comparison floor\", 1 with lines dt 2 lc rgb \"black\" notitle, -1 "
              "with lines dt 2 lc rgb \"black\" notitle\n";
  script += "unset multiplot\n";
  fig.setScript(script);
  fig.render(ctx.results);
}

void runEvolution(RunContext& ctx) {
  if (ctx.config["evolution"]["method"] == "compare_methods")
    runCompareMethods(ctx);
  else
    run(ctx);
}

}  // namespace

ExperimentType evolutionExperiment() {
  return {"evolution", "the iterative OOR evolution loop (the main job)", &schema, &check,
          &runEvolution};
}

}  // namespace polywear
