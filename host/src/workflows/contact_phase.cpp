/** Experiment type `contact_phase`: amplitude and phase of every contact response
(normal force, the three creepages, semi-axes a and b, Kalker's C11, C22, C23, the creep
forces, the contact point's shift along the wheel) and of the wear against a harmonic
excitation of order n, for the wheel OOR and for the vertical rail irregularity side by
side, for each wheel on its own (quantities that change sign between the wheels, such
as the spin creepage and the contact-angle part of the lateral creepage, would cancel
in a mean). Either swept in speed like the published FRF (METHOD §5) or at the
experiment's speed only. It shows where in the chain from excitation to wear the phase
turns, and what tells a wheel OOR from a rail irregularity of the same wavelength.
Amplitudes are per metre of excitation (the quantity's unit per m); phases of the
response against the excitation at the contact, in degrees. Both wheels get the same
harmonic (both wheels' OOR, both rails), so each wheel's response is referred to the
common excitation. **/
#include <array>
#include <cmath>

#include "core/text.h"
#include "results/figure.h"
#include "workflows/frf_analysis.h"
#include "workflows/registry.h"
#include "workflows/wheelset_probe.h"

namespace polywear {
namespace {

const std::vector<ProbeQuantity>& responseQuantities() {
  static const std::vector<ProbeQuantity> q = {ProbeQuantity::Wear,
                                               ProbeQuantity::NormalForce,
                                               ProbeQuantity::CreepageLongitudinal,
                                               ProbeQuantity::CreepageLateral,
                                               ProbeQuantity::CreepageSpin,
                                               ProbeQuantity::SemiAxisA,
                                               ProbeQuantity::SemiAxisB,
                                               ProbeQuantity::C11,
                                               ProbeQuantity::C22,
                                               ProbeQuantity::C23,
                                               ProbeQuantity::ForceLongitudinal,
                                               ProbeQuantity::ForceLateral,
                                               ProbeQuantity::ContactPointShift};
  return q;
}

Json schema() {
  return experimentSchema({{"wear", wearSectionSchema()},
                           {"contact_phase", Json::parse(R"json({"type": "object", "properties": {
          "excitation": {"type": "string", "enum": ["both", "oor", "rail"], "default": "both",
                         "description": "wheel OOR, vertical rail irregularity, or both side by side"},
          "mode": {"type": "string", "enum": ["speed_sweep", "at_speed"], "default": "speed_sweep",
                   "description": "speed_sweep: the speed swept so that the frequency covers frequency_min_Hz..frequency_max_Hz; at_speed: one point at the experiment's speed_kmh (frequency order V / C)"},
          "order": {"type": "integer", "minimum": 1, "maximum": 500, "default": 5,
                    "description": "the excitation has wavelength C / order"},
          "amplitude_um": {"type": "number", "exclusiveMinimum": 0, "maximum": 1000, "default": 10, "unit": "um",
                           "description": "amplitude of the harmonic"},
          "frequency_min_Hz": {"type": "number", "exclusiveMinimum": 0, "default": 10, "unit": "Hz",
                               "description": "speed_sweep: first excitation frequency"},
          "frequency_max_Hz": {"type": "number", "exclusiveMinimum": 0, "maximum": 5000, "default": 300, "unit": "Hz",
                               "description": "speed_sweep: last excitation frequency"},
          "frequency_step_Hz": {"type": "number", "exclusiveMinimum": 0, "default": 10, "unit": "Hz",
                                "description": "speed_sweep: spacing of the frequencies"},
          "settling_s": {"type": "number", "minimum": 0, "maximum": 100, "default": 0.5, "unit": "s",
                         "description": "simulated and discarded before recording, at every point"},
          "revolutions": {"type": "integer", "minimum": 1, "maximum": 10000, "default": 2,
                          "description": "revolutions recorded and averaged at every point"},
          "points_per_revolution": {"type": "integer", "minimum": 64, "maximum": 65536, "default": 4096,
                                    "description": "uniform angle grid"}}})json")}});
}

void check(const Json& config, Diagnostics& diag) {
  checkSimulationSections(config, diag);
  const Json& s = config["contact_phase"];
  if (!config["excitations"].empty())
    diag.add("/excitations",
             "contact_phase makes its own harmonic excitation; leave excitations empty");
  if (s["frequency_min_Hz"].get<double>() > s["frequency_max_Hz"].get<double>())
    diag.add("/contact_phase/frequency_min_Hz", "must not exceed frequency_max_Hz");
  if (2 * s["order"].get<int>() >= s["points_per_revolution"].get<int>())
    diag.add("/contact_phase/order", "must be below points_per_revolution / 2");
}

const char* const kWheelNames[2] = {"left", "right"};

std::string columnOf(ProbeQuantity q, const std::string& channel, int wheel, const char* what) {
  const ProbeQuantityInfo i = probeQuantityInfo(q);
  return channel + "_" + kWheelNames[wheel] + "_" + i.name + "_" + what;
}

/** Per channel, wheel and response quantity: amplitude and phase at each point. **/
struct ChannelResult {
  std::array<std::vector<std::vector<double>>, 2> amplitude, phase_deg;  // [wheel][q][point]
};

void writeSweepFigures(RunContext& ctx, const CsvTable& table,
                       const std::vector<std::string>& channels, int order) {
  const std::vector<ProbeQuantity>& qs = responseQuantities();
  for (const char* what : {"amplitude", "phase_deg"}) {
    const bool phase = std::string(what) == "phase_deg";
    Figure fig(phase ? "contact_phase_phase" : "contact_phase_amplitude", 1300, 1900);
    const std::string file = fig.addData("data", table);
    std::string script =
        "set multiplot layout 7,2 title " +
        gnuplotQuote(std::string(phase ? "Phase" : "Amplitude") +
                     " of each response against a harmonic of order " + std::to_string(order) +
                     " (OOR and rail side by side, left and right wheel)") +
        "\nset grid\nset key top right font \",8\"\nset xlabel \"frequency [Hz]\"\n";
    if (phase) script += "set yrange [-180:180]\nset ytics 90\n";
    for (std::size_t q = 0; q < qs.size(); ++q) {
      const ProbeQuantityInfo info = probeQuantityInfo(qs[q]);
      script +=
          "set title " + gnuplotQuote(info.label) + "\nset ylabel " +
          gnuplotQuote(phase ? std::string("[deg]") : "[" + std::string(info.unit) + " per m]") +
          "\n";
      if (!phase) script += "set logscale y\n";
      script += "plot ";
      bool first = true;
      for (std::size_t k = 0; k < channels.size(); ++k)
        for (int w = 0; w < 2; ++w) {
          // column numbers: 1 frequency, then per channel, wheel and quantity amplitude, phase
          const std::size_t col =
              2 + ((k * 2 + static_cast<std::size_t>(w)) * qs.size() + q) * 2 + (phase ? 1 : 0);
          if (!first) script += ", ";
          first = false;
          script +=
              gnuplotQuote(file) + " using 1:" + std::to_string(col) + " with linespoints " +
              (w == 0 ? "pt 7 ps 0.4 dt 1" : "pt 6 ps 0.5 dt 2") + " lc rgb \"" +
              (channels[k] == "oor" ? "#d62728" : "#1f77b4") + "\" title " +
              gnuplotQuote((channels[k] == "oor" ? std::string("OOR, ") : std::string("rail, ")) +
                           kWheelNames[w]);
        }
      script += "\n";
      if (!phase) script += "unset logscale y\n";
    }
    script += "unset multiplot\n";
    fig.setScript(script);
    fig.render(ctx.results);
  }
}

/** At one speed: the phase of every response as clustered bars (OOR and rail, left and
right), and each amplitude relative to that of the left wheel under the OOR. **/
void writeAtSpeedFigure(RunContext& ctx, const std::vector<std::string>& channels,
                        const std::vector<ChannelResult>& results, int order, double speed_kmh,
                        double frequency_Hz) {
  const std::vector<ProbeQuantity>& qs = responseQuantities();
  CsvTable t;
  std::vector<std::string> labels;
  for (ProbeQuantity q : qs) labels.push_back(probeQuantityInfo(q).name);  // no spaces: .dat
  t.addText("quantity", labels);
  std::vector<std::string> series;
  for (std::size_t k = 0; k < channels.size(); ++k)
    for (int w = 0; w < 2; ++w) {
      std::vector<double> ph, rel;
      for (std::size_t q = 0; q < qs.size(); ++q) {
        ph.push_back(results[k].phase_deg[w][q][0]);
        const double ref = results[0].amplitude[0][q][0];
        rel.push_back(ref > 0 ? results[k].amplitude[w][q][0] / ref : 0.0);
      }
      const std::string name = channels[k] + "_" + kWheelNames[w];
      t.add(name + "_phase_deg", ph).add(name + "_relative_amplitude", rel);
      series.push_back((channels[k] == "oor" ? std::string("OOR, ") : std::string("rail, ")) +
                       kWheelNames[w] + " wheel");
    }
  Figure fig("contact_phase_at_speed", 1400, 1000);
  const std::string file = fig.addData("data", t);
  std::string script =
      "set termoption noenhanced\nset multiplot layout 2,1 title " +
      gnuplotQuote("Contact responses to a harmonic of order " + std::to_string(order) + " at " +
                   formatNumber(std::round(speed_kmh * 10) / 10) + " km/h (" +
                   formatNumber(std::round(frequency_Hz * 10) / 10) + " Hz)") +
      "\nset style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 "
      "border -1\nset boxwidth 0.9\nset grid ytics\nset xtics rotate by -35 font \",9\"\n"
      "set key outside right top font \",9\"\n";
  const char* colours[] = {"#d62728", "#ff9896", "#1f77b4", "#aec7e8"};
  for (int panel = 0; panel < 2; ++panel) {
    script += panel == 0 ? "set title \"phase of the response against the excitation\"\nset ylabel "
                           "\"[deg]\"\nset yrange [-180:180]\nset ytics 90\n"
                         : "set title \"amplitude relative to the left wheel under the OOR\"\nset "
                           "ylabel \"[-]\"\nset logscale y\nset yrange [*:*]\nset ytics auto\n";
    script += "plot ";
    for (std::size_t i = 0; i < series.size(); ++i) {
      if (i) script += ", ";
      script += gnuplotQuote(file) + " using " + std::to_string(2 + 2 * i + (panel ? 1 : 0)) +
                (i == 0 ? ":xtic(1)" : "") + " lc rgb \"" + colours[i % 4] + "\" title " +
                gnuplotQuote(series[i]);
    }
    script += "\n";
  }
  script += "unset multiplot\n";
  fig.setScript(script);
  fig.render(ctx.results);
}

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const Json& s = ctx.config["contact_phase"];
  const double C = c.circumference_m();
  const bool at_speed = s["mode"] == "at_speed";
  std::vector<std::string> channels;
  if (s["excitation"] != "rail") channels.push_back("oor");
  if (s["excitation"] != "oor") channels.push_back("rail");
  const std::vector<ProbeQuantity>& qs = responseQuantities();

  frf::SpeedSweepSettings ss;
  ss.order = s["order"];
  ss.amplitude_m = s["amplitude_um"].get<double>() * 1e-6;
  ss.circumference_m = C;
  if (at_speed) {
    ss.frequencies_Hz.push_back(ss.order * c.speed_m_s() / C);
  } else {
    for (long long i = 0;; ++i) {
      const double f = s["frequency_min_Hz"].get<double>() +
                       static_cast<double>(i) * s["frequency_step_Hz"].get<double>();
      if (f > s["frequency_max_Hz"].get<double>() * (1.0 + 1e-12)) break;
      ss.frequencies_Hz.push_back(f);
    }
  }

  CsvTable table;
  table.add("frequency_Hz", ss.frequencies_Hz);
  Json summary = {{"type", "contact_phase"},
                  {"mode", s["mode"]},
                  {"order", ss.order},
                  {"amplitude_unit", "unit of the quantity per m of excitation"},
                  {"frequency_Hz", ss.frequencies_Hz}};
  if (at_speed) summary["speed_kmh"] = c.speed_m_s() * 3.6;
  std::vector<ChannelResult> results;
  for (const std::string& channel : channels) {
    const frf::Probe probe = [&](const frf::HarmonicExcitation& e) {
      SimulationCase ce = c;
      ce.run.speed_m_s = e.speed_m_s;
      ProbeOptions o;
      o.settling_s = s["settling_s"];
      o.revolutions = s["revolutions"];
      o.points = s["points_per_revolution"].get<std::size_t>();
      o.quantities = qs;
      o.quantities.push_back(channel == "oor" ? ProbeQuantity::Oor : ProbeQuantity::RailVertical);
      const ProbeOutput out =
          runWheelsetProbe(ce, ctx.plugins, ctx.config["wear"],
                           harmonicExcitationSections(ctx.plugins, channel, e, C), o);
      frf::ProbeGrids g;
      g.excitation = out.grids[0][o.quantities.size() - 1];
      for (int w = 0; w < 2; ++w)
        for (std::size_t q = 0; q < qs.size(); ++q) g.responses.push_back(out.grids[w][q]);
      return g;
    };
    const std::vector<frf::FrfPoint> points = frf::calcSpeedSweepFrf(
        ss, probe, makeSweepRunner(ctx.options.jobs, ctx.progress, "contact_phase " + channel));
    ChannelResult cr;
    for (int w = 0; w < 2; ++w) {
      for (std::size_t q = 0; q < qs.size(); ++q) {
        std::vector<double> amp, ph;
        for (const frf::FrfPoint& p : points) {
          const frf::Complex h = p.transfer[static_cast<std::size_t>(w) * qs.size() + q];
          amp.push_back(frf::amplitudeOf(h));
          ph.push_back(frf::phaseDegOf(h));
        }
        const ProbeQuantityInfo info = probeQuantityInfo(qs[q]);
        table.add(columnOf(qs[q], channel, w, "amplitude"), amp)
            .add(columnOf(qs[q], channel, w, "phase_deg"), ph);
        summary[channel][kWheelNames[w]][info.name] = {
            {"unit", std::string(info.unit) + " per m"}, {"amplitude", amp}, {"phase_deg", ph}};
        cr.amplitude[w].push_back(amp);
        cr.phase_deg[w].push_back(ph);
      }
    }
    results.push_back(std::move(cr));
  }
  ctx.results.writeCsv("contact_phase.csv", table);

  if (at_speed)
    writeAtSpeedFigure(ctx, channels, results, ss.order, c.speed_m_s() * 3.6,
                       ss.frequencies_Hz.front());
  else if (ss.frequencies_Hz.size() >= 2)
    writeSweepFigures(ctx, table, channels, ss.order);
  ctx.results.writeJson("summary.json", summary);
}

}  // namespace

ExperimentType contactPhaseExperiment() {
  return {
      "contact_phase",
      "amplitude and phase of each contact response and the wear against a harmonic (OOR, rail)",
      &schema, &check, &run};
}

}  // namespace polywear
