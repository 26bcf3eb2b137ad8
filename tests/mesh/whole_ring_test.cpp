// The whole ring (both halves, no symmetry plane) against the half ring: for a distortion even
// in theta it must be the half ring mirrored; for an odd one, phase -p must give the mirror
// image of phase p (the ring and its end gap are symmetric, the bore is mirrored).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh/area_matrix.hpp"
#include "mesh/light_gap.hpp"
#include "mesh/ring_model.hpp"
#include "tests/mesh/test_rings.hpp"

using namespace ringtwist;
constexpr double kPi = std::numbers::pi;

namespace {
// The whole ring's section at theta (it holds the half ring's angles and their mirrors).
const mesh::SectionPosition& at(const mesh::RingPosition& p, double theta) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < p.sections.size(); ++i)
    if (std::abs(p.sections[i].theta_rad - theta) < std::abs(p.sections[best].theta_rad - theta))
      best = i;
  EXPECT_NEAR(p.sections[best].theta_rad, theta, 1e-14);
  return p.sections[best];
}

// Round-off of the two solves: relative 1e-9 of each quantity's scale (the chain solver's
// result depends on the load and the contact set only; refinement stops at a backward error
// of 1e-10).
constexpr double kRel = 1e-9;

void expect_mirrored(const mesh::RingPosition& a, const mesh::RingPosition& b, double sign,
                     double full_area_m2, double gap_scale_m, const std::string& what) {
  double twist_scale = 0.0;
  for (const mesh::SectionPosition& s : a.sections) twist_scale = std::max(twist_scale, std::abs(s.twist_rad));
  EXPECT_NEAR(a.area_above_m2, b.area_above_m2, kRel * full_area_m2) << what;
  EXPECT_NEAR(a.area_below_m2, b.area_below_m2, kRel * full_area_m2) << what;
  EXPECT_NEAR(a.area_face_m2, b.area_face_m2, kRel * full_area_m2) << what;
  EXPECT_NEAR(a.liner_force_N, b.liner_force_N, kRel * std::abs(a.liner_force_N)) << what;
  const double flank = std::max({1.0, a.upper_flank_force_N, a.lower_flank_force_N});
  EXPECT_NEAR(a.upper_flank_force_N, b.upper_flank_force_N, kRel * flank) << what;
  EXPECT_NEAR(a.lower_flank_force_N, b.lower_flank_force_N, kRel * flank) << what;
  for (const mesh::SectionPosition& s : a.sections) {
    const mesh::SectionPosition& t = at(b, sign * s.theta_rad);
    EXPECT_NEAR(s.twist_rad, t.twist_rad, kRel * twist_scale + 1e-15) << what << " " << s.theta_rad;
    EXPECT_NEAR(s.light_gap_m, t.light_gap_m, kRel * gap_scale_m) << what << " " << s.theta_rad;
    EXPECT_EQ(s.liner_contact, t.liner_contact) << what << " " << s.theta_rad;
    EXPECT_NEAR(s.gap_outer_bottom_m, t.gap_outer_bottom_m, 1e-15 + kRel * 30e-6) << what;
  }
}

double full_area(const mesh::RingModel& m) {
  return m.side_clearance() * 2 * m.theta_end_rad() * m.inner_radius_m();
}
}  // namespace

