#include "workflows/wheelset_probe.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "analysis/angle_grid.h"
#include "core/schema.h"
#include "workflows/revolutions.h"
#include "workflows/sweep.h"
#include "workflows/wear_evaluator.h"

namespace polywear {

namespace {
constexpr double kPi = 3.14159265358979323846;

double valueOf(ProbeQuantity q, const model::ContactRecord& r, WearEvaluator& wear) {
  switch (q) {
    case ProbeQuantity::Wear:
      return wear.evaluate(r).depth_m;
    case ProbeQuantity::Oor:
      return r.oor_m;
    case ProbeQuantity::RailVertical:
      return r.rail_vertical_m;
    case ProbeQuantity::NormalForce:
      return r.output.normal_force_N;
    case ProbeQuantity::CreepageLongitudinal:
      return r.input.creepage.longitudinal;
    case ProbeQuantity::CreepageLateral:
      return r.input.creepage.lateral;
    case ProbeQuantity::CreepageSpin:
      return r.input.creepage.spin_1_per_m;
    case ProbeQuantity::SemiAxisA:
      return r.output.semi_axis_a_m;
    case ProbeQuantity::SemiAxisB:
      return r.output.semi_axis_b_m;
    case ProbeQuantity::C11:
      return r.output.c11;
    case ProbeQuantity::C22:
      return r.output.c22;
    case ProbeQuantity::C23:
      return r.output.c23;
    case ProbeQuantity::ForceLongitudinal:
      return r.output.force_longitudinal_N;
    case ProbeQuantity::ForceLateral:
      return r.output.force_lateral_N;
    case ProbeQuantity::ContactPointShift:
      return r.contact_point_shift_m;
    case ProbeQuantity::RailLateral:
      return r.rail_lateral_m;
  }
  return 0.0;
}
}  // namespace

ProbeQuantityInfo probeQuantityInfo(ProbeQuantity q) {
  switch (q) {
    case ProbeQuantity::Wear:
      return {"wear_depth", "m", "wear depth per passage"};
    case ProbeQuantity::Oor:
      return {"oor", "m", "radius deviation at the contact"};
    case ProbeQuantity::RailVertical:
      return {"rail_vertical", "m", "rail height at the contact"};
    case ProbeQuantity::NormalForce:
      return {"normal_force", "N", "normal force N"};
    case ProbeQuantity::CreepageLongitudinal:
      return {"creepage_longitudinal", "-", "longitudinal creepage ξ"};
    case ProbeQuantity::CreepageLateral:
      return {"creepage_lateral", "-", "lateral creepage η"};
    case ProbeQuantity::CreepageSpin:
      return {"creepage_spin", "1/m", "spin creepage φ"};
    case ProbeQuantity::SemiAxisA:
      return {"semi_axis_a", "m", "semi-axis a"};
    case ProbeQuantity::SemiAxisB:
      return {"semi_axis_b", "m", "semi-axis b"};
    case ProbeQuantity::C11:
      return {"c11", "-", "Kalker C11"};
    case ProbeQuantity::C22:
      return {"c22", "-", "Kalker C22"};
    case ProbeQuantity::C23:
      return {"c23", "-", "Kalker C23"};
    case ProbeQuantity::ForceLongitudinal:
      return {"creep_force_longitudinal", "N", "longitudinal creep force Fx"};
    case ProbeQuantity::ForceLateral:
      return {"creep_force_lateral", "N", "lateral creep force Fy"};
    case ProbeQuantity::ContactPointShift:
      return {"contact_point_shift", "m", "contact point ahead of the axle"};
    case ProbeQuantity::RailLateral:
      return {"rail_lateral", "m", "lateral rail position at the contact"};
  }
  return {"", "", ""};
}

ProbeOutput runWheelsetProbe(const SimulationCase& c0, const PluginHost& host,
                             const Json& wear_section, const Json& excitations,
                             const ProbeOptions& o, std::atomic<double>* done) {
  SimulationCase c = c0;
  c.excitations = excitations;
  const double r0 = c.model.geometry->centredRollingRadius();
  const double x_track0 = c0.run.track_start_m;
  const double x_start = x_track0 + o.track_offset_m;
  c.run.track_start_m = x_start;
  const double V = c.speed_m_s();
  const double t_end_nominal = o.settling_s + o.revolutions * 2.0 * kPi * r0 / V;

  model::ExcitationSet set(host, c.excitations);
  ExcitationSetup stretch =
      excitationSetup(c, 0, o.segment, x_start - 1.0, x_start + V * t_end_nominal * 1.1 + 2.0);
  if (o.prepared_length_m > 0.0) {
    ExcitationSetup whole = stretch;
    whole.track_start_m = x_track0 - 1.0 - trackNeededBehind_m(c);
    whole.track_end_m = std::max(x_track0 + o.prepared_length_m, stretch.track_end_m);
    set.prepare(whole);
  } else {
    set.prepare(stretch);
  }
  auto system = makeWheelsetSystem(c, host);
  system->setTrackInputs(set.sampleTrack(stretch, c.rail_sample_step_m));
  const auto wheels = set.sampleWheels(o.points);
  for (std::uint32_t w = 0; w < 2; ++w) system->setWheelOor(w, model::PeriodicGrid(wheels[w]));

  const double theta0 = std::fmod((x_start - x_track0) / r0, 2.0 * kPi);
  const double omega = system->nominalSpinRate();
  const double settling_revolutions = omega * o.settling_s / (2.0 * kPi);
  const std::size_t nq = o.quantities.size();
  std::array<std::unique_ptr<WearEvaluator>, 2> wear;
  for (int w = 0; w < 2; ++w)
    wear[w] = std::make_unique<WearEvaluator>(host, wear_section, c.contact);

  // One channel per quantity; revolution by revolution the wear, a channel of its own
  // when it is not among the quantities.
  RevolutionWindow window;
  window.start_angle_rad = theta0;
  window.settling_revolutions = settling_revolutions;
  window.revolutions = o.revolutions;
  window.points_per_revolution = o.points;
  window.channels = nq;
  window.periodic_start_orders = o.periodic_start_orders;
  if (o.per_revolution) {
    std::size_t q = 0;
    while (q < nq && o.quantities[q] != ProbeQuantity::Wear) ++q;
    if (q == nq) window.channels = nq + 1;
    window.per_revolution_channel = static_cast<int>(q);
  }
  const RevolutionGrids grids = runRevolutions(
      *system, c.integrator, window,
      [&](std::uint32_t w, const model::ContactRecord& rec, double* v) {
        for (std::size_t q = 0; q < nq; ++q) v[q] = valueOf(o.quantities[q], rec, *wear[w]);
        if (window.channels > nq) v[nq] = valueOf(ProbeQuantity::Wear, rec, *wear[w]);
      },
      [&](double turned) {
        if (done) *done = turned - settling_revolutions;
      });
  ProbeOutput out;
  out.steps = grids.steps;
  for (std::uint32_t w = 0; w < 2; ++w) {
    for (std::size_t q = 0; q < nq; ++q) out.grids[w].push_back(grids.average(w, q));
    for (const analysis::AngleAccumulator& a : grids.per_revolution[w])
      out.wear_per_revolution[w].push_back(a.average());
  }
  return out;
}

Json resolvedExcitationSection(const PluginHost& host, Json section) {
  Diagnostics diag;
  SchemaContext ctx;
  host.validateSection(PluginKind::Excitation, section, "/excitation", diag, ctx);
  if (!diag.empty()) {
    std::string msg = "an excitation built for the analysis is invalid:";
    for (const Diagnostic& d : diag.items()) msg += " " + d.where + ": " + d.message + ";";
    throw RunError(msg);
  }
  return section;
}

Json harmonicExcitationSections(const PluginHost& host, const std::string& channel,
                                const frf::HarmonicExcitation& e, double C, bool anti_phase) {
  Json list = Json::array();
  // One section for both sides, or one per side with the right one shifted by 180°.
  const std::vector<std::pair<std::string, double>> sides =
      anti_phase ? std::vector<std::pair<std::string, double>>{{"left", 0.0}, {"right", 180.0}}
                 : std::vector<std::pair<std::string, double>>{{"both", 0.0}};
  for (const auto& side_shift : sides) {
    const std::string& side = side_shift.first;
    const double shift_deg = side_shift.second;  // a lambda may not capture a binding in C++17
    auto phaseDeg = [&](std::size_t i) {
      return std::fmod(e.phases_rad[i] * 180.0 / kPi + shift_deg, 360.0);
    };
    if (channel == "oor") {
      Json harmonics = Json::array();
      for (std::size_t i = 0; i < e.orders.size(); ++i)
        harmonics.push_back({{"order", e.orders[i]},
                             {"amplitude_um", e.amplitudes_m[i] * 1e6},
                             {"phase_deg", phaseDeg(i)}});
      list.push_back(resolvedExcitationSection(
          host,
          {{"plugin", "oor"},
           {"params", {{"wheel", side}, {"source", "harmonics"}, {"harmonics", harmonics}}}}));
    } else {
      for (std::size_t i = 0; i < e.orders.size(); ++i)
        list.push_back(resolvedExcitationSection(host, {{"plugin", "rail_harmonic"},
                                                        {"params",
                                                         {{"wavelength_m", C / e.orders[i]},
                                                          {"amplitude_um", e.amplitudes_m[i] * 1e6},
                                                          {"phase_deg", phaseDeg(i)},
                                                          {"component", "vertical"},
                                                          {"rail", side}}}}));
    }
  }
  return list;
}

frf::ProbeRunner makeSweepRunner(int jobs, Progress& progress, const std::string& task) {
  return [jobs, &progress, task](const std::vector<frf::HarmonicExcitation>& requests,
                                 const frf::Probe& probe) {
    std::atomic<std::size_t> finished{0};
    const double total = static_cast<double>(requests.size());
    progress.start(task, total);
    const std::vector<Json> results = runSweep(
        requests.size(), jobs,
        [&](std::size_t i) {
          const frf::ProbeGrids g = probe(requests[i]);
          return Json{{"excitation", g.excitation}, {"responses", g.responses}};
        },
        [&](std::size_t) {
          const std::size_t k = ++finished;
          progress.update(static_cast<double>(k), std::to_string(k) + "/" +
                                                      std::to_string(requests.size()) +
                                                      " points on this process");
        });
    progress.finish();
    std::vector<frf::ProbeGrids> grids;
    for (const Json& j : results)
      grids.push_back({j["excitation"].get<std::vector<double>>(),
                       j["responses"].get<std::vector<std::vector<double>>>()});
    return grids;
  };
}

std::vector<double> wheelAverage(const ProbeOutput& out, std::size_t q, double right_sign) {
  std::vector<double> a = out.grids[0][q];
  for (std::size_t j = 0; j < a.size(); ++j) a[j] = 0.5 * (a[j] + right_sign * out.grids[1][q][j]);
  return a;
}

}  // namespace polywear
