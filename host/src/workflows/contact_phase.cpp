/** Experiment type `contact_phase`: amplitude and phase of every contact response
(normal force, the three creepages, semi-axes a and b, Kalker's C11, C22, C23) and of
the wear against a harmonic excitation of order n, swept in speed like the published FRF
(METHOD §5), for the wheel OOR and for the vertical rail irregularity side by side. It
shows where in the chain from excitation to wear the phase turns. Amplitudes are per
metre of excitation (the quantity's unit per m); phases of the response against the
excitation at the contact, in degrees. **/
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
                                               ProbeQuantity::C23};
  return q;
}

Json schema() {
  return experimentSchema({{"wear", wearSectionSchema()},
                           {"contact_phase", Json::parse(R"json({"type": "object", "properties": {
          "excitation": {"type": "string", "enum": ["both", "oor", "rail"], "default": "both",
                         "description": "wheel OOR, vertical rail irregularity, or both side by side"},
          "order": {"type": "integer", "minimum": 1, "maximum": 500, "default": 5,
                    "description": "the excitation has wavelength C / order"},
          "amplitude_um": {"type": "number", "exclusiveMinimum": 0, "maximum": 1000, "default": 10, "unit": "um",
                           "description": "amplitude of the harmonic"},
          "frequency_min_Hz": {"type": "number", "exclusiveMinimum": 0, "default": 10, "unit": "Hz",
                               "description": "first excitation frequency"},
          "frequency_max_Hz": {"type": "number", "exclusiveMinimum": 0, "maximum": 5000, "default": 300, "unit": "Hz",
                               "description": "last excitation frequency"},
          "frequency_step_Hz": {"type": "number", "exclusiveMinimum": 0, "default": 10, "unit": "Hz",
                                "description": "spacing of the frequencies"},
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

std::string columnOf(ProbeQuantity q, const std::string& channel, const char* what) {
  const ProbeQuantityInfo i = probeQuantityInfo(q);
  return channel + "_" + i.name + "_" + what;
}

void run(RunContext& ctx) {
  const SimulationCase c = simulationCaseFrom(ctx.config);
  const Json& s = ctx.config["contact_phase"];
  const double C = c.circumference_m();
  std::vector<std::string> channels;
  if (s["excitation"] != "rail") channels.push_back("oor");
  if (s["excitation"] != "oor") channels.push_back("rail");

  frf::SpeedSweepSettings ss;
  ss.order = s["order"];
  ss.amplitude_m = s["amplitude_um"].get<double>() * 1e-6;
  ss.circumference_m = C;
  for (long long i = 0;; ++i) {
    const double f = s["frequency_min_Hz"].get<double>() +
                     static_cast<double>(i) * s["frequency_step_Hz"].get<double>();
    if (f > s["frequency_max_Hz"].get<double>() * (1.0 + 1e-12)) break;
    ss.frequencies_Hz.push_back(f);
  }

  CsvTable table;
  table.add("frequency_Hz", ss.frequencies_Hz);
  Json summary = {{"type", "contact_phase"},
                  {"order", ss.order},
                  {"amplitude_unit", "unit of the quantity per m of excitation"},
                  {"frequency_Hz", ss.frequencies_Hz}};
  for (const std::string& channel : channels) {
    const frf::Probe probe = [&](const frf::HarmonicExcitation& e) {
      SimulationCase ce = c;
      ce.run.speed_m_s = e.speed_m_s;
      ProbeOptions o;
      o.settling_s = s["settling_s"];
      o.revolutions = s["revolutions"];
      o.points = s["points_per_revolution"].get<std::size_t>();
      o.quantities = responseQuantities();
      o.quantities.push_back(channel == "oor" ? ProbeQuantity::Oor : ProbeQuantity::RailVertical);
      const ProbeOutput out =
          runWheelsetProbe(ce, ctx.plugins, ctx.config["wear"],
                           harmonicExcitationSections(ctx.plugins, channel, e, C), o);
      frf::ProbeGrids g;
      g.excitation = wheelAverage(out, o.quantities.size() - 1);
      for (std::size_t q = 0; q + 1 < o.quantities.size(); ++q)
        g.responses.push_back(wheelAverage(out, q));
      return g;
    };
    const std::vector<frf::FrfPoint> points = frf::calcSpeedSweepFrf(
        ss, probe, makeSweepRunner(ctx.options.jobs, ctx.progress, "contact_phase " + channel));
    for (std::size_t q = 0; q < responseQuantities().size(); ++q) {
      std::vector<double> amp, ph;
      for (const frf::FrfPoint& p : points) {
        amp.push_back(frf::amplitudeOf(p.transfer[q]));
        ph.push_back(frf::phaseDegOf(p.transfer[q]));
      }
      const ProbeQuantityInfo info = probeQuantityInfo(responseQuantities()[q]);
      table.add(columnOf(responseQuantities()[q], channel, "amplitude"), amp)
          .add(columnOf(responseQuantities()[q], channel, "phase_deg"), ph);
      summary[channel][info.name] = {
          {"unit", std::string(info.unit) + " per m"}, {"amplitude", amp}, {"phase_deg", ph}};
    }
  }
  ctx.results.writeCsv("contact_phase.csv", table);

  if (ss.frequencies_Hz.size() >= 2) {
    for (const char* what : {"amplitude", "phase_deg"}) {
      const bool phase = std::string(what) == "phase_deg";
      Figure fig(phase ? "contact_phase_phase" : "contact_phase_amplitude", 1300, 1400);
      const std::string file = fig.addData("data", table);
      std::string script = "set multiplot layout 5,2 title " +
                           gnuplotQuote(std::string(phase ? "Phase" : "Amplitude") +
                                        " of each response against a " + "harmonic of order " +
                                        std::to_string(ss.order) + " (OOR and rail side by side)") +
                           "\nset grid\nset key top right\nset xlabel \"frequency [Hz]\"\n";
      if (phase) script += "set yrange [-180:180]\nset ytics 90\n";
      for (std::size_t q = 0; q < responseQuantities().size(); ++q) {
        const ProbeQuantityInfo info = probeQuantityInfo(responseQuantities()[q]);
        script +=
            "set title " + gnuplotQuote(info.label) + "\nset ylabel " +
            gnuplotQuote(phase ? std::string("[deg]") : "[" + std::string(info.unit) + " per m]") +
            "\n";
        if (!phase) script += "set logscale y\n";
        script += "plot ";
        for (std::size_t k = 0; k < channels.size(); ++k) {
          // column numbers: 1 frequency, then per channel and quantity amplitude, phase
          const std::size_t col = 2 + (k * responseQuantities().size() + q) * 2 + (phase ? 1 : 0);
          if (k) script += ", ";
          script += gnuplotQuote(file) + " using 1:" + std::to_string(col) +
                    " with linespoints pt 7 ps 0.4 title " +
                    gnuplotQuote(channels[k] == "oor" ? "OOR" : "rail");
        }
        script += "\n";
        if (!phase) script += "unset logscale y\n";
      }
      script += "unset multiplot\n";
      fig.setScript(script);
      fig.render(ctx.results);
    }
  }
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
