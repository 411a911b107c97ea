/** Experiment type `track_tendency`: the wear FRF of each kind of input on its own (wheel
OOR in and anti-phase, vertical profile, cross level, alignment, gauge; wear_inputs.h),
and the combined indicator of METHOD §12: the expected growth of every order under a
random track of given PSD, the track's inputs writing into the wheel plus the OOR's
feedback, for running and for the evolution loop of METHOD §3 (amplified updates). **/
#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/fourier.h"
#include "core/text.h"
#include "polywear/mechanics/track_psd.h"
#include "results/figure.h"
#include "results/report_page.h"
#include "workflows/frf_analysis.h"
#include "workflows/registry.h"
#include "workflows/running_modes.h"
#include "workflows/sweep.h"
#include "workflows/wear_inputs.h"
#include "workflows/wheelset_probe.h"

namespace polywear {
namespace {

constexpr double kPi = 3.14159265358979323846;
using mechanics::TrackComponent;

const char* const kComponents[4] = {"vertical", "alignment", "cross_level", "gauge"};

std::string psdColumn(int component) {
  return std::string("psd_") + kComponents[component] + "_m2_per_rad_per_m";
}

Json schema() {
  Json kinds = Json::array();
  for (const std::string& k : wearInputKindNames()) kinds.push_back(k);
  Json t = Json::parse(R"json({"type": "object", "properties": {
          "inputs": {"type": "array", "minItems": 1, "maxItems": 6,
                     "description": "kinds of input, each measured on its own"},
          "first_order": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 1,
                          "description": "lowest order excited"},
          "last_order": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 40,
                         "description": "highest order excited"},
          "order_amplitude_um": {"type": "number", "exclusiveMinimum": 0, "maximum": 100, "default": 0.2, "unit": "um",
                                 "description": "amplitude of each order of each input (small: the orders must not interact)"},
          "realisations": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 1,
                           "description": "runs with independent random phases per kind, averaged (H1 estimate)"},
          "settling_s": {"type": "number", "minimum": 0, "maximum": 100, "default": 0.5, "unit": "s",
                         "description": "simulated and discarded before recording"},
          "revolutions": {"type": "integer", "minimum": 1, "maximum": 10000, "default": 2,
                          "description": "revolutions recorded and averaged per run"},
          "points_per_revolution": {"type": "integer", "minimum": 64, "maximum": 65536, "default": 4096,
                                    "description": "uniform angle grid of the wear and the excitation"},
          "background_excitations": {"type": "array", "default": [],
                                     "items": {"type": "object", "x-plugin": "excitation"},
                                     "description": "excitations running under the harmonics (e.g. the random track): the transfers are then measured about the running state on them, from two runs with the harmonics of opposite sign on the same realisation"},
          "track": {"type": "object", "properties": {
              "source": {"type": "string", "enum": ["fra", "file"], "default": "fra",
                         "description": "PSD of the track: an FRA class, or a measured PSD file"},
              "fra_class": {"type": "integer", "minimum": 1, "maximum": 6, "default": 5,
                            "description": "FRA track class (source fra)"},
              "file": {"type": "string", "format": "file",
                       "description": "CSV (source file): wavelength_m and any of psd_vertical_m2_per_rad_per_m, psd_alignment_..., psd_cross_level_..., psd_gauge_... (one-sided, Ω = 2π/λ; polywear/mechanics/track_psd.h); wavelengths increasing"},
              "wavelength_min_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 10000, "default": 1.0, "unit": "m",
                                   "description": "shortest wavelength of the track's band (rail_random's default)"},
              "wavelength_max_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 10000, "default": 50.0, "unit": "m",
                                   "description": "longest wavelength of the track's band"}}},
          "initial_oor": {"type": "array", "default": [],
                          "items": {"type": "object", "x-plugin": "excitation"},
                          "description": "OOR excitation sections (plug-in oor) giving the OOR the prediction starts from; empty: round wheels"},
          "prediction": {"type": "object", "properties": {
              "iterations": {"type": "integer", "minimum": 0, "maximum": 100000, "default": 10,
                             "description": "updates of the evolution loop predicted"},
              "revolutions_per_iteration": {"type": "integer", "minimum": 1, "maximum": 10000000, "default": 1000,
                                            "description": "revolutions the loop averages per update (evolution.revolutions)"},
              "amplification": {"type": "number", "exclusiveMinimum": 0, "maximum": 1e12, "default": 1e4,
                                "description": "the loop's amplification k: one update stands for k revolutions of running"}}}}})json");
  t["properties"]["inputs"]["items"] = {{"type", "string"}, {"enum", kinds}};
  t["properties"]["inputs"]["default"] = kinds;
  return experimentSchema({{"wear", wearSectionSchema()}, {"track_tendency", t}});
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  const Json& t = config["track_tendency"];
  if (!config["excitations"].empty())
    diag.add("/excitations",
             "track_tendency makes its own harmonic excitations; put a random track under them in "
             "track_tendency.background_excitations, leave excitations empty");
  if (t["first_order"].get<int>() > t["last_order"].get<int>())
    diag.add("/track_tendency/first_order", "must not exceed last_order (" +
                                                t["last_order"].dump() + "), got " +
                                                t["first_order"].dump());
  if (2 * t["last_order"].get<int>() >= t["points_per_revolution"].get<int>())
    diag.add("/track_tendency/last_order",
             "must be below points_per_revolution / 2 (" +
                 std::to_string(t["points_per_revolution"].get<int>() / 2) + ")");
  const Json& tr = t["track"];
  if (tr["wavelength_min_m"].get<double>() >= tr["wavelength_max_m"].get<double>())
    diag.add("/track_tendency/track/wavelength_min_m",
             "must be below wavelength_max_m (" + tr["wavelength_max_m"].dump() + " m), got " +
                 tr["wavelength_min_m"].dump() + " m");
  if (tr["source"] == "file") {
    if (!tr.contains("file")) {
      diag.add("/track_tendency/track/file", "source 'file' needs a PSD file");
    } else {
      std::string why;
      const std::optional<report::CsvData> d =
          report::CsvData::read(tr["file"].get<std::string>(), 64u << 20, &why);
      if (!d) {
        diag.add("/track_tendency/track/file", "cannot be read: " + why);
      } else if (!d->has("wavelength_m")) {
        diag.add("/track_tendency/track/file", "needs a column wavelength_m (m)");
      } else {
        const std::vector<double> w = d->numbers("wavelength_m");
        for (std::size_t i = 0; i < w.size(); ++i)
          if (!(w[i] > 0.0) || (i > 0 && !(w[i] > w[i - 1]))) {
            diag.add("/track_tendency/track/file",
                     "wavelength_m must be > 0 m and increasing; row " + std::to_string(i + 1) +
                         " has " + formatNumber(w[i]));
            break;
          }
        int found = 0;
        for (int k = 0; k < 4; ++k) {
          if (!d->has(psdColumn(k))) continue;
          ++found;
          for (double s : d->numbers(psdColumn(k)))
            if (!(s >= 0.0)) {
              diag.add(
                  "/track_tendency/track/file",
                  psdColumn(k) + " must be >= 0 m²/(rad/m) in every row, got " + formatNumber(s));
              break;
            }
        }
        if (found == 0)
          diag.add("/track_tendency/track/file",
                   "needs at least one column psd_<vertical|alignment|cross_level|gauge>_m2_per_"
                   "rad_per_m");
      }
    }
  }
  for (const char* name : {"initial_oor", "background_excitations"})
    for (std::size_t i = 0; i < t[name].size(); ++i)
      if (std::string(name) == "initial_oor" && t[name][i]["plugin"] != "oor")
        diag.add(
            "/track_tendency/initial_oor/" + std::to_string(i) + "/plugin",
            "must be 'oor' (the initial OOR of the wheels), got " + t[name][i]["plugin"].dump());
}

