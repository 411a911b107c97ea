// The findings the model reproduces, guarded so that a later change that moves them
// fails. Each tolerance comes from the physics, not from yesterday's number:
// - the P2 boundary of the wear FRF lies at the wheelset–sleeper resonance on the ballast,
//   estimated from two masses with the Hertzian contact stiffness in series; the rigid-
//   contact value √(k_b/(m_w + m_s))/2π is an upper bound;
// - the default evolution grows the orders the FRF's tendency says grow (the phase rule,
//   METHOD §4), and diminishes the others, away from the boundaries;
// - a harmonic rail irregularity of order 13, above the P2 boundary, imprints an OOR that
//   settles where the wheel's radius deviation cancels the rail in the penetration: the
//   rail's own amplitude.
#include <gtest/gtest.h>

#include <cmath>

#include "core/json_io.h"
#include "core/schema.h"
#include "model/vehicle_model.h"
#include "model/wheelset_system.h"
#include "plugins/plugin_host.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

Json runExperiment(const std::string& file, const fs::path& out,
                   const std::vector<std::string>& sets = {}) {
  std::vector<std::string> args = {"run",     (test::modelsDir() / "experiments" / file).string(),
                                   "--out",   out.string(),
                                   "--quiet", "--jobs",
                                   "2"};
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const test::CommandResult r = test::runPolywear(args);
  EXPECT_EQ(r.exit_status, 0) << r.err;
  return readJsonFile(out / "summary.json");
}

/** Lowest vertical mode of the wheelset on its primary springs, the two contact springs
(linearised Hertz, k = 3N/(2δ) each, along the vertical cos²γ) and the sleeper on the
ballast, undamped. **/
double twoMassP2Frequency_Hz() {
  Json m = Json::parse(test::readFile(test::modelsDir() / "vehicles" / "reference_wheelset.json"));
  Diagnostics d;
  SchemaContext ctx;
  ctx.search_dirs = {test::modelsDir()};
  validateSchema(model::vehicleModelSchema(), m, "", d, ctx);
  const model::VehicleModel vm = model::buildVehicleModel(m);
  PluginHost host({test::buildDir() / "bin" / "plugins"});
  auto contact = [&] {
    return host.createContact(Json{{"plugin", "hertz_fastsim"}, {"params", Json::object()}});
  };
  model::RunSettings run;
  run.speed_m_s = 70.0 / 3.6;
  model::WheelsetSystem sys(vm, run, contact(), contact());
  const SimTK::State s = sys.initialState();
  sys.system().realize(s, SimTK::Stage::Velocity);
  model::ContactRecord rec;
  sys.calcContact(s, 0, rec);
  const double cg = std::cos(rec.geometry.contact_angle_rad);
  const double kc = 2.0 * 1.5 * rec.output.normal_force_N / rec.output.penetration_m * cg * cg;
  const double kp = 2.0 * vm.suspension.stiffness_vertical_N_per_m;
  const double kb = vm.sleeper.ballast_stiffness_vertical_N_per_m;
  const double mw = vm.wheelset.mass_kg, ms = vm.sleeper.mass_kg;
  const double a = mw * ms, b = -(mw * (kc + kb) + ms * (kp + kc)),
               c = (kp + kc) * (kc + kb) - kc * kc;
  return std::sqrt((-b - std::sqrt(b * b - 4 * a * c)) / (2 * a)) / (2 * kPi);
}

TEST(Findings, TheP2BoundaryLiesAtTheWheelsetSleeperResonance) {
  test::TempDir dir("findings_p2");
  const Json s = runExperiment("wear_frf_multi_order_70kmh.json", dir / "frf");
  const double f2 = twoMassP2Frequency_Hz();
  const double rigid = std::sqrt(5.4e8 / (3562.0 + 308.0)) / (2 * kPi);
  double boundary = 0.0;
  for (const Json& b : s["boundary_frequencies_Hz"])
    if (std::abs(b.get<double>() - f2) < std::abs(boundary - f2)) boundary = b;
  std::printf("P2 boundary %.2f Hz; two-mass estimate %.2f Hz; rigid contact %.2f Hz\n", boundary,
              f2, rigid);
  // The ballast damping (ζ ≈ 0.06) and the wear's dependence on the creepage move the
  // crossing of the wear phase through ±90° by a few per cent from the undamped mode.
  EXPECT_NEAR(boundary, f2, 0.05 * f2);
  EXPECT_LT(boundary, rigid);
}

TEST(Findings, TheDefaultEvolutionGrowsTheOrdersTheTendencySaysGrow) {
  test::TempDir dir("findings_evo");
  const Json frf = runExperiment("wear_frf_multi_order_70kmh.json", dir / "frf");
  const Json evo = runExperiment("default_evolution.json", dir / "evo");
  const Json& at70 = frf["speeds"][0];
  ASSERT_EQ(at70["speed_kmh"].get<double>(), 70.0);
  std::vector<double> boundaries;
  for (const Json& b : at70["boundary_orders"]) boundaries.push_back(b);
  std::vector<int> growing;
  for (const Json& o : at70["growing_orders"]) growing.push_back(o);
  const Json& orders = evo["orders"];
  const Json& amp = evo["left"]["amplitude_um"];
  int checked = 0;
  std::string grown, shrunk;
  for (std::size_t i = 0; i < orders.size(); ++i) {
    const int n = orders[i];
    const double a0 = amp[0][i], a1 = amp[amp.size() - 1][i];
    (a1 > a0 ? grown : shrunk) += " " + std::to_string(n);
    // Within one order of a boundary the tendency is close to zero, and order 1 moves
    // with the frame's bounce at ~5 Hz rather than by wear: leave them out.
    bool near = n == 1;
    for (double b : boundaries) near = near || std::abs(n - b) < 1.0;
    if (near) continue;
    const bool grows = std::find(growing.begin(), growing.end(), n) != growing.end();
    EXPECT_EQ(a1 > a0, grows) << "order " << n << ": " << a0 << " -> " << a1
                              << " um, tendency says " << (grows ? "grows" : "diminishes");
    ++checked;
  }
  std::printf("grown:%s\nshrunk:%s\n(%d orders checked against the FRF)\n", grown.c_str(),
              shrunk.c_str(), checked);
  EXPECT_GE(checked, 30);
}

TEST(Findings, AThirteenthOrderRailImprintsAnOorThatSettlesAtTheRailAmplitude) {
  test::TempDir dir("findings_rail13");
  const Json s = runExperiment("evolution_rail_order13_70kmh.json", dir / "evo");
  const Json& levels = s["left"]["level_dB"];
  const std::size_t last = levels.size() - 1;
  const double final_dB = levels[last][12], before_dB = levels[last - 1][12];
  std::printf("order 13: %.2f dB after %zu iterations (%.3f dB in the last)\n", final_dB, last,
              final_dB - before_dB);
  // 10 µm of rail is 20 dB. The cancellation is not exact (the OOR changes the rolling
  // radius, the rail does not, so the creepages differ): within 1 dB.
  EXPECT_NEAR(final_dB, 20.0, 1.0);
  // Settled: the last iteration changes it by less than a tenth of a dB...
  EXPECT_LT(std::abs(final_dB - before_dB), 0.1);
  // ...and it approached from below: the rail imprints it.
  EXPECT_LT(levels[1][12].get<double>(), final_dB - 6.0);
}

}  // namespace
}  // namespace polywear
