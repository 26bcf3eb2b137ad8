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

// A rectangle ring section 3.7 x 1.5 mm at inner radius 41.4 mm, contact at mid-height; the
// flanks end at the land radius R_e with a seal band of width w (R_e = 0: no overhang).
RingSectionGeometry rectangle_ring(double arc = 2 * kPi, double R_e = 0.0, double w = 0.0) {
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
  g.upper_flank_edge_radius_m = g.lower_flank_edge_radius_m = R_e;
  g.seal_band_width_m = w;
  return g;
}

constexpr double kRi = 41.4e-3, kRo = 41.4e-3 + 3.7e-3, kH = 1.5e-3;
constexpr double kLand = 44.65e-3, kBand = 0.5e-3;  // 0.45 mm land clearance, 0.5 mm seal band

// Simpson's rule on [a, b]: exact for the cubics integrated here.
template <class F>
double simpson(F f, double a, double b) {
  return (b - a) / 6 * (f(a) + 4 * f(0.5 * (a + b)) + f(b));
}

TEST(FaceLoads, UniformPressureGivesNoNetLoad) {
  for (double R_e : {0.0, kLand}) {
    const FaceLoads L = face_pressure_loads(rectangle_ring(2 * kPi, R_e, kBand), {3e5, 3e5, 3e5});
    EXPECT_NEAR(L.axial_force_N, 0.0, 1e-9);
    EXPECT_NEAR(L.twisting_moment_Nm, 0.0, 1e-12);
    // The hoop part is excluded: a uniform pressure gives no net radial line load.
    EXPECT_NEAR(L.inward_line_load_N_per_m, 0.0, 1e-9);
  }
}

// Only the land above pressurised (p): the top face carries p outboard of the land edge, p
// falling linearly to 0 across the seal band, 0 inboard; the outer face above the contact p.
TEST(FaceLoads, LandPressureActsOnTheOverhangAndTheSealBand) {
  const double p = 1e5, rc = kRi + 1.85e-3;
  const FaceLoads L = face_pressure_loads(rectangle_ring(2 * kPi, kLand, kBand), {p, 0.0, 0.0});
  auto pr = [&](double r) { return r >= kLand ? p : p * (r - (kLand - kBand)) / kBand; };
  const double Fz = -2 * kPi *
                    (simpson([&](double r) { return pr(r) * r; }, kLand, kRo) +
                     simpson([&](double r) { return pr(r) * r; }, kLand - kBand, kLand));
  EXPECT_NEAR(L.axial_force_N, Fz, 1e-9 * std::abs(Fz));
  // Moment about the centroid: the top-face load (r - rc) f_z plus the outer face's inward push
  // above the centroid, p (z - zc) over [0.75, 1.5] mm at radius Ro.
  const double Mtop =
      -2 * kPi *
      (simpson([&](double r) { return pr(r) * (r - rc) * r; }, kLand, kRo) +
       simpson([&](double r) { return pr(r) * (r - rc) * r; }, kLand - kBand, kLand));
  const double Mouter = p * 0.5 * 0.75e-3 * 0.75e-3 * kRo * 2 * kPi;
  EXPECT_NEAR(L.twisting_moment_Nm, Mtop + Mouter, 1e-9 * std::abs(Mtop));
  EXPECT_NEAR(L.inward_line_load_N_per_m, p * 0.75e-3, 1e-9);
  // The land's pressure acts on much less than the face (the seed's A1 << A3 of Eq. 18).
  const double face = kPi * (kRo * kRo - kRi * kRi);
  EXPECT_LT(-Fz / p, 0.25 * face);
}

TEST(FaceLoads, WithoutOverhangABandAsWideAsTheFaceIsLinearCornerToCorner) {
  const double p = 1e5;
  const FaceLoads L = face_pressure_loads(rectangle_ring(2 * kPi, 0.0, kRo - kRi), {p, 0.0, 0.0});
  const double Fz = -2 * kPi * p / (kRo - kRi) *
                    ((kRo * kRo * kRo - kRi * kRi * kRi) / 3 - kRi * (kRo * kRo - kRi * kRi) / 2);
  EXPECT_NEAR(L.axial_force_N, Fz, 1e-9 * std::abs(Fz));
}

