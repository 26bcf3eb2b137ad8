// Every closed-form verification problem (SPEC 6.1-6.5) passes within its stated tolerance,
// and the ring problems behave as their theory says when the mesh changes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "verify/ring_cases.hpp"
#include "verify/run_all.hpp"

namespace ringtwist::verify {
namespace {

TEST(Verification, EveryCasePasses) {
  const std::vector<CaseResult> all = run_all_cases();
  ASSERT_GE(all.size(), 20u);
  for (const CaseResult& c : all) {
    EXPECT_TRUE(c.pass) << c.name << " / " << c.quantity << ": FE " << c.fe << " theory "
                        << c.theory << " rel.error " << c.rel_error << " > " << c.tolerance;
    EXPECT_TRUE(std::isfinite(c.fe));
  }
}

// The N-gon factor (pi/N)/sin(pi/N) holds at every N, not just the default mesh.
TEST(Verification, ClosedRingTwistFollowsThePolygonFactorAtEveryN) {
  const VerificationRing v;
  for (int N : {8, 36, 124}) {
    const double exact = v.radius_m * v.radius_m /
                         (v.material.youngs_modulus_Pa * v.symmetric.I_rr_m4) *
                         (std::numbers::pi / N) / std::sin(std::numbers::pi / N);
    EXPECT_NEAR(closed_ring_twist_rad(v, v.asymmetric(), N, 1.0), exact, 1e-10 * exact)
        << "N = " << N;
  }
}

// Shear and axial flexibility enter the split-ring gap as (alpha + beta)/3: doubling the
// shear flexibility (halving A_s) changes the gap by beta/3 of the bending value.
TEST(Verification, SplitRingGapSeesTheShearTerm) {
  VerificationRing v;
  const double g1 = split_ring_radial(v, 720, 1000.0).gap_change_m;
  v.symmetric.shear_area_r_m2 *= 0.5;
  const double g2 = split_ring_radial(v, 720, 1000.0).gap_change_m;
  const RingSection& s = v.symmetric;
  const double E = v.material.youngs_modulus_Pa, G = v.material.shear_modulus_Pa();
  const double R = v.radius_m;
  const double beta_original = E * s.I_zz_m4 / (G * 2.0 * s.shear_area_r_m2 * R * R);
  const double bending = 3 * std::numbers::pi * 1000.0 * std::pow(R, 4) / (E * s.I_zz_m4);
  EXPECT_NEAR((g2 - g1) / bending, beta_original / 3.0, 1e-3 * beta_original);
}

}  // namespace
}  // namespace ringtwist::verify
