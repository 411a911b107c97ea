// Validation on the Manchester contact benchmark (Shackleton & Iwnicki, Vehicle System
// Dynamics 46, 2008): S1002 on UIC60 inclined 1:40, gauge 1435 mm, flange-back spacing
// 1360 mm, wheel radius 460 mm, G = 82 GPa, ν = 0.28, 10 kN vertical load per wheel,
// centred. Published for the left wheel: contact 751.9 mm from the track centre,
// N ≈ 10.0 kN, p_max ≈ 338 MPa. What is checked is what polywear's contact pipeline
// computes (`polywear contact` with profiles, and the dynamics): the contact point of the
// geometry table (elastic, virtual penetration of Kik & Piotrowski, ε = 0.55, at 10 kN;
// virtual_penetration.h), N from the vertical balance N cos γ = Fz, and p_max of the Hertz
// ellipse on the table's curvatures. The KP solution's own N and p_max are printed beside
// it. Run with the benchmark's own profile files (models/profiles/MBench_*); the
// generated profiles must give the same contact.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "geometry/geometry_config.h"
#include "polywear/mechanics/hertz.h"
#include "support/test_support.h"

namespace polywear::geometry {
namespace {

struct BenchmarkResult {
  double y_contact_m = 0.0;
  double normal_force_N = 0.0;
  double max_pressure_Pa = 0.0;     ///< Hertz on the table's curvatures (the pipeline)
  double kp_max_pressure_Pa = 0.0;  ///< the virtual-penetration solution's own
};

BenchmarkResult solveCentredLeftWheel(const Json& section, const char* label) {
  const std::unique_ptr<WheelsetGeometry> g = buildWheelsetGeometry(section);
  const double fz = 10e3;
  // Frictionless equilibrium of the vertical load: N cos γ = Fz, γ of the elastic contact.
  double normal = fz;
  ElasticContact e;
  for (int it = 0; it < 3; ++it) {
    e = g->calcElasticContact(0, 0.0, 0.0, normal);
    normal = fz / std::cos(e.contact.contact_angle_rad);
  }
  const VirtualPenetrationSolution& sol = e.solution;
  WheelRailContact table;
  g->find(0, 0.0, 0.0, table);
  BenchmarkResult r;
  r.y_contact_m = table.y_rail_m;
  const double cg = std::cos(table.contact_angle_rad);
  r.normal_force_N = fz / cg;
  Curvatures curv;
  curv.wheel_rolling_1_per_m = cg / table.rolling_radius_m;
  curv.wheel_transverse_1_per_m = table.wheel_transverse_curvature_1_per_m;
  curv.rail_transverse_1_per_m = table.rail_transverse_curvature_1_per_m;
  const double E = 2.0 * 82e9 * 1.28;
  r.max_pressure_Pa =
      mechanics::calcHertzFromForce(curv, r.normal_force_N, E, 0.28).max_pressure_Pa;
  r.kp_max_pressure_Pa = sol.max_pressure_Pa;
  std::cout << "[manchester " << label << "] rigid point " << 1e3 * e.rigid.contact.y_rail_m
            << " mm; approach " << 1e6 * sol.approach_m << " um, virtual penetration "
            << 1e6 * sol.virtual_penetration_m << " um; " << sol.patches.size() << " patch(es)\n";
  for (std::size_t k = 0; k < sol.patches.size(); ++k) {
    const VirtualPenetrationPatch& p = sol.patches[k];
    std::cout << "  patch " << k << (k == sol.main_patch ? " (main)" : "") << ": s "
              << 1e3 * p.s_min_m << " .. " << 1e3 * p.s_max_m << " mm, centre "
              << 1e3 * p.centre_s_m << " mm, N " << p.normal_force_N << " N, p_max "
              << 1e-6 * p.max_pressure_Pa << " MPa, x_l max " << 1e3 * p.max_half_length_m
              << " mm, area " << 1e6 * p.area_m2 << " mm2\n";
  }
  std::cout << "  contact at " << 1e3 * table.y_rail_m << " mm (table, 10 kN; "
            << 1e3 * e.contact.y_rail_m << " mm at N), gamma "
            << e.contact.contact_angle_rad * 180.0 / 3.14159265358979 << " deg, r "
            << e.contact.rolling_radius_m << " m, curvatures wheel "
            << e.contact.wheel_transverse_curvature_1_per_m << " rail "
            << e.contact.rail_transverse_curvature_1_per_m << " 1/m; N " << r.normal_force_N
            << " N, Hertz p_max on the table's curvatures " << 1e-6 * r.max_pressure_Pa
            << " MPa; KP solution: N " << sol.normal_force_N << " N, p_max "
            << 1e-6 * r.kp_max_pressure_Pa << " MPa\n";
  return r;
}

Json benchmarkSection(bool files) {
  Json g = {{"gauge_m", 1.435},
            {"flange_back_spacing_m", 1.36},
            {"nominal_wheel_radius_m", 0.46},
            {"rail_inclination", 0.025},
            {"contact_point",
             {{"method", "virtual_penetration"},
              {"table_normal_load_N", 10e3},
              {"youngs_modulus_Pa", 2.0 * 82e9 * 1.28},
              {"poisson_ratio", 0.28}}}};
  if (files) {
    const std::string dir = (test::modelsDir() / "profiles").string();
    g["wheel_profile"] = {{"source", "file"}, {"file", dir + "/MBench_S1002_v3.prw"}};
    // "UIC60 rail profile v3 for Manchester Contact Benchmark - already canted".
    g["rail_profile"] = {
        {"source", "file"}, {"file", dir + "/MBench_UIC60_v3.prr"}, {"inclined_in_file", true}};
  }
  return g;
}

TEST(ManchesterBenchmark, CentredLeftWheelWithTheBenchmarkFiles) {
  // Position within 0.5 mm, N within 2 %, p_max within 5 % (the criteria). The
  // published values are CONTACT's elastic, non-Hertzian solution
  // (examples/mbench_a22_left.ref_out: reference location −751.87 mm, the interpenetration-
  // weighted centre of the rigid overlap; pressure centre −751.44 mm; PMAX 338.3 MPa).
  // polywear gives 752.39 mm, N 10.004 kN and a Hertz p_max of 346 MPa (+2.4 %); the KP
  // solution's own p_max is 314.6 MPa (−6.9 %), the rigid minimum-gap point 753.2 mm.
  const BenchmarkResult r = solveCentredLeftWheel(benchmarkSection(true), "files");
  EXPECT_NEAR(r.y_contact_m, 0.7519, 0.5e-3);
  EXPECT_NEAR(r.normal_force_N, 10.0e3, 0.02 * 10.0e3);
  EXPECT_NEAR(r.max_pressure_Pa, 338e6, 0.05 * 338e6);
}

TEST(ManchesterBenchmark, FilesAndGeneratorsAgree) {
  // Both describe the same design (the profiles differ by < 0.04 mm, test_real_profiles):
  // the elastic contact must land at the same place and carry the same pressure.
  const BenchmarkResult f = solveCentredLeftWheel(benchmarkSection(true), "files");
  const BenchmarkResult g = solveCentredLeftWheel(benchmarkSection(false), "generated");
  EXPECT_NEAR(f.y_contact_m, g.y_contact_m, 0.1e-3);
  EXPECT_NEAR(f.kp_max_pressure_Pa, g.kp_max_pressure_Pa, 0.01 * g.kp_max_pressure_Pa);
  // The Hertz ellipse of this nearly conforming pair depends on the difference of two
  // curvatures (rail 3.39, wheel −2.71 1/m): the 0.7 % that the rail's crown curvature
  // differs between file and generator becomes 4 % of the relative curvature and ~1 % of
  // p_max, so here the two agree to the 5 %, not to 1 %.
  EXPECT_NEAR(f.max_pressure_Pa, g.max_pressure_Pa, 0.05 * g.max_pressure_Pa);
}

}  // namespace
}  // namespace polywear::geometry
