// Validation of the importers and generators on real profile files of the Manchester
// contact benchmark, from the example set of the CONTACT program (Vollebregt,
// Apache-2.0; copies and provenance in models/profiles/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/geometry_config.h"
#include "geometry/profile.h"
#include "geometry/profile_io.h"
#include "geometry/wheelset_geometry.h"
#include "support/test_support.h"

namespace polywear::geometry {
namespace {

std::filesystem::path profileFile(const char* name) {
  return test::modelsDir() / "profiles" / name;
}

/** Lateral position and depth of a rail's highest point, refined on its spline. **/
std::pair<double, double> topOf(const Profile& p) {
  const auto k =
      static_cast<std::size_t>(std::min_element(p.z().begin(), p.z().end()) - p.z().begin());
  double a = p.y()[k - 1], b = p.y()[k + 1];
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (a + b);
    (p.calcPoint(m).slope > 0.0 ? b : a) = m;
  }
  return {0.5 * (a + b), p.calcZ(0.5 * (a + b))};
}

TEST(RealProfiles, SimpackWheelIsTheS1002Definition) {
  // The .prw holds S1002 points with 8 significant digits, flange back at −70 mm after
  // its header's mirror.y and inversion: every point must lie on the generator's curve
  // to the file's rounding (5e-8 relative of ≤ 28 mm, i.e. 1.4e-6 mm; 2e-5 mm allowed).
  const Profile p = readProfile(profileFile("MBench_S1002_v3.prw"), ProfileKind::Wheel);
  EXPECT_NEAR(p.yMin(), -69.612628e-3, 1e-12);
  EXPECT_NEAR(p.yMax(), 60e-3, 1e-12);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_NEAR(1e3 * p.z()[i], calcS1002Height(1e3 * p.y()[i]), 2e-5) << "S = " << 1e3 * p.y()[i];
}

TEST(RealProfiles, SimpackRailIsThe60E1LaidAtOneInForty) {
  // The file's UIC60 is "already canted". After aligning the highest points, every file
  // point lies within 0.1 mm (normal distance) of the generated 60E1 inclined 1:40 —
  // well inside what separates rail designs and the rolling tolerance of a new rail
  // (EN 13674-1: ±0.5 mm on the head width).
  const Profile file = readProfile(profileFile("MBench_UIC60_v3.prr"), ProfileKind::Rail);
  const Profile gen = make60E1Rail().calcInclined(0.025);
  const auto tf = topOf(file), tg = topOf(gen);
  EXPECT_NEAR(tg.first, 0.3 * std::sin(std::atan(0.025)), 2e-6);
  double worst = 0.0;
  for (std::size_t i = 0; i < file.size(); ++i) {
    const double y = tg.first + file.y()[i] - tf.first;
    if (y < gen.yMin() || y > gen.yMax()) continue;
    const CurvePoint c = gen.calcPoint(y);
    const double d = std::abs((c.value - tg.second) - (file.z()[i] - tf.second)) /
                     std::sqrt(1.0 + c.slope * c.slope);
    worst = std::max(worst, d);
  }
  EXPECT_LT(worst, 1e-4) << "largest normal distance " << 1e3 * worst << " mm";
  // The gauge point 14 mm below the top sits at the same distance from the top.
  WheelsetGeometrySetup a = defaultWheelsetGeometrySetup(), b = a;
  const Profile w = makeS1002Wheel();
  a.wheels = b.wheels = {w, w};
  a.rails = {file, file};
  b.rails = {gen, gen};
  a.table.lateral_shift_max_m = b.table.lateral_shift_max_m = 1e-3;
  a.table.roll_points = b.table.roll_points = 2;
  const WheelsetGeometry ga(a), gb(b);
  const double top_a = ga.getRailOffset(0) + tf.first, top_b = gb.getRailOffset(0) + tg.first;
  EXPECT_NEAR(top_a, top_b, 0.05e-3);
}

TEST(RealProfiles, MiniProfRailIsTheSimpackRailMirrored) {
  // The .ban export holds the same points with X = −y; 19 points are marked excluded
  // ('"'): 476 of the 495 remain, each on the .prr curve.
  ProfileImportOptions o;
  o.mirror = true;
  const Profile ban = readProfile(profileFile("MBench_UIC60_v3.ban"), ProfileKind::Rail, o);
  const Profile prr = readProfile(profileFile("MBench_UIC60_v3.prr"), ProfileKind::Rail);
  EXPECT_EQ(ban.size(), 476u);
  EXPECT_EQ(prr.size(), 495u);
  for (std::size_t i = 0; i < ban.size(); ++i) {
    const auto it = std::lower_bound(prr.y().begin(), prr.y().end(), ban.y()[i] - 1e-12);
    ASSERT_NE(it, prr.y().end());
    EXPECT_NEAR(*it, ban.y()[i], 1e-12);
    EXPECT_NEAR(prr.z()[static_cast<std::size_t>(it - prr.y().begin())], ban.z()[i], 1e-12);
  }
}

}  // namespace
}  // namespace polywear::geometry
