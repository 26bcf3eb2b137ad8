// Results must not depend on numerical choices: tie method and stiffness, penalty stiffness
// (areas converge as it grows), number of sections (areas converge, order reported).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mesh/ring_model.hpp"
#include "test_rings.hpp"

namespace ringtwist::mesh {
namespace {

// A load pair where the second ring is partly twisted (both areas open, several contacts).
constexpr double kF = 10.0, kM = 0.12;

RingPosition solve(RingCase c) {
  RingModel m(c);
  return m.solve(kF, kM);
}

TEST(NumericalChoices, TieMethodAndStiffnessDoNotChangeTheAreas) {
  RingCase c = test::second_ring();
  const RingPosition exact = solve(c);
  c.model.tie = fea::TieMethod::StiffBeam;
  c.model.tie_stiffness_factor = 1e3;
  const RingPosition stiff3 = solve(c);
  c.model.tie_stiffness_factor = 1e5;
  const RingPosition stiff5 = solve(c);
  const double scale = exact.area_above_m2 + exact.area_below_m2;
  const double e3 = std::abs(stiff3.area_below_m2 - exact.area_below_m2) + std::abs(stiff3.area_above_m2 - exact.area_above_m2);
  const double e5 = std::abs(stiff5.area_below_m2 - exact.area_below_m2) + std::abs(stiff5.area_above_m2 - exact.area_above_m2);
  // The ties are 1e3 times stiffer than the ring: their compliance changes the corner
  // penetrations by far less than the gaps, so the areas agree to near round-off.
  EXPECT_LT(e3, 1e-6 * scale);
  EXPECT_LT(e5, 1e-6 * scale);
  EXPECT_GT(exact.flank_contacts, 0);
}

TEST(NumericalChoices, AreasConvergeAsThePenaltyGrows) {
  RingCase c = test::second_ring();
  double previous = 0.0, previous_change = 1e9;
  for (double k : {1e10, 1e11, 1e12, 1e13}) {
    c.model.contact_stiffness_N_per_m2 = k;
    const RingPosition p = solve(c);
    const double a = p.area_below_m2;
    if (previous > 0.0) {
      const double change = std::abs(a - previous);
      std::printf("penalty %.0e: area below %.6e (change %.2e)\n", k, a, change);
      EXPECT_LT(change, 0.3 * previous_change);  // penetration error falls like 1/k
      previous_change = change;
    }
    previous = a;
  }
  EXPECT_LT(previous_change, 1e-3 * previous);
}

TEST(NumericalChoices, AreasConvergeWithTheNumberOfSections) {
  RingCase c = test::second_ring();
  std::vector<double> a;
  for (int n : {46, 91, 181, 361}) {
    c.model.sections = n;
    a.push_back(solve(c).area_below_m2);
  }
  const double e1 = std::abs(a[1] - a[2]), e2 = std::abs(a[2] - a[3]);
  const double order = std::log2(e1 / e2);
  std::printf("sections 46..361: areas %.6e %.6e %.6e %.6e; observed order %.2f\n", a[0], a[1], a[2], a[3], order);
  EXPECT_LT(e2, e1);
  EXPECT_LT(e2 / a[3], 5e-3);  // the default 181 sections are within 0.5 % of 361
  EXPECT_GT(order, 0.8);
}

}  // namespace
}  // namespace ringtwist::mesh
