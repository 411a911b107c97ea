// Verification of the elastic (virtual-penetration) contact point of the wheelset
// geometry and of the table built with it: the rigid touching height is untouched, the
// nodes hold the exact elastic contact, the point is smooth where the rigid one jumps
// inside a conformal zone and still jumps where the contact really moves to the flange.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "geometry/geometry_config.h"
#include "geometry/profile.h"
#include "geometry/wheelset_geometry.h"

namespace polywear::geometry {
namespace {

WheelsetGeometrySetup standardSetup(TableContactPoint method) {
  // S1002 on 60E1 at 1:40, the defaults of the section.
  WheelsetGeometrySetup s = defaultWheelsetGeometrySetup();
  s.nominal_radius_m = 0.46;
  s.elastic.table_contact_point = method;
  return s;
}

/** S1002 / 60E1 1:40 with the default elastic table (122.47 kN). **/
const WheelsetGeometry& elastic() {
  static const WheelsetGeometry g(standardSetup(TableContactPoint::VirtualPenetration));
  return g;
}

const WheelsetGeometry& rigid() {
  static const WheelsetGeometry g(standardSetup(TableContactPoint::Rigid));
  return g;
}

double load() {
  return elastic().getSetup().elastic.table_normal_load_N;
}

TEST(ElasticContact, DefaultTableLoadIsTheReferenceStaticWheelLoad) {
  // METHOD §8: 105 kN preload per axle end and half the 3562 kg wheelset's weight.
  EXPECT_NEAR(load(), 105e3 + 0.5 * 3562.0 * 9.81, 1e-6);
  EXPECT_EQ(defaultWheelsetGeometrySetup().elastic.table_contact_point,
            TableContactPoint::VirtualPenetration);
}

TEST(ElasticContact, TouchingHeightStaysTheRigidOne) {
  // The dynamics computes the penetration from z_touch: both tables must agree on it
  // exactly (same nodes, same interpolation), whatever contact point they carry.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uy(-0.015, 0.015), up(-0.01, 0.01);
  for (int k = 0; k < 500; ++k) {
    const double y = uy(rng), phi = up(rng);
    WheelRailContact a, b;
    elastic().find(k % 2, y, phi, a);
    rigid().find(k % 2, y, phi, b);
    EXPECT_EQ(a.z_touch_m, b.z_touch_m) << y << " " << phi;
  }
  const ElasticContact e = elastic().calcElasticContact(0, 0.002, 0.001, load());
  EXPECT_EQ(e.contact.z_touch_m, elastic().calcContact(0, 0.002, 0.001).contact.z_touch_m);
}

TEST(ElasticContact, NodesHoldTheElasticContact) {
  const WheelsetGeometry& g = elastic();
  for (double y : {-0.0105, 0.0, 0.0007, 0.0042}) {
    const double phi = 0.004;                    // a node row (11 rows over ±10 mrad)
    const double ys = y - 0.46 * std::sin(phi);  // node positions are sheared by r0 sin φ
    WheelRailContact t;
    g.find(0, ys, phi, t);
    const ElasticContact e = g.calcElasticContact(0, ys, phi, load());
    // The table's solve started from the neighbouring node's approach: both converge to
    // |N/N_target − 1| < 1e-11, which moves the patch by far less than a nanometre.
    EXPECT_NEAR(t.y_rail_m, e.contact.y_rail_m, 1e-9) << y;
    EXPECT_NEAR(t.y_wheel_m, e.contact.y_wheel_m, 1e-9) << y;
    EXPECT_NEAR(t.rolling_radius_m, e.contact.rolling_radius_m, 1e-10) << y;
    EXPECT_NEAR(t.contact_angle_rad, e.contact.contact_angle_rad, 1e-9) << y;
    EXPECT_NEAR(t.wheel_transverse_curvature_1_per_m, e.contact.wheel_transverse_curvature_1_per_m,
                1e-6)
        << y;
    EXPECT_NEAR(t.rail_transverse_curvature_1_per_m, e.contact.rail_transverse_curvature_1_per_m,
                1e-6)
        << y;
  }
}

TEST(ElasticContact, SmoothWhereTheRigidPointJumps) {
  // Centred S1002 on 60E1 1:40 is nearly conformal: between 0 and 1 mm of shift the
  // rigid point jumps by some 10 mm across the tread. The elastic point of the loaded
  // patch moves steadily instead: no step of a 10 µm scan exceeds 0.1 mm (a jump would
  // be of the order of the patch width, ~20 mm here).
  double last_e = 0.0, last_r = 0.0, step_e = 0.0, step_r = 0.0;
  for (int k = 0; k <= 300; ++k) {
    const double y = -1e-3 + 1e-5 * k;
    WheelRailContact e, r;
    elastic().find(0, y, 0.0, e);
    rigid().find(0, y, 0.0, r);
    if (k > 0) {
      step_e = std::max(step_e, std::abs(e.y_rail_m - last_e));
      step_r = std::max(step_r, std::abs(r.y_rail_m - last_r));
    }
    last_e = e.y_rail_m;
    last_r = r.y_rail_m;
  }
  EXPECT_GT(step_r, 5e-3);
  EXPECT_LT(step_e, 1e-4);
}

TEST(ElasticContact, TableFollowsTheElasticContact) {
  // Between nodes the table interpolates linearly (0.1 mm × 2 mrad cells). The contact
  // point of a patch is only meaningful to a fraction of the patch width; measured on
  // these profiles (2000 random lookups) the table stays within 0.02 % (median), 1.4 %
  // (99th percentile) and 7 % (largest, narrow flange patches) of the exact patch
  // width. Asserted with margin: 0.1 %, 2.5 %, 10 %.
  const WheelsetGeometry& g = elastic();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uy(-0.015, 0.015), up(-0.01, 0.01);
  std::vector<double> rel;
  for (int k = 0; k < 2000; ++k) {
    const double y = uy(rng), phi = up(rng);
    const std::uint32_t side = k % 2;
    WheelRailContact t;
    g.find(side, y, phi, t);
    const ElasticContact e = g.calcElasticContact(side, y, phi, load());
    rel.push_back(std::abs(t.y_rail_m - e.contact.y_rail_m) /
                  (e.rail_patch_max_m - e.rail_patch_min_m));
  }
  std::sort(rel.begin(), rel.end());
  std::cout << "[elastic table] |error| / patch width: median " << rel[rel.size() / 2]
            << ", 99th percentile " << rel[rel.size() * 99 / 100] << ", largest " << rel.back()
            << "\n";
  EXPECT_LT(rel[rel.size() / 2], 1e-3);
  EXPECT_LT(rel[rel.size() * 99 / 100], 0.025);
  EXPECT_LT(rel.back(), 0.10);
}

TEST(ElasticContact, FlangeRootIsReachedSmoothly) {
  // Under the default load the tread patch widens towards the flange root until it
  // reaches it: the rigid point jumps from the tread to the flange root (and later up
  // the flange), the pressure centre sweeps across.
  double last_e = 0.0, last_r = 0.0, step_e = 0.0, step_r = 0.0;
  for (int k = 0; k <= 250; ++k) {
    const double y = 4.5e-3 + 1e-5 * k;
    WheelRailContact e, r;
    elastic().find(0, y, 0.0, e);
    rigid().find(0, y, 0.0, r);
    if (k > 0) {
      step_e = std::max(step_e, std::abs(e.y_rail_m - last_e));
      step_r = std::max(step_r, std::abs(r.y_rail_m - last_r));
    }
    last_e = e.y_rail_m;
    last_r = r.y_rail_m;
  }
  std::cout << "[flange root] largest step of a 10 um scan: rigid " << 1e3 * step_r
            << " mm, elastic " << 1e3 * step_e << " mm\n";
  EXPECT_GT(step_r, 5e-3);
  EXPECT_LT(step_e, 0.1 * step_r);
}

TEST(ElasticContact, RelativeCurvatureIsPositiveEverywhere) {
  // The interpenetration-weighted mean of g'' is ∫ g'² / ∫ (δ₀ − g) > 0, so the table
  // never hands a contact model a concave (Hertz-less) relative curvature, although the
  // rigid point of a conformal contact can have one near zero.
  for (double y = -0.015; y <= 0.015; y += 2.5e-4)
    for (double phi : {-0.01, -0.003, 0.0, 0.004, 0.01}) {
      WheelRailContact t;
      elastic().find(0, y, phi, t);
      EXPECT_GT(t.wheel_transverse_curvature_1_per_m + t.rail_transverse_curvature_1_per_m, 0.0)
          << y << " " << phi;
    }
}

TEST(ElasticContact, MirrorSymmetric) {
  const WheelsetGeometry& g = elastic();
  for (double y : {0.0, 0.0013, -0.004, 0.0063}) {
    const ElasticContact l = g.calcElasticContact(0, y, 0.002, load());
    const ElasticContact r = g.calcElasticContact(1, -y, -0.002, load());
    EXPECT_NEAR(l.contact.y_rail_m, -r.contact.y_rail_m, 1e-12);
    EXPECT_NEAR(l.contact.y_wheel_m, -r.contact.y_wheel_m, 1e-12);
    EXPECT_NEAR(l.contact.contact_angle_rad, r.contact.contact_angle_rad, 1e-12);
    EXPECT_NEAR(l.solution.normal_force_N, r.solution.normal_force_N, 1e-6);
    EXPECT_NEAR(l.solution.max_pressure_Pa, r.solution.max_pressure_Pa, 1e-3);
  }
}

TEST(ElasticContact, SmallLoadsApproachTheRigidPoint) {
  // As N → 0 the patch shrinks onto the rigid contact point. At 1 kN the patches here
  // are 0.15–5 mm wide; the pressure centre must lie within a tenth of the width of
  // the rigid point (its offset comes from the asymmetry of the gap across the patch).
  const WheelsetGeometry& g = elastic();
  for (double y : {-0.008, 0.0, 0.003, 0.008}) {
    const ElasticContact e = g.calcElasticContact(0, y, 0.0, 1e3);
    const double width = e.rail_patch_max_m - e.rail_patch_min_m;
    EXPECT_NEAR(e.contact.y_rail_m, e.rigid.contact.y_rail_m, 0.1 * width) << y;
    EXPECT_NEAR(e.solution.normal_force_N, 1e3, 1e-8);
  }
}

}  // namespace
}  // namespace polywear::geometry
