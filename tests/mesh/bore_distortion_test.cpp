// The distorted bore's radius (mesh/bore_distortion): Fourier terms, the measured table's
// periodic interpolation, the symmetry that decides half or whole ring, and validation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh/bore_distortion.hpp"
#include "mesh/ring_case.hpp"
#include "tests/mesh/test_rings.hpp"

using namespace ringtwist;
constexpr double kPi = std::numbers::pi;

TEST(BoreDistortion, FourierTermsAndTableAdd) {
  mesh::BoreDistortion d;
  d.harmonics = {{2, 10e-6, 0.0}, {3, 4e-6, kPi / 2}, {0, 1e-6, 0.0}};
  for (double t : {0.0, 0.3, 1.7, 3.0, -2.2}) {
    const double want = 10e-6 * std::cos(2 * t) + 4e-6 * std::sin(3 * t) + 1e-6;
    EXPECT_NEAR(mesh::bore_deviation_m(d, t), want, 1e-20) << t;
  }
  // Table 0 -> 2 um at 90 deg -> 0 at 180 -> -2 at 270 -> 0 at 360: linear between rows,
  // periodic (theta = -45 deg is 315 deg).
  mesh::BoreDistortion m;
  m.measured_angle_rad = {0, kPi / 2, kPi, 1.5 * kPi, 2 * kPi};
  m.measured_deviation_m = {0, 2e-6, 0, -2e-6, 0};
  EXPECT_NEAR(mesh::bore_deviation_m(m, kPi / 4), 1e-6, 1e-21);
  EXPECT_NEAR(mesh::bore_deviation_m(m, -kPi / 4), -1e-6, 1e-21);
  EXPECT_NEAR(mesh::bore_deviation_m(m, 2 * kPi + kPi / 2), 2e-6, 1e-21);
  EXPECT_NEAR(mesh::bore_deviation_m(m, 0.0), 0.0, 1e-21);
  EXPECT_DOUBLE_EQ(mesh::bore_deviation_bound_m(d), 15e-6);
  EXPECT_DOUBLE_EQ(mesh::bore_deviation_bound_m(m), 2e-6);
}

TEST(BoreDistortion, SymmetryDecidesHalfOrWholeRing) {
  mesh::BoreDistortion d;
  EXPECT_TRUE(mesh::bore_distortion_symmetric(d));  // round
  d.harmonics = {{2, 10e-6, 0.0}, {4, 3e-6, kPi}, {0, 1e-6, 1.0}};
  EXPECT_TRUE(mesh::bore_distortion_symmetric(d));  // cosines only; order 0 has no phase
  d.harmonics.push_back({3, 1e-6, 0.1});
  EXPECT_FALSE(mesh::bore_distortion_symmetric(d));
  mesh::BoreDistortion t;
  t.measured_angle_rad = {0, kPi / 2, kPi, 1.5 * kPi, 2 * kPi};
  t.measured_deviation_m = {1e-6, 0, -1e-6, 0, 1e-6};  // cos theta sampled: even
  EXPECT_TRUE(mesh::bore_distortion_symmetric(t));
  t.measured_deviation_m = {0, 2e-6, 0, -2e-6, 0};  // sin theta: odd
  EXPECT_FALSE(mesh::bore_distortion_symmetric(t));

  mesh::RingCase c = test::top_ring();
  c.bore_distortion.harmonics = {{3, 2e-6, kPi / 6}};
  EXPECT_TRUE(mesh::models_whole_ring(c));
  c.bore_distortion.harmonics = {{3, 2e-6, kPi}};
  EXPECT_FALSE(mesh::models_whole_ring(c));
  c.model.whole_ring = true;
  EXPECT_TRUE(mesh::models_whole_ring(c));
}

namespace {
std::string field_of(const mesh::RingCase& c) {
  try {
    mesh::validate(c);
  } catch (const mesh::CaseError& e) {
    return e.field();
  }
  return "";
}
}  // namespace

TEST(BoreDistortion, ValidationNamesTheField) {
  mesh::RingCase c = test::top_ring();
  c.bore_distortion.harmonics = {{2, 10e-6, 0.0}, {25, 1e-6, 0.0}};
  EXPECT_EQ(field_of(c), "bore.distortion[1].order");
  c.bore_distortion.harmonics = {{-1, 1e-6, 0.0}};
  EXPECT_EQ(field_of(c), "bore.distortion[0].order");
  c.bore_distortion.harmonics = {{20, 1e-6, 0.0}};
  c.model.sections = 100;  // order 20 needs 121
  EXPECT_EQ(field_of(c), "bore.distortion[0].order");
  c.model.sections = 181;
  c.bore_distortion.harmonics = {{2, 0.6e-3, 0.0}};
  EXPECT_EQ(field_of(c), "bore.distortion[0].amplitude_um");
  c.bore_distortion.harmonics = {{2, -1e-6, 0.0}};
  EXPECT_EQ(field_of(c), "bore.distortion[0].amplitude_um");
  c.bore_distortion.harmonics = {{2, NAN, 0.0}};
  EXPECT_EQ(field_of(c), "bore.distortion[0].amplitude_um");
  c.bore_distortion.harmonics = {{2, 1e-6, INFINITY}};
  EXPECT_EQ(field_of(c), "bore.distortion[0].phase_deg");
  // The top ring's room behind it: (90.2 - 2 x 3.7 - 82.2) / 2 = 0.3 mm.
  c.bore_distortion.harmonics = {{2, 0.2e-3, 0.0}, {3, 0.15e-3, 0.0}};
  EXPECT_EQ(field_of(c), "bore.distortion");
  c.bore_distortion.harmonics = {{2, 0.2e-3, 0.0}, {3, 0.09e-3, 0.0}};
  EXPECT_EQ(field_of(c), "");
  c.bore_distortion.harmonics = {{3, 1e-6, 0.5}};
  c.end_gap_m = 0.0;
  c.model.closed_ring = true;
  EXPECT_EQ(field_of(c), "model.closed_ring");
}