// Eq. 17's left side: with the contact at mid-height, q_in = h ((p1 + p3)/2 - p2).
TEST(FaceLoads, InwardLineLoadIsTheSeedsRadialBalance) {
  const FacePressures p{30e5, 8e5, 5e5};
  const FaceLoads L = face_pressure_loads(rectangle_ring(6.1, kLand, kBand), p);
  EXPECT_NEAR(L.inward_line_load_N_per_m, kH * (0.5 * (30e5 + 8e5) - 5e5), 1e-9);
}

TEST(FaceLoads, PrecomputedResponseEqualsDirectEvaluation) {
  const RingSectionGeometry g = rectangle_ring(6.1, kLand, kBand);
  const FaceLoadResponse R(g);
  const FacePressures p{7e5, 1.3e5, 4.4e5};
  const FaceLoads a = R(p), b = face_pressure_loads(g, p);
  EXPECT_NEAR(a.axial_force_N, b.axial_force_N, 1e-9 * std::abs(b.axial_force_N));
  EXPECT_NEAR(a.twisting_moment_Nm, b.twisting_moment_Nm, 1e-9 * std::abs(b.twisting_moment_Nm));
  EXPECT_NEAR(a.inward_line_load_N_per_m, b.inward_line_load_N_per_m,
              1e-9 * std::abs(b.inward_line_load_N_per_m));
}

// The liner's reaction to the gas pushing a taper ring (contact at its lower edge, z = 0) onto the
// bore, by hand: N = p_behind h - p_face h per unit length, lever z_contact - z_c, over the
// contact line R_o x arc. It turns the ring negatively (the liner pushes the lower edge in) and
// cannot pull: below -q_t it is held at -q_t.
TEST(FaceLoads, LinerReactionMomentOfATaperRing) {
  RingSectionGeometry g = rectangle_ring(2 * kPi);
  g.liner_contact = mesh::Point2(kRo, 0.0);
  const double zc = 0.75e-3;
  const FacePressures p{2e5, 1.2e5, 4e5};  // the outer face is all above the contact: p_above
  const FaceLoads L = face_pressure_loads(g, p);
  const double N = (4e5 - 2e5) * kH;
  EXPECT_NEAR(-L.inward_line_load_N_per_m, N, 1e-9);
  const double M = liner_reaction_moment_Nm(g, N, 100.0);
  EXPECT_NEAR(M, (0.0 - zc) * N * kRo * 2 * kPi, 1e-12);
  EXPECT_LT(M, 0.0);
  EXPECT_NEAR(liner_reaction_moment_Nm(g, -500.0, 100.0), (0.0 - zc) * -100.0 * kRo * 2 * kPi,
              1e-12);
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
  const FlankFilm lower{1e-3, 3.7e-3}, upper{0.8e-3, 3.2e-3};
  const double mu = 0.01;
  const double far = squeeze_force_N(0.1, mu, -0.2, lower, upper, 15e-6, 15e-6, 1e-6);
  const double near = squeeze_force_N(0.1, mu, -0.2, lower, upper, 1e-6, 29e-6, 1e-6);
  EXPECT_GT(far, 0.0);  // moving down: pushed up
  EXPECT_GT(near, far);
  EXPECT_NEAR(
      far,
      0.1 * mu * 0.2 * (1e-3 * 3.7e-3 * 3.7e-3 + 0.8e-3 * 3.2e-3 * 3.2e-3) / std::pow(16e-6, 3),
      1e-9 * far);
}

CollapseInput collapse_case() {
  CollapseInput c;
  c.inward_gas_line_load_N_per_m = kH * (0.5 * (30e5 + 20e5) - 5e5);  // 3000 N/m
  c.tension_line_load_N_per_m = kH * 2e5;                             // 300 N/m
  c.net_axial_force_N = 40.0;
  c.radius_m = 43.5e-3;
  c.youngs_modulus_Pa = 1.6e11;
  c.I_in_plane_m4 = 6.3e-12;
  c.end_gap_m = 0.2e-3;
  return c;
}

