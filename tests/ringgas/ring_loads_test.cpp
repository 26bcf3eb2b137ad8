// Face pressure loads, friction, squeeze, collapse (Eq. 10-22) and area interpolation (Eq. 45).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh/cross_section.hpp"
#include "mesh/polygon.hpp"
#include "ringgas/area_interpolation.hpp"
#include "ringgas/ring_dynamics.hpp"
#include "ringgas/ring_face_loads.hpp"

namespace ringtwist::ringgas {
namespace {

constexpr double kPi = std::numbers::pi;

// A rectangle ring section 3.7 x 1.5 mm at inner radius 41.4 mm, contact at mid-height.
RingSectionGeometry rectangle_ring(double arc = 2 * kPi) {
  mesh::SectionShape s;
  s.radial_width_m = 3.7e-3;
  s.height_m = 1.5e-3;
  const mesh::CrossSection cs = mesh::make_cross_section(s);
  RingSectionGeometry g;
  const double Ri = 41.4e-3;
  for (const auto& q : cs.polygon) g.polygon.emplace_back(Ri + q.x(), q.y());
  g.inner_bottom = 0;
  g.outer_bottom = 1;
  g.outer_top = 2;
  g.inner_top = 3;
  g.liner_contact = mesh::Point2(Ri + 3.7e-3, 0.75e-3);
  g.centroid = mesh::Point2(Ri + 1.85e-3, 0.75e-3);
  g.arc_rad = arc;
  return g;
}

const double kAnnulus = kPi * ((41.4e-3 + 3.7e-3) * (41.4e-3 + 3.7e-3) - 41.4e-3 * 41.4e-3);

TEST(FaceLoads, UniformPressureGivesNoAxialForceNorMoment) {
  const FaceLoads L = face_pressure_loads(rectangle_ring(), {3e5, 3e5, 3e5});
  EXPECT_NEAR(L.axial_force_N, 0.0, 1e-9);
  EXPECT_NEAR(L.twisting_moment_Nm, 0.0, 1e-12);
  // Net radial force on an axisymmetric ring: -p x (section area) x arc.
  EXPECT_NEAR(L.radial_force_N, -3e5 * 3.7e-3 * 1.5e-3 * 2 * kPi, 1e-9);
  EXPECT_NEAR(L.top_area_m2, kAnnulus, 1e-12);
  EXPECT_NEAR(L.bottom_area_m2, kAnnulus, 1e-12);
}

TEST(FaceLoads, LinearFlankPressuresAndTheirMoments) {
  // Only the land above pressurised: top face carries p linearly from the outer edge (p) to the
  // inner edge (0), the outer face above the contact line carries p.
  const double p = 1e5;
  const FaceLoads L = face_pressure_loads(rectangle_ring(), {p, 0.0, 0.0});
  const double Ri = 41.4e-3, Ro = Ri + 3.7e-3;
  // Axial: -integral p (r - Ri)/(Ro - Ri) 2 pi r dr.
  const double Fz =
      -2 * kPi * p / (Ro - Ri) * ((Ro * Ro * Ro - Ri * Ri * Ri) / 3 - Ri * (Ro * Ro - Ri * Ri) / 2);
  EXPECT_NEAR(L.axial_force_N, Fz, 1e-9 * std::abs(Fz));
  // Both the top-face load (outer edge pushed down) and the inward push on the outer face
  // above the centroid... the latter lifts the outer edge; the moment is their sum, computed
  // about the centroid per unit length times 2 pi r.
  const double rc = Ri + 1.85e-3;
  auto top = [&](double r) { return -p * (r - Ri) / (Ro - Ri) * (r - rc) * r; };
  double Mtop = 0;  // Simpson on the (cubic) integrand: exact
  Mtop = (Ro - Ri) / 6 * (top(Ri) + 4 * top(0.5 * (Ri + Ro)) + top(Ro)) * 2 * kPi;
  const double Mouter =
      p * 0.5 * 0.75e-3 * 0.75e-3 * Ro * 2 * kPi;  // f_r = -p, lever z - zc over [0.75, 1.5] mm
  EXPECT_NEAR(L.twisting_moment_Nm, Mtop + Mouter, 1e-9 * std::abs(Mtop));
}

TEST(FaceLoads, PrecomputedResponseEqualsDirectEvaluation) {
  const RingSectionGeometry g = rectangle_ring(6.1);
  const FaceLoadResponse R(g);
  const FacePressures p{7e5, 1.3e5, 4.4e5};
  const FaceLoads a = R(p), b = face_pressure_loads(g, p);
  EXPECT_NEAR(a.axial_force_N, b.axial_force_N, 1e-9 * std::abs(b.axial_force_N));
  EXPECT_NEAR(a.twisting_moment_Nm, b.twisting_moment_Nm, 1e-9 * std::abs(b.twisting_moment_Nm));
  EXPECT_NEAR(a.radial_force_N, b.radial_force_N, 1e-9 * std::abs(b.radial_force_N));
}

TEST(RingDynamics, FrictionOpposesSlidingAndFollowsTheEmpiricalLaw) {
  const double D = 0.0902, h = 1.5e-3, mu = 0.01, p = 2e5, v = 5.0;
  const double f = liner_friction_N(D, h, mu, p, v);
  EXPECT_LT(f, 0.0);
  // In the seed's US units: f = 4.8 sqrt(mu[reyn] V[in/s] / p[psi]), F = p pi D h f.
  const double mu_reyn = mu / 6894.757, V_ips = v / 0.0254, p_psi = p / 6894.757;
  const double F_us = p * kPi * D * h * 4.8 * std::sqrt(mu_reyn * V_ips / p_psi);
  EXPECT_NEAR(-f, F_us * std::tanh(v / kFrictionVelocity_m_s), 1e-9 * F_us);
  EXPECT_GT(liner_friction_N(D, h, mu, p, -v), 0.0);
  EXPECT_EQ(liner_friction_N(D, h, mu, -1e5, v), 0.0);
}

TEST(RingDynamics, SqueezeFilmResistsMotionAndGrowsAsTheFilmThins) {
  const double A = 1e-3, b = 3.7e-3, mu = 0.01;
  const double far = squeeze_force_N(0.1, mu, -0.2, A, b, 15e-6, 15e-6, 1e-6);
  const double near = squeeze_force_N(0.1, mu, -0.2, A, b, 1e-6, 29e-6, 1e-6);
  EXPECT_GT(far, 0.0);  // moving down: pushed up
  EXPECT_GT(near, far);
  EXPECT_NEAR(far, 0.1 * mu * 0.2 * A * b * b * 2 / std::pow(16e-6, 3), 1e-9 * far);
}

CollapseInput collapse_case() {
  CollapseInput c;
  c.p_above_Pa = 30e5;
  c.p_below_Pa = 20e5;
  c.p_behind_Pa = 5e5;
  c.tension_pressure_Pa = 2e5;
  c.top_area_m2 = 1e-3;
  c.bottom_area_m2 = 1e-3;
  c.inertia_force_N = 2000.0;
  c.radius_m = 43.5e-3;
  c.youngs_modulus_Pa = 1.6e11;
  c.I_in_plane_m4 = 6.3e-12;
  c.ring_height_m = 1.5e-3;
  c.end_gap_m = 0.2e-3;
  return c;
}

TEST(RingCollapse, HappensExactlyWhenEquations17And18BothHold) {
  CollapseInput c = collapse_case();
  // Eq. 17: (30 + 20)/2 = 25 bar > 2 + 5; Eq. 18: 1e-3 x 20e5 + 2000 = 4000 > 3000.
  EXPECT_TRUE(ring_collapses(c));
  CollapseInput only17 = c;
  only17.inertia_force_N = 900.0;  // 2900 < 3000
  EXPECT_FALSE(ring_collapses(only17));
  EXPECT_EQ(collapse_area_m2(only17), 0.0);
  CollapseInput only18 = c;
  only18.p_behind_Pa = 24e5;  // 25 < 26
  EXPECT_FALSE(ring_collapses(only18));
  // Boundaries: equality is not collapse (strict inequalities of the seed).
  CollapseInput edge = c;
  edge.inertia_force_N = 1000.0;  // 3000 = 3000
  EXPECT_FALSE(ring_collapses(edge));
}

TEST(RingCollapse, AreaIsEquation21CappedByEquation22) {
  CollapseInput c = collapse_case();
  c.p_above_Pa = 10.04e5;
  c.p_below_Pa = 4e5;  // p_net = 7.02 - 7 = 0.02 bar
  c.inertia_force_N = 2000.0;
  const double q = 0.02e5 * c.ring_height_m;
  const double eq21 =
      3 * kPi * q * std::pow(c.radius_m, 5) / (c.youngs_modulus_Pa * c.I_in_plane_m4);
  ASSERT_LT(eq21, c.radius_m * c.end_gap_m);
  EXPECT_NEAR(collapse_area_m2(c), eq21, 1e-9 * eq21);
  EXPECT_NEAR(collapse_area_m2(collapse_case()), collapse_case().radius_m * 0.2e-3,
              1e-15);  // capped
}

TEST(AreaInterpolation, BilinearFunctionsAreReproducedAndClampingIsFlagged) {
  mesh::AreaMatrices m;
  m.axial_force_N = {-100, -10, 0, 30, 200};
  m.twisting_moment_Nm = {-1, -0.2, 0.5, 2};
  auto f = [](double F, double M) { return 3e-7 + 1e-9 * F + 2e-8 * M + 1e-10 * F * M; };
  for (double F : m.axial_force_N) {
    m.area_above_m2.emplace_back();
    m.area_below_m2.emplace_back();
    for (double M : m.twisting_moment_Nm) {
      m.area_above_m2.back().push_back(f(F, M));
      m.area_below_m2.back().push_back(2 * f(F, M));
    }
  }
  const AreaTable t(m);
  for (double F : {-55.0, -3.0, 12.0, 150.0})
    for (double M : {-0.7, 0.1, 1.3}) {
      const InterpolatedAreas a = t.lookup(F, M);
      EXPECT_NEAR(a.above_m2, f(F, M), 1e-18);
      EXPECT_NEAR(a.below_m2, 2 * f(F, M), 1e-18);
      EXPECT_FALSE(a.clamped);
    }
  const InterpolatedAreas out = t.lookup(500.0, -3.0);
  EXPECT_TRUE(out.clamped);
  EXPECT_NEAR(out.above_m2, f(200, -1), 1e-18);
}

}  // namespace
}  // namespace ringtwist::ringgas
