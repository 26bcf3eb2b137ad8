// Rolling face contact (docs/model.md "Rolling face contact"): the liner reaction of a barrel
// face acts at the profile point nearest the bore for the current twist.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh/face_contact.hpp"
#include "mesh/polygon.hpp"
#include "mesh/ring_model.hpp"
#include "test_rings.hpp"

namespace ringtwist::mesh {
namespace {

constexpr double kPi = std::numbers::pi;

double barrel_radius(const RingCase& c) {
  const double h = c.section.height_m, d = c.section.face.barrel_drop_m;
  return (0.25 * h * h + d * d) / (2 * d);
}

// The closed ring of ring_model_test.cpp (SPEC 6.2: uniform twist, exact polygon answer), with
// a barrel of the given drop, its apex at the centroid height or `apex_above_centroid_m` above,
// the tension as an outward line load (the liner then carries F_t per radian) and a deep groove.
RingCase closed_barrel_ring(double drop_m, double apex_above_centroid_m = 0.0) {
  RingCase c = test::top_ring();
  c.end_gap_m = 0.0;
  c.model.closed_ring = true;
  c.model.gap_grading = 1.0;
  c.model.sections = 91;
  c.model.installation_bending = false;
  c.groove.height_m = 1.8e-3;
  c.section.face.barrel_drop_m = drop_m;
  test::put_liner_contact_at_centroid_height(c);
  c.section.face.barrel_apex_height_m += apex_above_centroid_m;
  c.model.rolling_contact = true;
  return c;
}

// Twist stiffness of the closed N-gon per radian of ring [N m / rad]: E I_rr / (R f_N),
// f_N = (pi/N) / sin(pi/N) (SPEC 6.2).
double ring_twist_stiffness(const RingModel& m) {
  const int N = 2 * (m.ring_case().model.sections - 1);
  const double fN = (kPi / N) / std::sin(kPi / N);
  return m.ring_case().material.youngs_modulus_Pa * m.properties().moments.I_rr_m4 /
         (m.centroid_radius_m() * fN);
}

// The profile point nearest the bore, against the polygon itself: of the barrel's 1,000-segment
// polygon, the vertex that lies farthest out once the section is turned by phi is within one
// segment (h / 1000) of face_contact_point, over twists that stay on the arc and beyond it.
TEST(RollingContact, ContactPointIsThePolygonsVertexNearestTheBore) {
  RingCase c = test::top_ring();
  c.section.face.barrel_segments = 1000;
  const CrossSection s = make_cross_section(c.section);
  const FaceContactProfile f = face_contact_profile(c.section, s);
  EXPECT_NEAR(f.radius_m, barrel_radius(c), 1e-12);
  for (double phi : {-0.03, -0.01, -1e-3, 0.0, 2e-4, 3e-3, 0.015, 0.03}) {
    Point2 best = s.polygon.front();
    for (const Point2& q : s.polygon)
      if (q.x() * std::cos(phi) - q.y() * std::sin(phi) >
          best.x() * std::cos(phi) - best.y() * std::sin(phi))
        best = q;
    const Point2 p = face_contact_point(f, phi);
    EXPECT_NEAR(p.y(), best.y(), c.section.height_m / 1000) << phi;
    EXPECT_NEAR(p.x(), best.x(), c.section.height_m / 1000 * 0.03) << phi;  // dz x |phi|
  }
}

// A closed ring under a uniform twisting moment, its liner contact at the centroid height:
// the liner force N = F_t per radian at the rolled point, rho phi below the apex, resists the
// twist with N rho phi, so (M / 2 pi) = (K + F_t rho) phi, K the ring's own stiffness
// (SPEC 6.2). The FE carries the same equations (the rolling stiffness is N_0 rho with the
// tension's N_0 = F_t per radian, the lever's N is the FE's), so it agrees to round-off;
// the contact points it reports are z_a - rho sin(phi).
TEST(RollingContact, ClosedRingUnderAMomentGivesTheAnalyticShift) {
  const RingCase c = closed_barrel_ring(8e-6);
  RingModel m(c);
  ASSERT_TRUE(m.rolling());
  const double M = 0.02, rho = barrel_radius(c), K = ring_twist_stiffness(m);
  const RingPosition p = m.solve(0.0, M);
  const double exact = M / (2 * kPi) / (K + c.tangential_force_N * rho);
  const double fixed = M / (2 * kPi) / K;
  EXPECT_LT(exact, 0.9 * fixed);  // the rolling matters: 12 % here
  EXPECT_EQ(p.rolling_iterations, 1);
  for (const SectionPosition& s : p.sections) {
    EXPECT_NEAR(s.twist_rad, exact, 1e-6 * exact);
    EXPECT_NEAR(s.liner_contact_z_m, m.face_contact().apex.y() - rho * std::sin(s.twist_rad),
                1e-12);
  }
}

// Twisted past the arc's end the contact stays at the face edge (a corner): the liner's
// moment stops at F_t (z_a - 0) per radian and (M / 2 pi) = K phi + F_t z_a. A 2 um barrel
// (rho = 141 mm) reaches its edge at 5.3 mrad; the outer loop converges to that.
TEST(RollingContact, PastTheFaceEdgeTheOuterLoopConvergesToTheEdgeContact) {
  const RingCase c = closed_barrel_ring(2e-6);
  RingModel m(c);
  const double K = ring_twist_stiffness(m), za = m.face_contact().apex.y();
  const double Ft = c.tangential_force_N;
  for (double sign : {1.0, -1.0}) {
    const double phi = 0.01 * sign;  // target twist, past the edge at 5.3 mrad
    const double edge = sign > 0 ? za : za - c.section.height_m;  // z_a - z_end
    const double M = 2 * kPi * (K * phi + Ft * edge);
    const RingPosition p = m.solve(0.0, M);
    EXPECT_GT(p.rolling_iterations, 2);
    for (const SectionPosition& s : p.sections) {
      EXPECT_NEAR(s.twist_rad, phi, 1e-6 * std::abs(phi));
      EXPECT_NEAR(s.liner_contact_z_m, sign > 0 ? 0.0 : c.section.height_m, 1e-12);
    }
  }
}

// The barrel apex above the centroid: the tension's liner force twists the ring with
// F_t dz per radian, resisted by the ring (K), by the rolling (F_t rho) and by the hoop
// stiffness: the contact held at the bore, a twist phi about the centroid pushes the centroid
// line out by dz phi, at EA / (R f_N) per radian (SPEC 6.2's expansion), a moment
// EA dz^2 / (R f_N) phi. So phi = F_t dz / (K + EA dz^2 / (R f_N) + F_t rho). The FE's liner
// force is F_t per radian within the hoop share of the radial load (EA/R^2 over the penalty,
// 4e-4).
TEST(RollingContact, OffCentreApexStaticTwistAsTheClosedForm) {
  const double dz_nominal = 0.15e-3;
  for (bool rolling : {false, true}) {
    RingCase c = closed_barrel_ring(8e-6, dz_nominal);
    c.model.rolling_contact = rolling;
    RingModel m(c);
    const double dz = m.face_contact().apex.y() - m.properties().moments.centroid.y();
    const double Ft = c.tangential_force_N, K = ring_twist_stiffness(m);
    const int N = 2 * (c.model.sections - 1);
    const double fN = (kPi / N) / std::sin(kPi / N);
    const double hoop = c.material.youngs_modulus_Pa * m.properties().moments.area_m2 * dz * dz /
                        (m.centroid_radius_m() * fN);
    const double exact = Ft * dz / (K + hoop + (rolling ? Ft * barrel_radius(c) : 0.0));
    EXPECT_GT(exact, 0.0);
    for (const SectionPosition& s : m.inserted().sections)
      EXPECT_NEAR(s.twist_rad, exact, 1e-3 * exact) << rolling;
  }
}

// A taper face touches with its lower edge (a corner) and a flat face at mid-height by
// convention: neither rolls, and the option changes no bit.
TEST(RollingContact, FlatAndTaperFacesAreUnchanged) {
  RingCase flat = test::second_ring();
  flat.section.face = FaceProfile{};
  for (RingCase c : {test::second_ring(), flat}) {
    c.model.rolling_contact = true;
    RingCase off = c;
    off.model.rolling_contact = false;
    RingModel a(c), b(off);
    EXPECT_FALSE(a.rolling());
    for (auto [F, M] : {std::pair{0.0, 0.0}, std::pair{-20.0, 0.1}, std::pair{50.0, -0.3}}) {
      const RingPosition pa = a.solve(F, M), pb = b.solve(F, M);
      for (std::size_t i = 0; i < pa.sections.size(); ++i) {
        EXPECT_EQ(pa.sections[i].twist_rad, pb.sections[i].twist_rad);
        EXPECT_EQ(pa.sections[i].liner_contact_z_m, pb.sections[i].liner_contact_z_m);
      }
      EXPECT_EQ(pa.area_above_m2, pb.area_above_m2);
      EXPECT_EQ(pa.area_below_m2, pb.area_below_m2);
    }
  }
}

// A wide, stiff barrel ring in a groove with tilted flanks, wedged by a large moment: one
// section's liner force sits at zero, and its liner contact opened with the rolling spring and
// closed without it on every outer step (500 steps, then an error). Held open after two
// switches, the loop settles, and the areas continue smoothly between neighbouring moments
// (the section's rolling moment, its liner force times the shift, is zero there either way).
TEST(RollingContact, ALinerContactAtItsThresholdDoesNotCycle) {
  RingCase c = test::top_ring();
  c.section.radial_width_m = 4.616e-3;
  c.section.height_m = 1.892e-3;
  c.section.face.barrel_apex_height_m = 0.75e-3;  // 0.196 mm below mid-height
  c.end_gap_m = 0.0;
  c.material.youngs_modulus_Pa = 1e11;
  c.tangential_force_N = 28.26;
  c.bore_diameter_m = 93.26e-3;
  c.groove.height_m = 1.942e-3;
  c.groove.root_diameter_m = 83.433e-3;
  c.groove.upper_flank_tilt_rad = 0.18 * kPi / 180;
  c.groove.lower_flank_tilt_rad = -0.03 * kPi / 180;
  c.model.sections = 91;
  c.model.gap_grading = 1.0;
  c.model.rolling_contact = true;
  RingModel m(c);
  ASSERT_TRUE(m.rolling());
  const RingPosition lo = m.solve(0.0, 1.98), mid = m.solve(0.0, 2.0), hi = m.solve(0.0, 2.02);
  EXPECT_LE(mid.rolling_iterations, 10);
  EXPECT_NEAR(mid.area_above_m2, 0.5 * (lo.area_above_m2 + hi.area_above_m2),
              0.02 * std::abs(hi.area_above_m2 - lo.area_above_m2));
  EXPECT_NEAR(mid.area_below_m2, 0.5 * (lo.area_below_m2 + hi.area_below_m2),
              0.02 * std::abs(hi.area_below_m2 - lo.area_below_m2));
}

// The shipped barrel top ring, open, graded: every load case of its grid solves with the
// rolling contact (no section reaches its face edge at 21 mrad, so one solve each) and a
// chamfered barrel ring's seated static twist is smaller with it (rolling resists twist).
TEST(RollingContact, ShippedBarrelRingAndAChamferedBarrelRing) {
  RingCase top = test::top_ring();
  top.model.rolling_contact = true;  // opt-in (the default is the contact fixed at the apex)
  RingModel m(top);
  ASSERT_TRUE(m.rolling());
  for (double F : top.axial_force_grid_N)
    for (double M : top.twisting_moment_grid_Nm) {
      const RingPosition p = m.solve(F, M);
      EXPECT_EQ(p.rolling_iterations, 1) << F << " " << M;
    }
  RingCase c = test::top_ring();
  c.section.radial_width_m = 4e-3;
  c.section.height_m = 2e-3;
  c.groove.height_m = 2.05e-3;
  c.groove.root_diameter_m = 81e-3;
  c.section.inner = {InnerFeatureKind::Bevel, Side::Top, 0.6e-3, 0.6e-3};
  c.section.face.barrel_drop_m = 10e-6;
  c.model.rolling_contact = true;
  RingCase off = c;
  off.model.rolling_contact = false;
  RingModel a(c), b(off);
  const double on_twist = a.mean_twist_rad(a.seat()), off_twist = b.mean_twist_rad(b.seat());
  RecordProperty("seated_twist_rolling_rad", std::to_string(on_twist));
  RecordProperty("seated_twist_fixed_rad", std::to_string(off_twist));
  std::printf("chamfered 4 x 2 barrel: seated %.6g (rolling) %.6g (fixed); free %.6g %.6g\n",
              on_twist, off_twist, a.mean_twist_rad(a.inserted()), b.mean_twist_rad(b.inserted()));
  EXPECT_GT(on_twist, 0.0);
  EXPECT_LT(on_twist, off_twist);
}

}  // namespace
}  // namespace ringtwist::mesh
