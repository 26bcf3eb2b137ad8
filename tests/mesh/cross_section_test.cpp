// Cross-section shapes and their properties (mesh/cross_section.hpp, polygon.hpp,
// ring_section_properties.hpp) against hand-computable shapes.
#include "mesh/cross_section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh/ring_case.hpp"
#include "mesh/ring_section_properties.hpp"

namespace ringtwist::mesh {
namespace {

constexpr double b = 3.7e-3, h = 1.5e-3;

SectionShape rectangle() {
  SectionShape s;
  s.radial_width_m = b;
  s.height_m = h;
  return s;
}

// Composite-area reference: moments of a shape made of a rectangle minus a right triangle or
// a rectangle, computed from the parallel-axis theorem (independent of the polygon formulas).
struct Part {
  double A, rc, zc, Irr, Izz, Irz;  // own centroid moments
};
PolygonMoments combine(const std::vector<std::pair<Part, double>>& parts) {
  PolygonMoments m;
  double A = 0, Sr = 0, Sz = 0;
  for (const auto& [p, sign] : parts) {
    A += sign * p.A;
    Sr += sign * p.A * p.rc;
    Sz += sign * p.A * p.zc;
  }
  m.area_m2 = A;
  m.centroid = Point2(Sr / A, Sz / A);
  for (const auto& [p, sign] : parts) {
    const double dr = p.rc - m.centroid.x(), dz = p.zc - m.centroid.y();
    m.I_rr_m4 += sign * (p.Irr + p.A * dz * dz);
    m.I_zz_m4 += sign * (p.Izz + p.A * dr * dr);
    m.I_rz_m4 += sign * (p.Irz + p.A * dr * dz);
  }
  return m;
}
Part rect(double r0, double z0, double w, double t) {
  return {w * t, r0 + w / 2, z0 + t / 2, w * t * t * t / 12, t * w * w * w / 12, 0.0};
}
// Right triangle with the right angle at (r0, z0) and legs w (along +r or -r by sr) and d
// (along +z or -z by sz): centroid at a third, I about centroid w d^3/36, d w^3/36,
// product -(sr sz) w^2 d^2 / 72.
Part right_triangle(double r0, double z0, double w, double d, double sr, double sz) {
  return {0.5 * w * d,        r0 + sr * w / 3,    z0 + sz * d / 3,
          w * d * d * d / 36, d * w * w * w / 36, -sr * sz * w * w * d * d / 72};
}

void expect_moments(const PolygonMoments& got, const PolygonMoments& want) {
  const double I = want.I_zz_m4;
  EXPECT_NEAR(got.area_m2, want.area_m2, 1e-12 * want.area_m2);
  EXPECT_NEAR(got.centroid.x(), want.centroid.x(), 1e-12 * b);
  EXPECT_NEAR(got.centroid.y(), want.centroid.y(), 1e-12 * b);
  EXPECT_NEAR(got.I_rr_m4, want.I_rr_m4, 1e-10 * I);
  EXPECT_NEAR(got.I_zz_m4, want.I_zz_m4, 1e-10 * I);
  EXPECT_NEAR(got.I_rz_m4, want.I_rz_m4, 1e-10 * I);
}

TEST(CrossSection, RectangleMomentsAndCorners) {
  const CrossSection c = make_cross_section(rectangle());
  expect_moments(polygon_moments(c.polygon), combine({{rect(0, 0, b, h), 1}}));
  EXPECT_EQ(c.outer_top, Point2(b, h));
  EXPECT_EQ(c.inner_bottom, Point2(0, 0));
  EXPECT_EQ(c.liner_contact, Point2(b, h / 2));
}

TEST(CrossSection, InnerBevelsMatchCompositeAreasAndSignOfProduct) {
  const double w = 0.5e-3, d = 0.4e-3;
  for (Side side : {Side::Top, Side::Bottom}) {
    SectionShape s = rectangle();
    s.inner = {InnerFeatureKind::Bevel, side, w, d};
    const CrossSection c = make_cross_section(s);
    const bool top = side == Side::Top;
    const Part cut = right_triangle(0, top ? h : 0, w, d, +1, top ? -1 : +1);
    const PolygonMoments ref = combine({{rect(0, 0, b, h), 1}, {cut, -1}});
    expect_moments(polygon_moments(c.polygon), ref);
    // SPEC 6.6: I_rz > 0 for an inner-top bevel, < 0 for an inner-bottom bevel.
    EXPECT_EQ(ref.I_rz_m4 > 0, top);
    EXPECT_EQ(top ? c.inner_top : c.inner_bottom, Point2(w, top ? h : 0));
  }
}

TEST(CrossSection, InnerStepsMatchCompositeAreas) {
  const double w = 0.6e-3, d = 0.5e-3;
  for (Side side : {Side::Top, Side::Bottom}) {
    SectionShape s = rectangle();
    s.inner = {InnerFeatureKind::Step, side, w, d};
    const bool top = side == Side::Top;
    const PolygonMoments ref =
        combine({{rect(0, 0, b, h), 1}, {rect(0, top ? h - d : 0, w, d), -1}});
    expect_moments(polygon_moments(make_cross_section(s).polygon), ref);
  }
}

TEST(CrossSection, TaperFaceTouchesWithItsLowerEdge) {
  SectionShape s = rectangle();
  s.face.shape = FaceShape::Taper;
  s.face.taper_angle_rad = 1.0 * std::numbers::pi / 180;
  const CrossSection c = make_cross_section(s);
  const double recess = h * std::tan(s.face.taper_angle_rad);
  EXPECT_EQ(c.liner_contact, Point2(b, 0));
  EXPECT_NEAR(c.outer_top.x(), b - recess, 1e-15);
  const PolygonMoments ref =
      combine({{rect(0, 0, b, h), 1}, {right_triangle(b, h, recess, h, -1, -1), -1}});
  expect_moments(polygon_moments(c.polygon), ref);
}

TEST(CrossSection, BarrelFaceApexAndArea) {
  SectionShape s = rectangle();
  s.face.shape = FaceShape::Barrel;
  s.face.barrel_drop_m = 10e-6;
  s.face.barrel_segments = 64;
  const CrossSection c = make_cross_section(s);
  EXPECT_EQ(c.liner_contact, Point2(b, h / 2));
  EXPECT_NEAR(c.outer_top.x(), b - 10e-6, 1e-12);
  // Area = rectangle minus the region outside a circular arc: (2/3) drop h for a shallow arc.
  const double want = b * h - (b * h - (b - 10e-6) * h - 2.0 / 3.0 * 10e-6 * h);
  EXPECT_NEAR(polygon_moments(c.polygon).area_m2, want, 2e-4 * 10e-6 * h);
}

TEST(CrossSection, PrincipalAxesOfAnAsymmetricSectionAreRotated) {
  SectionShape s = rectangle();
  s.inner = {InnerFeatureKind::Bevel, Side::Top, 0.8e-3, 0.6e-3};
  const RingSectionProperties p = compute_section_properties(make_cross_section(s), 0.3, 7200);
  EXPECT_GT(p.principal.angle_rad, 0.0);  // turned toward +z for I_rz > 0 (I_zz > I_rr)
  EXPECT_NEAR(p.principal.I1_m4 + p.principal.I2_m4, p.moments.I_rr_m4 + p.moments.I_zz_m4, 1e-20);
  EXPECT_NEAR(p.mass_per_length_kg_per_m, 7200 * p.moments.area_m2, 1e-12);
  EXPECT_NEAR(p.shear_area_m2, 10 * 1.3 / (12 + 3.3) * p.moments.area_m2, 1e-15);
}

TEST(CrossSection, InvalidShapesAreCaseErrors) {
  SectionShape s = rectangle();
  s.inner = {InnerFeatureKind::Bevel, Side::Top, 4e-3, 0.4e-3};  // wider than the flank
  EXPECT_THROW(make_cross_section(s), CaseError);
  s = rectangle();
  s.face.shape = FaceShape::Taper;
  s.face.taper_angle_rad = 0.5;
  try {
    make_cross_section(s);
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_EQ(e.field(), "ring.face.taper_angle_deg");
  }
  // A bow-tie polygon.
  s = SectionShape{};
  s.polygon.vertices = {{0, 0}, {b, h}, {b, 0}, {0, h}};
  s.polygon.outer_top = 1;
  s.polygon.outer_bottom = 2;
  s.polygon.inner_top = 3;
  s.polygon.inner_bottom = 0;
  EXPECT_THROW(make_cross_section(s), CaseError);
  // Clockwise polygon.
  s.polygon.vertices = {{0, 0}, {0, h}, {b, h}, {b, 0}};
  EXPECT_THROW(make_cross_section(s), CaseError);
}

TEST(CrossSection, CustomPolygonEqualsTheParametricShape) {
  SectionShape s;
  s.polygon.vertices = {{0, 0}, {b, 0}, {b, h}, {0, h}};
  s.polygon.outer_bottom = 1;
  s.polygon.outer_top = 2;
  s.polygon.inner_top = 3;
  s.polygon.inner_bottom = 0;
  s.polygon.liner_contact = Point2(b, h / 2);
  const CrossSection c = make_cross_section(s);
  expect_moments(polygon_moments(c.polygon),
                 polygon_moments(make_cross_section(rectangle()).polygon));
  EXPECT_EQ(c.outer_top, Point2(b, h));
}

}  // namespace
}  // namespace ringtwist::mesh
