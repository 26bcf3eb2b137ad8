// Load cases at the edge of what the solver resolves (issue 13, part 5): rings of very small
// tension in wedged states, and free rings of many sections.
#include <gtest/gtest.h>

#include <cmath>

#include "fea/rigid_body_check.hpp"
#include "mesh/ring_model.hpp"
#include "test_rings.hpp"

namespace ringtwist::mesh {
namespace {

// With every compression-only spring open (a ring of tiny tension off the bore and the flanks)
// the model is no mechanism: the soft axial supports hold the axial translation and tilt, the
// soft radial support at theta = 0 the translation along the plane of symmetry (before it, a
// 1e-4 N ring that let go of the bore was a "free translation along (1, 0, 0)").
TEST(Robustness, NoMechanismWithEveryContactOpen) {
  for (const RingCase& c : {test::top_ring(), test::second_ring()}) {
    RingModel m(c);
    const fea::RigidBodyCheck check(m.fe_model());
    std::vector<char> acts(m.fe_model().springs().size(), 0);
    for (std::size_t s = 0; s < acts.size(); ++s)
      acts[s] = m.fe_model().springs()[s].kind == fea::SpringKind::Linear ? 1 : 0;
    EXPECT_FALSE(check.is_mechanism(acts)) << c.name;
  }
}

// The inner-bottom bevelled second ring with a tension of 1e-4 ... 1e-2 N, across its wedged
// rows of the shipped grid (F = -5 ... 5 N, every moment): every case solves (before: F = -2 N,
// M = -0.02 and -0.045 N m cycled at 1e-2 N, the largest-violation rule going round between
// sets; now a second cycle switches to the least-index rule) and is an equilibrium: the flanks
// and the soft support carry F (to 1e-6 of the forces, 1e-9 N when nothing touches).
TEST(Robustness, SmallTensionWedgedLoadsSolveToEquilibria) {
  for (double tension : {1e-4, 1e-3, 1e-2}) {
    RingCase c = test::second_ring();
    c.tangential_force_N = tension;
    test::set_shipped_grid(c);
    RingModel m(c);
    for (double F : {-5.0, -2.0, 0.0, 2.0, 5.0})
      for (double M : c.twisting_moment_grid_Nm) {
        RingPosition p;
        ASSERT_NO_THROW(p = m.solve(F, M)) << tension << " " << F << " " << M;
        EXPECT_NEAR(p.upper_flank_force_N - p.lower_flank_force_N + p.soft_support_force_N, F,
                    1e-6 * (std::abs(F) + p.upper_flank_force_N + p.lower_flank_force_N) + 1e-9)
            << tension << " " << F << " " << M;
      }
  }
}

// A free (floating) ring of many sections: its K u is the small difference of penalty-sized
// terms, so the residual over ||f|| stays at 1e-6 however accurate the solve (700 sections
// failed the check at M = 1e-4 N m); the check is on the backward error now. The areas agree
// with the 181-section model's to the discretisation's 6e-4 of the full area.
TEST(Robustness, FreeRingsOfManySectionsPassTheResidualCheck) {
  RingCase c = test::top_ring();
  RingModel coarse(c);
  const RingPosition ref = coarse.solve(0.0, 1e-4);
  const double full = coarse.side_clearance() * 2 * coarse.theta_end_rad() *
                      (coarse.inner_radius_m() + coarse.section().inner_top.x());
  for (int sections : {535, 700, 1500}) {
    c.model.sections = sections;
    RingModel m(c);
    for (double M : {0.0, 1e-4, -0.01}) {
      RingPosition p;
      ASSERT_NO_THROW(p = m.solve(0.0, M)) << sections << " " << M;
      if (M == 1e-4) {
        EXPECT_TRUE(p.floating);
        EXPECT_NEAR(p.area_above_m2, ref.area_above_m2, 6e-4 * full) << sections;
        EXPECT_NEAR(p.area_below_m2, ref.area_below_m2, 6e-4 * full) << sections;
      }
    }
  }
}

}  // namespace
}  // namespace ringtwist::mesh