// Order 4 of 10 um (beyond the top ring's conformability: the face opens), phase 0.
TEST(WholeRing, ReproducesTheHalfRingForAnEvenDistortion) {
  mesh::RingCase c = test::second_ring();  // asymmetric section: static twist, seated corner
  c.bore_distortion.harmonics = {{4, 10e-6, 0.0}, {2, 20e-6, kPi}};
  mesh::RingModel half(c);
  c.model.whole_ring = true;
  mesh::RingModel whole(c);
  ASSERT_FALSE(half.whole_ring());
  ASSERT_TRUE(whole.whole_ring());
  EXPECT_EQ(whole.theta().size(), 2 * half.theta().size() - 1);
  const double A = full_area(half);
  expect_mirrored(half.inserted(), whole.inserted(), 1.0, A, 10e-6, "inserted");
  EXPECT_GT(half.inserted().area_face_m2, 0.0);
  expect_mirrored(half.seat(), whole.seat(), 1.0, A, 10e-6, "seated");
  EXPECT_NEAR(half.mean_twist_rad(half.seat()), whole.mean_twist_rad(whole.seat()),
              1e-9 * std::abs(half.mean_twist_rad(half.seat())));
  for (const auto& [F, M] : {std::pair{-20.0, 0.0}, std::pair{10.0, 0.2}, std::pair{0.0, -0.3}}) {
    const mesh::RingPosition h = half.solve(F, M), w = whole.solve(F, M);
    expect_mirrored(h, w, 1.0, A, 10e-6, "F = " + std::to_string(F) + ", M = " + std::to_string(M));
    // The whole ring's mirrored halves are the same to round-off too.
    expect_mirrored(w, w, -1.0, A, 10e-6, "whole, mirrored");
  }
  // Half the open arc (its mirror counted) in the half ring: the same arc.
  const mesh::LightGapSummary gh = mesh::summarise_light_gap(half, half.inserted());
  const mesh::LightGapSummary gw = mesh::summarise_light_gap(whole, whole.inserted());
  EXPECT_NEAR(gh.open_arc_rad, gw.open_arc_rad, 1e-12);
  EXPECT_NEAR(gh.max_light_gap_m, gw.max_light_gap_m, kRel * 10e-6);
}

// Order 3 at phase +-40 deg: not even, modelled whole; each is the other's mirror image.
TEST(WholeRing, OddDistortionsGiveMirrorImages) {
  mesh::RingCase c = test::second_ring();
  c.bore_distortion.harmonics = {{3, 25e-6, 40.0 * kPi / 180}};
  mesh::RingModel plus(c);
  c.bore_distortion.harmonics[0].phase_rad = -40.0 * kPi / 180;
  mesh::RingModel minus(c);
  ASSERT_TRUE(plus.whole_ring());
  const double A = full_area(plus);
  EXPECT_GT(plus.inserted().area_face_m2, 0.0);
  expect_mirrored(plus.inserted(), minus.inserted(), -1.0, A, 25e-6, "inserted");
  expect_mirrored(plus.seat(), minus.seat(), -1.0, A, 25e-6, "seated");
  const mesh::RingPosition p = plus.solve(10.0, 0.2), m = minus.solve(10.0, 0.2);
  expect_mirrored(p, m, -1.0, A, 25e-6, "F = 10, M = 0.2");
  // The bore at each section is the one asked for.
  for (const mesh::SectionPosition& s : p.sections)
    EXPECT_NEAR(s.bore_deviation_m, 25e-6 * std::cos(3 * s.theta_rad - 40.0 * kPi / 180), 1e-18);
}

// The whole ring's matrices are the same bits for any thread count, as the half ring's
// (mesh/area_matrix.hpp: a row's result depends on the row only), the face path included.
TEST(WholeRing, AreaMatricesDoNotDependOnTheThreadCount) {
  mesh::RingCase c = test::second_ring();
  c.bore_distortion.harmonics = {{3, 25e-6, 40.0 * kPi / 180}};
  c.axial_force_grid_N = {-50.0, 0.0, 20.0};
  c.twisting_moment_grid_Nm = {-0.3, 0.0, 0.3};
  const mesh::AreaMatrices one = mesh::compute_area_matrices(c, 1);
  const mesh::AreaMatrices two = mesh::compute_area_matrices(c, 2);
  EXPECT_TRUE(one.whole_ring);
  EXPECT_EQ(one.area_above_m2, two.area_above_m2);
  EXPECT_EQ(one.area_below_m2, two.area_below_m2);
  EXPECT_EQ(one.area_face_m2, two.area_face_m2);
  EXPECT_EQ(one.light_gap_m, two.light_gap_m);
  EXPECT_GT(one.area_face_m2[1][1], 0.0);
  EXPECT_EQ(one.light_gap_m.size(), 2 * 181u - 1);
}