/** Variance of the track component in the band of order n on a wheel of circumference C
(Ω from 2π(n − ½)/C to 2π(n + ½)/C), clipped to the track's band. **/
class TrackSpectrum {
 public:
  explicit TrackSpectrum(const Json& t) : t_(t) {
    if (t["source"] == "fra") {
      fra_ = mechanics::findFraClass(t["fra_class"]);
    } else {
      std::string why;
      const std::optional<report::CsvData> d =
          report::CsvData::read(t["file"].get<std::string>(), 64u << 20, &why);
      if (!d) throw RunError("track PSD file: " + why);
      wavelength_ = d->numbers("wavelength_m");
      for (int k = 0; k < 4; ++k)
        if (d->has(psdColumn(k))) psd_[k] = d->numbers(psdColumn(k));
    }
    omega_lo_ = 2.0 * kPi / t["wavelength_max_m"].get<double>();
    omega_hi_ = 2.0 * kPi / t["wavelength_min_m"].get<double>();
  }
  /** m² **/
  double bandVariance(int component, int n, double C) const {
    const double a = std::max(omega_lo_, 2.0 * kPi * (n - 0.5) / C),
                 b = std::min(omega_hi_, 2.0 * kPi * (n + 0.5) / C);
    if (!(b > a)) return 0.0;
    if (t_["source"] == "fra")
      return mechanics::calcFraBandVariance(fra_, static_cast<TrackComponent>(component), a, b);
    if (psd_[component].empty()) return 0.0;
    // Log-log interpolation of the measured PSD at the band's centre, times its width.
    const double omega = 0.5 * (a + b), lambda = 2.0 * kPi / omega;
    const std::vector<double>& w = wavelength_;
    const std::vector<double>& s = psd_[component];
    if (lambda < w.front() || lambda > w.back()) return 0.0;
    std::size_t j = 1;
    while (j + 1 < w.size() && w[j] < lambda) ++j;
    const double x0 = std::log(w[j - 1]), x1 = std::log(w[j]);
    const double y0 = std::log(std::max(s[j - 1], 1e-300)), y1 = std::log(std::max(s[j], 1e-300));
    const double y = y0 + (y1 - y0) * (std::log(lambda) - x0) / (x1 - x0);
    return std::exp(y) * (b - a);
  }