TEST(RingCollapse, HappensExactlyWhenEquations17And18BothHold) {
  const CollapseInput c = collapse_case();
  EXPECT_TRUE(ring_collapses(c));
  CollapseInput pushed_down = c;  // Eq. 18 fails: the ring is pressed onto its lower flank
  pushed_down.net_axial_force_N = -1.0;
  EXPECT_FALSE(ring_collapses(pushed_down));
  EXPECT_EQ(collapse_area_m2(pushed_down), 0.0);
  CollapseInput held = c;  // seated on the lower flank (adhesion): cannot be pressed up
  held.seated_on_lower_flank = true;
  EXPECT_FALSE(ring_collapses(held));
  CollapseInput tense = c;  // Eq. 17 fails: tension exceeds the inward gas load
  tense.tension_line_load_N_per_m = 3001.0;
  EXPECT_FALSE(ring_collapses(tense));
  CollapseInput edge = c;  // equality is not collapse (strict inequalities of the seed)
  edge.tension_line_load_N_per_m = edge.inward_gas_line_load_N_per_m;
  EXPECT_FALSE(ring_collapses(edge));
}

// The seed's Eq. 17 with the face-load model's q_in: the same threshold on the pressures.
TEST(RingCollapse, Equation17ThresholdFromTheFaceLoads) {
  const FaceLoadResponse R(rectangle_ring(2 * kPi, kLand, kBand));
  const double p_RT = 2e5, p2 = 5e5, p3 = 8e5;
  CollapseInput c = collapse_case();
  c.tension_line_load_N_per_m = p_RT * kH;
  const double p1_threshold = 2 * (p_RT + p2) - p3;  // (p1 + p3)/2 = p_RT + p2
  c.inward_gas_line_load_N_per_m = R({p1_threshold * 1.001, p3, p2}).inward_line_load_N_per_m;
  EXPECT_TRUE(ring_collapses(c));
  c.inward_gas_line_load_N_per_m = R({p1_threshold * 0.999, p3, p2}).inward_line_load_N_per_m;
  EXPECT_FALSE(ring_collapses(c));
}

TEST(RingCollapse, AreaIsEquation21CappedByEquation22) {
  CollapseInput c = collapse_case();
  c.inward_gas_line_load_N_per_m = c.tension_line_load_N_per_m + 3.0;  // q = 3 N/m
  const double eq21 =
      3 * kPi * 3.0 * std::pow(c.radius_m, 5) / (c.youngs_modulus_Pa * c.I_in_plane_m4);
  ASSERT_LT(eq21, c.radius_m * c.end_gap_m);
  EXPECT_NEAR(collapse_area_m2(c), eq21, 1e-9 * eq21);
  EXPECT_NEAR(collapse_area_m2(collapse_case()), collapse_case().radius_m * 0.2e-3,
              1e-15);  // capped
  // Opening over the force band: half of it at half the band (smooth step 3x^2 - 2x^3).
  c.net_axial_force_N = 0.5 * kCollapseForceBand_N;
  EXPECT_NEAR(collapse_area_m2(c), 0.5 * eq21, 1e-9 * eq21);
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
  EXPECT_EQ(out.face_m2, 0.0);  // matrices without a face path (a round bore): none

  // The face path's matrix (a distorted bore) is interpolated the same way.
  m.area_face_m2 = m.area_below_m2;
  for (auto& row : m.area_face_m2)
    for (double& v : row) v *= 0.25;
  const AreaTable face(m);
  for (double F : {-55.0, 12.0})
    for (double M : {-0.7, 1.3}) EXPECT_NEAR(face.lookup(F, M).face_m2, 0.5 * f(F, M), 1e-18);
  m.area_face_m2.pop_back();
  EXPECT_THROW(AreaTable{m}, std::invalid_argument);
}

}  // namespace
}  // namespace ringtwist::ringgas
