// The analysis experiment types through `polywear run` on the reference model, with the
// experiment files of models/experiments cut short by --set so that CI runs them in
// seconds: each writes its summary keys and figures; sweeps give the same summary with
// any --jobs and (when built with MPI) on 2 ranks; the convergence curve for L = C/5.3
// has its minima at multiples of 10 revolutions.
#include <gtest/gtest.h>

#include <cmath>

#include "core/json_io.h"
#include "support/test_support.h"

namespace polywear {
namespace {
namespace fs = std::filesystem;

std::string experiment(const std::string& name) {
  return (test::modelsDir() / "experiments" / name).string();
}

class Analyses : public ::testing::Test {
 protected:
  test::TempDir dir{"analyses"};
  Json run(const std::string& file, const std::string& out, std::vector<std::string> sets,
           int jobs = 1) {
    std::vector<std::string> args = {
        "run",    experiment(file),    "--out", (dir / out).string(), "--quiet",
        "--jobs", std::to_string(jobs)};
    for (const std::string& s : sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    const test::CommandResult r = test::runPolywear(args);
    EXPECT_EQ(r.exit_status, 0) << r.err;
    if (r.exit_status != 0) return Json();
    return readJsonFile(dir / out / "summary.json");
  }
  void expectFigure(const std::string& out, const std::string& name) {
    EXPECT_TRUE(fs::exists(dir / out / "figures" / (name + ".gp"))) << name;
    EXPECT_TRUE(fs::exists(dir / out / "figures" / (name + ".png"))) << name;
  }
};

const std::vector<std::string> kShortSweep = {
    "wear_frf.frequency_min_Hz=40", "wear_frf.frequency_max_Hz=80", "wear_frf.frequency_step_Hz=20",
    "wear_frf.revolutions=1", "wear_frf.settling_s=0.3"};

void expectFrfContract(const Json& s, std::size_t points) {
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["type"], "wear_frf");
  for (const char* k : {"frequency_Hz", "amplitude", "phase_deg", "tendency"}) {
    ASSERT_TRUE(s[k].is_array()) << k;
    EXPECT_EQ(s[k].size(), points) << k;
  }
  ASSERT_TRUE(s["boundary_frequencies_Hz"].is_array());
  double largest = 0;
  for (std::size_t i = 0; i < points; ++i) {
    const double a = s["amplitude"][i], p = s["phase_deg"][i], t = s["tendency"][i];
    EXPECT_GT(a, 0.0);
    EXPECT_TRUE(p > -180.0 && p <= 180.0);
    largest = std::max(largest, std::abs(t));
    // Tendency is −cos(phase)·amplitude up to the common normalisation.
    EXPECT_GE(t * -std::cos(p * M_PI / 180.0), 0.0);
  }
  EXPECT_DOUBLE_EQ(largest, 1.0);
  ASSERT_TRUE(s["speeds"].is_array());
  for (const Json& v : s["speeds"]) {
    for (const char* k : {"speed_kmh", "boundary_orders", "growing_orders", "dominant_order"})
      EXPECT_TRUE(v.contains(k)) << k;
  }
}

TEST_F(Analyses, WearFrfSpeedSweepOfTheOorWritesTheContract) {
  const Json s = run("wear_frf_oor.json", "oor", kShortSweep);
  expectFrfContract(s, 3);
  EXPECT_EQ(s["excitation"], "oor");
  // The speed of each point puts the order-5 excitation at its frequency: V = f C / 5.
  EXPECT_NEAR(s["speed_kmh"][0].get<double>() / 3.6,
              40.0 * s["circumference_m"].get<double>() / 5.0, 1e-9);
  expectFigure("oor", "wear_frf");
  expectFigure("oor", "tendency");
  EXPECT_TRUE(fs::exists(dir / "oor" / "wear_frf.csv"));
  EXPECT_TRUE(fs::exists(dir / "oor" / "orders_at_speeds.csv"));
}

TEST_F(Analyses, WearFrfDoesNotDependOnJobs) {
  const Json one = run("wear_frf_rail.json", "j1", kShortSweep, 1);
  const Json two = run("wear_frf_rail.json", "j2", kShortSweep, 2);
  expectFrfContract(one, 3);
  EXPECT_EQ(one["excitation"], "rail");
  EXPECT_EQ(one, two);
}

TEST_F(Analyses, WearFrfMultiOrderWritesTheContract) {
  const Json s =
      run("wear_frf_multi_order_70kmh.json", "multi",
          {"wear_frf.last_order=12", "wear_frf.revolutions=1", "wear_frf.settling_s=0.3"});
  expectFrfContract(s, 12);
  for (int n = 1; n <= 12; ++n) EXPECT_EQ(s["order"][n - 1].get<double>(), n);
  expectFigure("multi", "tendency");
}

TEST_F(Analyses, WearFrfInAntiPhaseGrowsTheRollBandThatInPhaseDiminishes) {
  // Orders 22–26 at 70 km/h are 109–129 Hz: above P2 (~56 Hz), so in phase on both wheels
  // the wear follows the excitation (diminishing); below the roll of the wheelset on its
  // contact springs (normal-force difference peaking at ~150 Hz), so in anti-phase the
  // wear is in anti-phase with the OOR (growing): the band the full FRA evolution grows.
  const std::vector<std::string> band = {"wear_frf.first_order=22", "wear_frf.last_order=26",
                                         "wear_frf.revolutions=1", "wear_frf.settling_s=0.3"};
  const Json anti = run("wear_frf_multi_order_70kmh_anti_phase.json", "anti", band);
  const Json in = run("wear_frf_multi_order_70kmh.json", "in", band);
  expectFrfContract(anti, 5);
  expectFrfContract(in, 5);
  EXPECT_EQ(anti["wheels"], "anti_phase");
  EXPECT_EQ(in["wheels"], "in_phase");
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_GT(std::abs(anti["phase_deg"][i].get<double>()), 90.0) << "order " << 22 + i;
    EXPECT_LT(std::abs(in["phase_deg"][i].get<double>()), 90.0) << "order " << 22 + i;
  }
  std::vector<double> growing = anti["speeds"][0]["growing_orders"];
  EXPECT_EQ(growing, (std::vector<double>{22, 23, 24, 25, 26}));
  EXPECT_TRUE(in["speeds"][0]["growing_orders"].empty());
}

TEST_F(Analyses, ConvergenceForCOver5p3HasMinimaAtMultiplesOf10) {
  const Json s = run("convergence_rail_c_over_5p3.json", "conv", {"convergence.revolutions=21"});
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["type"], "convergence");
  EXPECT_EQ(s["repeat_revolutions"], 10);
  EXPECT_EQ(s["revolutions"].size(), 21u);
  EXPECT_EQ(s["std_m"].size(), 21u);
  // The deepest minima: at 10 and 20 revolutions the pattern cancels; any other count
  // leaves at least 0.38/N of it (|Σ_k e^{2πi·0.3k}|, METHOD §6), far above the rest.
  const std::vector<double> sd = s["std_m"].get<std::vector<double>>();
  for (std::size_t i = 0; i < sd.size(); ++i)
    if ((i + 1) % 10 != 0) {
      EXPECT_GT(sd[i], 10.0 * sd[9]) << "N = " << i + 1 << ": " << s["std_m"].dump();
      EXPECT_GT(sd[i], 10.0 * sd[19]) << "N = " << i + 1;
    }
  expectFigure("conv", "convergence");
}