 private:
  Json t_;
  mechanics::FraClass fra_;
  std::vector<double> wavelength_;
  std::vector<double> psd_[4];
  double omega_lo_ = 0.0, omega_hi_ = 0.0;
};

/** E_N of E_{i+1} = g E_i + q from E_0 (mean square amplitudes). **/
double iterateMeanSquare(double g, double q, double e0, double steps) {
  if (steps <= 0.0) return e0;
  const double lg = std::log(g);
  const double gn = std::exp(steps * lg);
  const double sum = std::abs(g - 1.0) < 1e-14 ? steps : std::expm1(steps * lg) / (g - 1.0);
  return gn * e0 + q * sum;
}

struct KindResult {
  WearInputKind kind;
  std::vector<frf::FrfPoint> points;
  std::vector<double> tendency;
  std::vector<double> boundaries_Hz;
  frf::SpeedReport report;
};

/** Orders sorted by a value, largest first. **/
Json ranked(const std::vector<int>& orders, const std::vector<double>& value, std::size_t top) {
  std::vector<std::size_t> idx(orders.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(),
                   [&](std::size_t a, std::size_t b) { return value[a] > value[b]; });
  Json j = Json::array();
  for (std::size_t i = 0; i < idx.size() && i < top; ++i) j.push_back(orders[idx[i]]);
  return j;
}

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const Json& s = ctx.config["track_tendency"];
  const double C = c.circumference_m(), V = c.speed_m_s();
  const int n0 = s["first_order"], n1 = s["last_order"];
  WearProbeSettings ps;
  ps.settling_s = s["settling_s"];
  ps.revolutions = s["revolutions"];
  ps.points = s["points_per_revolution"].get<std::size_t>();
  ps.background = s["background_excitations"];
  const bool differential = !ps.background.empty();

  std::vector<std::string> kinds;
  for (const Json& k : s["inputs"]) kinds.push_back(k);

  // One sweep point per kind (threads, MPI ranks). With a background, each run is paired
  // with one of the negated harmonics on the same realisation, and half their difference
  // leaves the transfer about the running state on the background.
  std::atomic<std::size_t> finished{0};
  ctx.progress.start("track_tendency", static_cast<double>(kinds.size()));
  const std::vector<Json> computed = runSweep(
      kinds.size(), ctx.options.jobs,
      [&](std::size_t k) {
        const frf::Probe plain = makeWearProbe(c, ctx.plugins, ctx.config["wear"], kinds[k], ps);
        const frf::Probe probe = [&](const frf::HarmonicExcitation& e) {
          frf::ProbeGrids g = plain(e);
          if (!differential) return g;
          frf::HarmonicExcitation neg = e;
          for (double& p : neg.phases_rad) p += kPi;
          const frf::ProbeGrids m = plain(neg);
          for (std::size_t j = 0; j < g.excitation.size(); ++j)
            g.excitation[j] = 0.5 * (g.excitation[j] - m.excitation[j]);
          for (std::size_t q = 0; q < g.responses.size(); ++q)
            for (std::size_t j = 0; j < g.responses[q].size(); ++j)
              g.responses[q][j] = 0.5 * (g.responses[q][j] - m.responses[q][j]);
          return g;
        };
        frf::MultiOrderSettings ms;
        ms.speed_m_s = V;
        ms.first_order = n0;
        ms.last_order = n1;
        ms.amplitude_m = s["order_amplitude_um"].get<double>() * 1e-6;
        ms.realisations = s["realisations"];
        ms.seed = c.seed;
        ms.circumference_m = C;
        Json out = Json::array();
        for (const frf::FrfPoint& p : frf::calcMultiOrderFrf(ms, probe)) {
          Json h = Json::array();
          for (const frf::Complex& x : p.transfer) h.push_back({x.real(), x.imag()});
          out.push_back({{"f", p.frequency_Hz}, {"n", p.order}, {"h", h}});
        }
        return out;
      },
      [&](std::size_t) {
        const std::size_t k = ++finished;
        ctx.progress.update(
            static_cast<double>(k),
            std::to_string(k) + "/" + std::to_string(kinds.size()) + " kinds on this process");
      });
  ctx.progress.finish();

  std::vector<KindResult> results;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    KindResult kr;
    kr.kind = findWearInputKind(kinds[k]);
    for (const Json& j : computed[k]) {
      frf::FrfPoint p;
      p.frequency_Hz = j["f"];
      p.speed_m_s = V;
      p.order = j["n"];
      for (const Json& h : j["h"]) p.transfer.push_back({h[0].get<double>(), h[1].get<double>()});
      kr.points.push_back(p);
    }
    std::vector<frf::Complex> h;
    std::vector<double> f;
    for (const frf::FrfPoint& p : kr.points) {
      h.push_back(p.transfer[0]);
      f.push_back(p.frequency_Hz);
    }
    kr.tendency = frf::calcTendency(h);
    kr.boundaries_Hz = frf::findBoundaryFrequencies(f, kr.tendency);
    kr.report = frf::calcSpeedReport(f, kr.tendency, V, C, n1);
    results.push_back(std::move(kr));
  }

  // The modes at this speed, for the boundaries.
  const RunningModes modes = calcRunningModes(c, ctx.plugins, V);

  // Transfers table.
  std::vector<std::string> t_kind;
  std::vector<double> t_order, t_f, t_amp, t_phase, t_et, t_re, t_im, t_cre, t_cim, t_ratio;
  Json kinds_summary = Json::object();
  for (const KindResult& kr : results) {
    for (std::size_t i = 0; i < kr.points.size(); ++i) {
      const frf::FrfPoint& p = kr.points[i];
      t_kind.push_back(kr.kind.name);
      t_order.push_back(p.order);
      t_f.push_back(p.frequency_Hz);
      t_amp.push_back(frf::amplitudeOf(p.transfer[0]));
      t_phase.push_back(frf::phaseDegOf(p.transfer[0]));
      t_et.push_back(kr.tendency[i]);
      t_re.push_back(p.transfer[0].real());
      t_im.push_back(p.transfer[0].imag());
      t_cre.push_back(p.transfer[1].real());
      t_cim.push_back(p.transfer[1].imag());
      t_ratio.push_back(std::abs(p.transfer[0]) > 0.0
                            ? std::abs(p.transfer[1]) / std::abs(p.transfer[0])
                            : std::numeric_limits<double>::quiet_NaN());
    }
    Json boundaries = Json::array();
    for (double fb : kr.boundaries_Hz) {
      const std::optional<RunningMode> m = findModeNear(modes.modes, fb, kr.kind.antisymmetric);
      boundaries.push_back(
          {{"frequency_Hz", std::round(fb * 100.0) / 100.0},
           {"order", std::round(fb * C / V * 100.0) / 100.0},
           {"mode",
            m ? Json(describeBoundary(modes.modes, fb, kr.kind.antisymmetric)) : Json(nullptr)},
           {"mode_frequency_Hz",
            m ? Json(std::round(m->mode.undamped_frequency_Hz * 100.0) / 100.0) : Json(nullptr)}});
    }
    double largest_cross = 0.0;
    for (double r :
         std::vector<double>(t_ratio.end() - static_cast<long>(kr.points.size()), t_ratio.end()))
      if (std::isfinite(r)) largest_cross = std::max(largest_cross, r);
    kinds_summary[kr.kind.name] = {
        {"label", kr.kind.label},
        {"writes_into", kr.kind.antisymmetric ? "half the left-right difference of the wear"
                                              : "the mean wear of the two wheels"},
        {"boundaries", boundaries},
        {"growing_orders", kr.report.growing_orders},
        {"dominant_order",
         kr.report.dominant_order ? Json(*kr.report.dominant_order) : Json(nullptr)},
        {"largest_other_part_ratio", largest_cross}};
  }
  CsvTable transfers;
  transfers.addText("input", t_kind)
      .add("order", t_order)
      .add("frequency_Hz", t_f)
      .add("amplitude", t_amp)
      .add("phase_deg", t_phase)
      .add("tendency", t_et)
      .add("transfer_real", t_re)
      .add("transfer_imag", t_im)
      .add("other_part_real", t_cre)
      .add("other_part_imag", t_cim)
      .add("other_part_ratio", t_ratio);
  ctx.results.writeCsv("transfers.csv", transfers);

  // The indicator (METHOD §12), per order and per part of the wear (0: mean of the
  // wheels, 1: half their difference).
  const TrackSpectrum spectrum(s["track"]);
  std::array<std::vector<double>, 2> s0_ms, feedback, forcing, run_ms, loop_ms;
  std::array<std::array<std::vector<double>, 4>, 2> forcing_by;
  std::array<std::vector<double>, 2> initial;  // wheel grids
  {
    std::array<std::vector<double>, 2> w = {std::vector<double>(ps.points, 0.0),
                                            std::vector<double>(ps.points, 0.0)};
    if (!s["initial_oor"].empty()) {
      model::ExcitationSet set(ctx.plugins, s["initial_oor"]);
      set.prepare(excitationSetup(c, 0, 0, c.run.track_start_m, c.run.track_start_m + C));
      w = set.sampleWheels(ps.points);
    }
    initial = w;
  }
  const auto cl = analysis::calcOrderCoefficients(initial[0], n1);
  const auto cr = analysis::calcOrderCoefficients(initial[1], n1);
  const Json& pr = s["prediction"];
  const double k_amp = pr["amplification"], n_rev = pr["revolutions_per_iteration"].get<double>(),
               iterations = pr["iterations"].get<double>();
  const double running_revolutions = iterations * k_amp;
  std::vector<int> orders;
  std::vector<double> o_f, o_lambda;
  for (int n = n0; n <= n1; ++n) {
    orders.push_back(n);
    o_f.push_back(n * V / C);
    o_lambda.push_back(C / n);
    const std::size_t i = static_cast<std::size_t>(n - n0);
    for (int part = 0; part < 2; ++part) {
      const std::complex<double> a0 =
          0.5 * (cl[static_cast<std::size_t>(n)] +
                 (part == 0 ? 1.0 : -1.0) * cr[static_cast<std::size_t>(n)]);
      // OOR feedback of this part, from the OOR kind that writes into it.
      frf::Complex H = 0.0;
      bool have_h = false;
      for (const KindResult& kr : results)
        if (kr.kind.track_component < 0 && kr.kind.name.rfind("oor", 0) == 0 &&
            kr.kind.antisymmetric == (part == 1)) {
          H = kr.points[i].transfer[0];
          have_h = true;
        }
      double q = 0.0;
      std::array<double, 4> by = {0, 0, 0, 0};
      for (const KindResult& kr : results) {
        // Only the part a kind writes into by symmetry: what an antisymmetric input leaves
        // in the mean of the wheels is of second order in its amplitude (the wear is
        // quadratic in the creepage it causes), not a transfer (METHOD §12).
        if (kr.kind.track_component < 0 || kr.kind.antisymmetric != (part == 1)) continue;
        // Mean square of the component's order-n amplitude over one revolution of track:
        // twice the variance in the order's band (a sinusoid of amplitude A has variance
        // A²/2); its wear in this part is |G|² times that, per revolution.
        const double a2 = 2.0 * spectrum.bandVariance(kr.kind.track_component, n, C);
        const frf::Complex G = kr.points[i].transfer[0];
        by[static_cast<std::size_t>(kr.kind.track_component)] = std::norm(G) * a2;
        q += std::norm(G) * a2;
      }
      const double g_run = have_h ? std::norm(1.0 - H) : 1.0;
      const double g_loop = have_h ? std::norm(1.0 - k_amp * H) : 1.0;
      s0_ms[part].push_back(std::norm(a0));
      feedback[part].push_back(g_run - 1.0);
      forcing[part].push_back(q);
      for (int comp = 0; comp < 4; ++comp) forcing_by[part][comp].push_back(by[comp]);
      run_ms[part].push_back(iterateMeanSquare(g_run, q, std::norm(a0), running_revolutions));
      loop_ms[part].push_back(
          iterateMeanSquare(g_loop, k_amp * k_amp * q / n_rev, std::norm(a0), iterations));
    }
  }
  // Per wheel: E|L|² = E|R|² = E|s|² + E|a|² (the parts are independent).
  std::vector<double> w0, wrun, wloop, change_run, change_loop, rate_dB;
  for (std::size_t i = 0; i < orders.size(); ++i) {
    w0.push_back(s0_ms[0][i] + s0_ms[1][i]);
    wrun.push_back(run_ms[0][i] + run_ms[1][i]);
    wloop.push_back(loop_ms[0][i] + loop_ms[1][i]);
    change_run.push_back(w0[i] > 0.0 ? 10.0 * std::log10(wrun[i] / w0[i])
                                     : std::numeric_limits<double>::infinity());
    change_loop.push_back(w0[i] > 0.0 ? 10.0 * std::log10(wloop[i] / w0[i])
                                      : std::numeric_limits<double>::infinity());
    // Expected growth rate of the mean square at the initial OOR, per 1e6 revolutions.
    const double dms =
        feedback[0][i] * s0_ms[0][i] + forcing[0][i] + feedback[1][i] * s0_ms[1][i] + forcing[1][i];
    rate_dB.push_back(w0[i] > 0.0 ? 10.0 / std::log(10.0) * 1e6 * dms / w0[i]
                                  : std::numeric_limits<double>::infinity());
  }
  CsvTable ind;
  std::vector<double> ord_d(orders.begin(), orders.end());
  ind.add("order", ord_d).add("frequency_Hz", o_f).add("wavelength_m", o_lambda);
  const char* part_names[2] = {"mean", "half_difference"};
  for (int part = 0; part < 2; ++part) {
    const std::string p = part_names[part];
    ind.add(p + "_initial_amplitude_m", [&] {
      std::vector<double> v;
      for (double e : s0_ms[part]) v.push_back(std::sqrt(e));
      return v;
    }());
    ind.add(p + "_feedback_per_revolution", feedback[part]);
    for (int comp = 0; comp < 4; ++comp)
      ind.add(p + "_forcing_" + kComponents[comp] + "_m2_per_revolution", forcing_by[part][comp]);
    ind.add(p + "_forcing_m2_per_revolution", forcing[part]);
  }
  ind.add("wheel_initial_amplitude_m",
          [&] {
            std::vector<double> v;
            for (double e : w0) v.push_back(std::sqrt(e));
            return v;
          }())
      .add("expected_growth_dB_per_1e6_revolutions", rate_dB)
      .add("running_rms_amplitude_m",
           [&] {
             std::vector<double> v;
             for (double e : wrun) v.push_back(std::sqrt(e));
             return v;
           }())
      .add("running_change_dB", change_run)
      .add("loop_rms_amplitude_m",
           [&] {
             std::vector<double> v;
             for (double e : wloop) v.push_back(std::sqrt(e));
             return v;
           }())
      .add("loop_change_dB", change_loop);
  ctx.results.writeCsv("indicator.csv", ind);

  // Figures: the tendency of each kind, and the indicator.
  {
    Figure fig("tendency_by_input", 1200, 750);
    std::string plot;
    const char* colours[] = {"#000000", "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
    for (std::size_t k = 0; k < results.size(); ++k) {
      CsvTable t;
      std::vector<double> o, e;
      for (std::size_t i = 0; i < results[k].points.size(); ++i) {
        o.push_back(results[k].points[i].order);
        e.push_back(results[k].tendency[i]);
      }
      t.add("order", o).add("tendency", e);
      plot += std::string(plot.empty() ? "plot " : ", ") +
              gnuplotQuote(fig.addData(results[k].kind.name, t)) +
              " using 1:2 with linespoints pt 7 ps 0.6 lw 1.5 lc rgb \"" + colours[k % 6] +
              "\" title " + gnuplotQuote(results[k].kind.label);
    }
    fig.setScript("set title " +
                  gnuplotQuote("Evolution tendency of each kind of input at " +
                               formatNumber(std::round(V * 36.0) / 10.0) +
                               " km/h (each normalised; > 0: grows)") +
                  "\nset xlabel \"order\"\nset ylabel \"tendency\"\nset yrange [-1.1:1.1]\nset "
                  "grid\nset key below\nset arrow from graph 0, first 0 to graph 1, first 0 "
                  "nohead lt 0\n" +
                  plot + "\n");
    fig.render(ctx.results);
  }
  {
    Figure fig("indicator", 1200, 800);
    CsvTable t;
    std::vector<double> fb0, fb1, q0, q1, lr, ll;
    for (std::size_t i = 0; i < orders.size(); ++i) {
      fb0.push_back(feedback[0][i]);
      fb1.push_back(feedback[1][i]);
      q0.push_back(forcing[0][i]);
      q1.push_back(forcing[1][i]);
      lr.push_back(std::isfinite(change_run[i]) ? change_run[i] : NAN);
      ll.push_back(std::isfinite(change_loop[i]) ? change_loop[i] : NAN);
    }
    t.add("order", ord_d)
        .add("feedback_mean", fb0)
        .add("feedback_half_difference", fb1)
        .add("forcing_mean", q0)
        .add("forcing_half_difference", q1)
        .add("running_change_dB", lr)
        .add("loop_change_dB", ll);
    const std::string file = fig.addData("indicator", t);
    fig.setScript(
        "set multiplot layout 3,1\nset grid\nset xlabel \"order\"\n"
        "set title \"OOR feedback |1 − H|² − 1 per revolution (> 0: the order grows by "
        "itself)\"\nset ylabel \"per revolution\"\nplot " +
        gnuplotQuote(file) +
        " using 1:2 with linespoints pt 7 ps 0.5 title \"mean of the wheels\", '' using 1:3 "
        "with linespoints pt 7 ps 0.5 title \"half difference\"\n"
        "set title \"What the random track writes into the wheel per revolution\"\nset ylabel "
        "\"m^2 per revolution\"\nset logscale y\nplot " +
        gnuplotQuote(file) +
        " using 1:($4 > 0 ? $4 : NaN) with linespoints pt 7 ps 0.5 title \"mean of the "
        "wheels\", '' using 1:($5 > 0 ? $5 : NaN) with linespoints pt 7 ps 0.5 title \"half "
        "difference\"\nunset logscale y\n"
        "set title \"Predicted change of each order's RMS amplitude per wheel\"\nset ylabel "
        "\"dB\"\nplot " +
        gnuplotQuote(file) + " using 1:6 with linespoints pt 7 ps 0.5 title " +
        gnuplotQuote("running " + formatNumber(running_revolutions) + " revolutions") +
        ", '' using 1:7 with linespoints pt 7 ps 0.5 title " +
        gnuplotQuote("evolution loop: " + formatNumber(iterations) + " updates of k = " +
                     formatNumber(k_amp) + " over " + formatNumber(n_rev) + " revolutions") +
        "\nunset multiplot\n");
    fig.render(ctx.results);
  }

  auto finite = [](const std::vector<double>& v) {
    Json j = Json::array();
    for (double x : v) j.push_back(std::isfinite(x) ? Json(x) : Json(nullptr));
    return j;
  };
  std::vector<double> rank_loop = change_loop, rank_run = change_run;
  for (std::size_t i = 0; i < orders.size(); ++i) {
    if (!std::isfinite(rank_loop[i])) rank_loop[i] = std::sqrt(wloop[i]);
    if (!std::isfinite(rank_run[i])) rank_run[i] = std::sqrt(wrun[i]);
  }
  Json summary = {
      {"type", "track_tendency"},
      {"speed_kmh", V * 3.6},
      {"circumference_m", C},
      {"orders", orders},
      {"inputs", kinds_summary},
      {"operating_point", differential ? "on the background excitations (differential runs)"
                                       : "steady rolling on a perfect track"},
      {"track", s["track"]},
      {"prediction",
       {{"running_revolutions", running_revolutions},
        {"iterations", iterations},
        {"amplification", k_amp},
        {"revolutions_per_iteration", n_rev},
        {"running_change_dB", finite(change_run)},
        {"loop_change_dB", finite(change_loop)},
        {"expected_growth_dB_per_1e6_revolutions", finite(rate_dB)},
        {"loop_rms_amplitude_um",
         [&] {
           Json j = Json::array();
           for (double e : wloop) j.push_back(std::sqrt(e) * 1e6);
           return j;
         }()},
        {"ranked_orders_loop", ranked(orders, rank_loop, 10)},
        {"ranked_orders_running", ranked(orders, rank_run, 10)}}},
      {"running_growth_rate_1_per_s", modes.growth_rate_1_per_s},
      {"indicator_note",
       "per order n and part p of the wear (mean of the wheels, half their difference): "
       "E|A|^2 after one update = |1 - kH|^2 E|A|^2 + k^2 Q / N, with H the OOR transfer of p, "
       "Q = sum over track kinds of |G|^2 * 2 * (variance of the kind in the order's band), N the "
       "revolutions averaged; running: k = N = 1, one update per revolution (METHOD §12)"}};
  ctx.results.writeJson("summary.json", summary);
}

}  // namespace

ExperimentType trackTendencyExperiment() {
  return {"track_tendency",
          "wear FRF of each kind of input (OOR, vertical, cross level, alignment, gauge) and the "
          "combined growth indicator under a random track (METHOD §12)",
          &schema, &check, &run};
}

}  // namespace polywear
