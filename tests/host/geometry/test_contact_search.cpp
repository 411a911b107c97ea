// Verification of the contact search and its table: closed forms (cone on a circular
// crown), invariants (mirror symmetry, envelope derivatives, tangency) and the table
// against the exact search, including across the tread-to-flange jump.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/geometry_config.h"
#include "geometry/profile.h"
#include "geometry/wheelset_geometry.h"

namespace polywear::geometry {
namespace {

WheelsetGeometrySetup standardSetup(std::uint32_t roll_points = 11) {
  // S1002 on 60E1 at 1:40, the defaults of the section.
  WheelsetGeometrySetup s = defaultWheelsetGeometrySetup();
  s.nominal_radius_m = 0.46;
  s.table.roll_points = roll_points;
  // These tests check the table against the rigid search (test_elastic_contact the
  // elastic one).
  s.elastic.table_contact_point = TableContactPoint::Rigid;
  return s;
}

const WheelsetGeometry& standard() {
  static const WheelsetGeometry g(standardSetup());
  return g;
}

// --- closed form: a cone on an upright circular crown ----------------------------------

/** A conical wheel (radius falling by k per metre outwards) and an upright rail whose
head is one circle of radius R. Tangency puts the contact where the crown slope equals
the rotated cone slope tan(atan k + φ): on the circle that is η_top − R sin(atan k + φ);
z_touch grows by k per metre of lateral shift; γ = atan k. **/
struct ConeOnCircle {
  double k = 0.05, R = 0.3;
  WheelsetGeometrySetup setup = defaultWheelsetGeometrySetup();
  ConeOnCircle() {
    std::vector<double> wy, wz, ry, rz;
    for (int i = -700; i <= 600; ++i) {
      wy.push_back(1e-4 * i);
      wz.push_back(-k * wy.back());
    }
    for (int i = -1000; i <= 1000; ++i) {
      ry.push_back(1e-4 * i);
      rz.push_back(R - std::sqrt(R * R - ry.back() * ry.back()));
    }
    const Profile w(ProfileKind::Wheel, "cone", wy, wz), r(ProfileKind::Rail, "circle", ry, rz);
    setup.wheels = {w, w};
    setup.rails = {r, r};
    setup.nominal_radius_m = 0.5;
    setup.table.lateral_shift_max_m = 0.002;
    setup.table.roll_points = 3;
    setup.elastic.table_contact_point = TableContactPoint::Rigid;
  }
};

TEST(ContactSearch, ConeOnCircleMatchesTheClosedForm) {
  const ConeOnCircle c;
  const WheelsetGeometry g(c.setup);
  // The gauge point of a circle: depth 14 mm at |y| = √(2R·d − d²).
  const double yg = std::sqrt(2.0 * c.R * 0.014 - 0.014 * 0.014);
  const double eta_top = 0.5 * 1.435 + yg;
  EXPECT_NEAR(g.getRailOffset(0), eta_top, 1e-9);
  for (double y : {-0.004, 0.0, 0.0025}) {
    for (double phi : {0.0, 0.004, -0.007}) {
      for (std::uint32_t side = 0; side < 2; ++side) {
        const double sg = side == 0 ? 1.0 : -1.0;
        const ContactPoint p = g.calcContact(side, y, phi);
        const double eta = eta_top - c.R * std::sin(std::atan(c.k) + sg * phi);
        EXPECT_NEAR(p.contact.y_rail_m, sg * eta, 1e-9)
            << "side " << side << " y " << y << " phi " << phi;
        EXPECT_NEAR(p.contact.contact_angle_rad, std::atan(c.k), 1e-12);
        EXPECT_NEAR(p.contact.rail_transverse_curvature_1_per_m, 1.0 / c.R, 1e-4 / c.R);
        EXPECT_NEAR(p.contact.wheel_transverse_curvature_1_per_m, 0.0, 1e-9);
        if (phi == 0.0) {
          EXPECT_NEAR(p.contact.z_touch_m, sg * c.k * y, 1e-12);
          EXPECT_NEAR(p.dz_touch_dy, sg * c.k, 1e-9);
        }
      }
    }
  }
}

// --- invariants ------------------------------------------------------------------------

TEST(ContactSearch, SymmetricWheelsetGivesMirroredContacts) {
  const WheelsetGeometry& g = standard();
  for (double y : {0.0, 0.0004, -0.002, 0.0061, 0.0067, -0.0089}) {
    for (double phi : {0.0, 0.0013, -0.004}) {
      const ContactPoint l = g.calcContact(0, y, phi), r = g.calcContact(1, -y, -phi);
      EXPECT_NEAR(l.contact.z_touch_m, r.contact.z_touch_m, 1e-13);
      EXPECT_NEAR(l.contact.y_wheel_m, -r.contact.y_wheel_m, 1e-12);
      EXPECT_NEAR(l.contact.y_rail_m, -r.contact.y_rail_m, 1e-12);
      EXPECT_NEAR(l.contact.rolling_radius_m, r.contact.rolling_radius_m, 1e-13);
      EXPECT_NEAR(l.contact.contact_angle_rad, r.contact.contact_angle_rad, 1e-12);
      EXPECT_NEAR(l.contact.wheel_transverse_curvature_1_per_m,
                  r.contact.wheel_transverse_curvature_1_per_m, 1e-9);
      EXPECT_EQ(l.contact.two_point, r.contact.two_point);
      WheelRailContact tl, tr;
      g.find(0, y, phi, tl);
      g.find(1, -y, -phi, tr);
      EXPECT_NEAR(tl.z_touch_m, tr.z_touch_m, 1e-13);
      EXPECT_NEAR(tl.y_wheel_m, -tr.y_wheel_m, 1e-12);
    }
  }
}

TEST(ContactSearch, CentredSymmetricWheelsetHasNoRollingRadiusDifference) {
  const WheelsetGeometry& g = standard();
  const KinematicState c = g.calcKinematicState(0.0);
  EXPECT_NEAR(c.roll_rad, 0.0, 1e-15);
  EXPECT_NEAR(c.contacts[0].contact.rolling_radius_m - c.contacts[1].contact.rolling_radius_m, 0.0,
              1e-15);
  EXPECT_NEAR(c.contacts[0].contact.z_touch_m, 0.0, 1e-15);
  // Δr is odd in the shift, the roll too.
  for (double y : {0.001, 0.0035, 0.0072}) {
    const KinematicState p = g.calcKinematicState(y), m = g.calcKinematicState(-y);
    const double drp =
        p.contacts[0].contact.rolling_radius_m - p.contacts[1].contact.rolling_radius_m;
    const double drm =
        m.contacts[0].contact.rolling_radius_m - m.contacts[1].contact.rolling_radius_m;
    EXPECT_NEAR(drp, -drm, 1e-12);
    EXPECT_GT(drp, 0.0);  // shifted left, the left wheel rolls on the larger radius
    EXPECT_NEAR(p.roll_rad, -m.roll_rad, 1e-12);
    EXPECT_NEAR(p.contacts[0].contact.z_touch_m, p.contacts[1].contact.z_touch_m, 1e-12);
  }
  // r = r0 + F(S) at the contact's place on the profile.
  EXPECT_NEAR(g.centredRollingRadius(),
              0.46 + 1e-3 * calcS1002Height(1e3 * c.contacts[0].y_wheel_profile_m), 1e-12);
  EXPECT_NEAR(g.contactSpacing(), 2.0 * c.contacts[0].contact.y_rail_m, 1e-12);
}

TEST(ContactSearch, DerivativesAreTheEnvelopeOfTheGap) {
  // ∂z_touch/∂y = rail slope and ∂z_touch/∂φ = ∂q/∂φ at the contact: compared with
  // central differences (step 1e-7 m, 1e-7 rad; truncation ~ z''' h² ≪ 1e-6).
  const WheelsetGeometry& g = standard();
  for (double y : {-0.003, 0.0021, 0.0055, 0.0091}) {
    for (double phi : {0.0, 0.002}) {
      const ContactPoint c = g.calcContact(0, y, phi);
      if (c.contact.second_gap_m < 1e-5) continue;  // near a kink the derivative is one-sided
      const double h = 1e-7;
      const double zy = (g.calcContact(0, y + h, phi).contact.z_touch_m -
                         g.calcContact(0, y - h, phi).contact.z_touch_m) /
                        (2 * h);
      const double zp = (g.calcContact(0, y, phi + h).contact.z_touch_m -
                         g.calcContact(0, y, phi - h).contact.z_touch_m) /
                        (2 * h);
      EXPECT_NEAR(c.dz_touch_dy, zy, 1e-5 * std::max(1.0, std::abs(zy))) << y << " " << phi;
      EXPECT_NEAR(c.dz_touch_droll, zp, 1e-5) << y << " " << phi;
    }
  }
}

TEST(ContactSearch, WheelAndRailAreTangentAtTheContact) {
  // At the minimum gap the rotated wheel slope equals the rail slope:
  // γ (from the wheel) + φ = atan(rail slope in T) for the left wheel.
  const WheelsetGeometry& g = standard();
  const Profile& rail = g.getRailProfile(0);
  for (double y : {-0.006, 0.0, 0.003, 0.008}) {
    for (double phi : {0.0, -0.003}) {
      const ContactPoint c = g.calcContact(0, y, phi);
      const double rail_slope = -rail.calcPoint(c.y_rail_profile_m).slope;  // height rises outwards
      EXPECT_NEAR(std::tan(c.contact.contact_angle_rad + phi), rail_slope, 1e-9) << y << " " << phi;
    }
  }
}

// --- the table -------------------------------------------------------------------------

TEST(ContactTable, AgreesWithTheExactSearch) {
  // The force element turns z_touch into a penetration of some 15–60 µm at 10 kN: the
  // table is good when 99 % of lookups are within 1 µm and none beyond 10 µm (those
  // are in the sweep through the flange root, where z_touch has a near-kink).
  const WheelsetGeometry& g = standard();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uy(-0.015, 0.015), up(-0.01, 0.01);
  std::vector<double> err;
  for (int k = 0; k < 4000; ++k) {
    const double y = uy(rng), phi = up(rng);
    const std::uint32_t side = k % 2;
    WheelRailContact t;
    g.find(side, y, phi, t);
    err.push_back(std::abs(t.z_touch_m - g.calcContact(side, y, phi).contact.z_touch_m));
  }
  std::sort(err.begin(), err.end());
  EXPECT_LT(err[err.size() / 2], 1e-9);
  EXPECT_LT(err[err.size() * 99 / 100], 1e-6);
  EXPECT_LT(err.back(), 1e-5);
}

TEST(ContactTable, NodesReproduceTheSearch) {
  const WheelsetGeometry& g = standard();
  for (double y : {-0.0105, 0.0, 0.0042}) {
    const double phi = 0.004;  // a node row (11 rows over ±10 mrad)
    // Node positions are sheared by r0 sin φ.
    const double ys = y - 0.46 * std::sin(phi);
    WheelRailContact t;
    g.find(0, ys, phi, t);
    const ContactPoint c = g.calcContact(0, ys, phi);
    EXPECT_NEAR(t.z_touch_m, c.contact.z_touch_m, 1e-12);
    EXPECT_NEAR(t.y_wheel_m, c.contact.y_wheel_m, 1e-12);
    EXPECT_NEAR(t.contact_angle_rad, c.contact.contact_angle_rad, 1e-12);
  }
}

TEST(ContactTable, JumpToTheFlangeIsNotSmeared) {
  // Across the tread-to-flange jump the table's contact point must be the exact one
  // (within half a millimetre, the contact's own motion over a table step) except where
  // both branches touch within 10 µm, the table's own error bound (above): there either
  // branch is right. A blended point in between would fail both.
  const WheelsetGeometry& g = standard();
  int jumps = 0;
  for (double phi : {0.0, 0.0013}) {
    double last = 0.0;
    for (double y = 0.0; y <= 0.0105; y += 1.3e-5) {
      const ContactPoint c = g.calcContact(0, y, phi);
      WheelRailContact t;
      g.find(0, y, phi, t);
      if (y > 0.0 && std::abs(c.contact.y_wheel_m - last) > 2e-3) ++jumps;
      last = c.contact.y_wheel_m;
      if (c.contact.second_gap_m < 1e-5) continue;
      EXPECT_NEAR(t.y_wheel_m, c.contact.y_wheel_m, 5e-4) << "y = " << y << " phi = " << phi;
      EXPECT_NEAR(t.z_touch_m, c.contact.z_touch_m, 1e-5) << "y = " << y << " phi = " << phi;
    }
  }
  EXPECT_GE(jumps, 2);  // the scan does cross jumps
}

TEST(ContactTable, TwoPointContactIsReportedAtTheJump) {
  // The left wheel's contact jumps from the tread (y_W ≈ 733 mm) to the flange root
  // (≈ 721 mm) near y = 5.2 mm at φ = 0: found by bisection on the contact position, on
  // both sides of it the other branch is within the tolerance.
  const WheelsetGeometry& g = standard();
  double a = 0.0045, b = 0.0055;
  ASSERT_GT(g.calcContact(0, a, 0.0).contact.y_wheel_m - g.calcContact(0, b, 0.0).contact.y_wheel_m,
            5e-3);
  for (int it = 0; it < 40; ++it) {
    const double m = 0.5 * (a + b);
    const double d =
        g.calcContact(0, a, 0.0).contact.y_wheel_m - g.calcContact(0, m, 0.0).contact.y_wheel_m;
    (d > 5e-3 ? b : a) = m;
  }
  for (double y : {a - 1e-6, b + 1e-6}) {
    const ContactPoint c = g.calcContact(0, y, 0.0);
    EXPECT_TRUE(c.contact.two_point) << y;
    EXPECT_LT(c.contact.second_gap_m, 1e-6) << y;
    WheelRailContact t;
    g.find(0, y, 0.0, t);
    EXPECT_TRUE(t.two_point) << y;
  }
  // Far from it (tread contact at 3 mm) there is none.
  EXPECT_FALSE(g.calcContact(0, 0.003, 0.0).contact.two_point);
}

TEST(ContactTable, ContinuesOutsideItsRange) {
  // The sheared table covers |ỹ| ≤ 15 mm + r0 sin(10 mrad) (in steps of 0.1 mm):
  // beyond it z_touch continues with the edge slope, the rest stays at the edge value.
  const WheelsetGeometry& g = standard();
  const double edge = 1e-4 * std::ceil((0.015 + 0.46 * std::sin(0.01)) / 1e-4 - 1e-9);
  WheelRailContact a, b;
  g.find(1, -edge - 2e-4, 0.0, a);
  g.find(1, -edge - 5e-4, 0.0, b);
  const ContactPoint c = g.calcContact(1, -edge, 0.0);
  EXPECT_NEAR(a.z_touch_m - b.z_touch_m, 3e-4 * c.dz_touch_dy, 1e-12);
  EXPECT_NEAR(a.z_touch_m, c.contact.z_touch_m - 2e-4 * c.dz_touch_dy, 1e-12);
  EXPECT_EQ(a.y_wheel_m, b.y_wheel_m);
  EXPECT_NEAR(a.y_wheel_m, c.contact.y_wheel_m, 1e-12);
}

TEST(ContactTable, ReferenceIsTheCentredAxleHeight) {
  const WheelsetGeometry& g = standard();
  WheelRailContact c;
  g.find(0, 0.0, 0.0, c);
  EXPECT_NEAR(c.z_touch_m, 0.0, 1e-15);
  // Axle height above the rail top when touching: radius at the contact minus the
  // depth of the contact point below the top.
  const ContactPoint p = g.calcContact(0, 0.0, 0.0);
  const double depth = g.getRailProfile(0).calcZ(p.y_rail_profile_m) - g.getRailTopDepth(0);
  EXPECT_NEAR(g.getReferenceAxleHeight(), p.contact.rolling_radius_m - depth, 1e-12);
}

}  // namespace
}  // namespace polywear::geometry