TEST_F(Analyses, ConvergenceInSegmentsDoesNotDependOnJobs) {
  const std::vector<std::string> sets = {"convergence.revolutions=4", "convergence.segments=2",
                                         "convergence.settling_s=0.2"};
  const Json one = run("convergence_fra_class5.json", "c1", sets, 1);
  const Json two = run("convergence_fra_class5.json", "c2", sets, 2);
  ASSERT_TRUE(one.is_object());
  EXPECT_EQ(one["std_m"].size(), 4u);
  EXPECT_TRUE(one["repeat_revolutions"].is_null());
  EXPECT_EQ(one, two);
}

TEST_F(Analyses, LinearityWritesItsResidual) {
  const Json s = run("linearity_measured_oor_white_noise.json", "lin",
                     {"linearity.revolutions=1", "linearity.settling_s=0.3"}, 2);
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["type"], "linearity");
  const double r = s["relative_residual"];
  EXPECT_TRUE(std::isfinite(r));
  EXPECT_GE(r, 0.0);
  // METHOD §7: the wear of both together is the sum of each alone "to a very good
  // approximation"; a residual of a few per cent would already contradict it.
  EXPECT_LT(r, 0.05);
  expectFigure("lin", "linearity");
}

TEST_F(Analyses, ContactPhaseWritesEveryResponse) {
  const Json s = run("contact_phase_order5.json", "cp",
                     {"contact_phase.frequency_min_Hz=40", "contact_phase.frequency_max_Hz=100",
                      "contact_phase.frequency_step_Hz=60", "contact_phase.revolutions=1",
                      "contact_phase.settling_s=0.3"},
                     2);
  ASSERT_TRUE(s.is_object());
  for (const char* ch : {"oor", "rail"})
    for (const char* w : {"left", "right"})
      for (const char* q :
           {"wear_depth", "normal_force", "creepage_longitudinal", "creepage_lateral",
            "creepage_spin", "semi_axis_a", "semi_axis_b", "c11", "c22", "c23",
            "creep_force_longitudinal", "creep_force_lateral", "contact_point_shift"}) {
        ASSERT_TRUE(s[ch][w][q].is_object()) << ch << " " << w << " " << q;
        EXPECT_EQ(s[ch][w][q]["amplitude"].size(), 2u);
      }
  // Two masses (wheelset m_w above the contact, sleeper m_s on the ballast k_b below) with
  // a displacement u imposed between them: N = u / (1/(k_b − ω² m_s) − 1/(ω² m_w)). Below
  // the P2 frequency √(k_b/(m_w + m_s))/2π ≈ 56-59 Hz (and above the 6 Hz suspension mode)
  // the wheelset's inertia rules and N is in anti-phase with the bump; above it, in phase.
  // The ballast damping turns the phase by ~10° at 100 Hz: 45° is a loose bound on both.
  for (const char* ch : {"oor", "rail"})
    for (const char* w : {"left", "right"}) {
      EXPECT_GT(std::abs(s[ch][w]["normal_force"]["phase_deg"][0].get<double>()), 135.0)
          << ch << " " << w << " at 40 Hz";
      EXPECT_LT(std::abs(s[ch][w]["normal_force"]["phase_deg"][1].get<double>()), 45.0)
          << ch << " " << w << " at 100 Hz";
    }
  // A symmetric excitation: the normal force is the same on both wheels; the spin
  // creepage of a wheel with a contact angle changes sign between the wheels (mirror
  // image), which a mean of the two would cancel.
  for (const char* ch : {"oor", "rail"}) {
    const Json& l = s[ch]["left"];
    const Json& r = s[ch]["right"];
    EXPECT_NEAR(l["normal_force"]["amplitude"][0].get<double>(),
                r["normal_force"]["amplitude"][0].get<double>(),
                1e-6 * l["normal_force"]["amplitude"][0].get<double>());
    EXPECT_NEAR(l["creepage_spin"]["amplitude"][0].get<double>(),
                r["creepage_spin"]["amplitude"][0].get<double>(),
                1e-3 * l["creepage_spin"]["amplitude"][0].get<double>() + 1e-12);
  }
  expectFigure("cp", "contact_phase_amplitude");
  expectFigure("cp", "contact_phase_phase");
}

#ifdef POLYWEAR_TEST_MPIEXEC
TEST_F(Analyses, MpiSweepOnTwoRanksEqualsOneProcess) {
  std::vector<std::string> argv = {POLYWEAR_TEST_MPIEXEC,
                                   "--allow-run-as-root",
                                   "--oversubscribe",
                                   "-np",
                                   "2",
                                   POLYWEAR_EXECUTABLE,
                                   "run",
                                   experiment("wear_frf_oor.json"),
                                   "--out",
                                   (dir / "mpi").string(),
                                   "--quiet",
                                   "--jobs",
                                   "1"};
  for (const std::string& s : kShortSweep) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  const test::CommandResult r = test::runProgram(argv);
  ASSERT_EQ(r.exit_status, 0) << r.out << r.err;
  const Json mpi = readJsonFile(dir / "mpi" / "summary.json");
  const Json one = run("wear_frf_oor.json", "single", kShortSweep, 1);
  expectFrfContract(mpi, 3);
  EXPECT_EQ(mpi, one);
  // Only rank 0 wrote a results folder.
  EXPECT_EQ(r.out.find("results:"), r.out.rfind("results:"));
}
#endif

}  // namespace
}  // namespace polywear
