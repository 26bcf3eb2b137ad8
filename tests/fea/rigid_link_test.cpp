// Rigid ties (SPEC 3.3): exact master-slave links against the closed form, and stiff beams
// converging to the exact link as their stiffness grows.
#include <gtest/gtest.h>

#include "fea/error.hpp"
#include "fea/static_solver.hpp"
#include "test_frames.hpp"

namespace ringtwist::fea {
namespace {

using test::steel;
using test::test_section;

constexpr double kL = 0.4, kArm = 0.05, kF = 100.0;

// Cantilever 0 -> 1 along x with a rigid arm 1 -> 2 of length a along z; force F along y at
// the arm tip. The arm turns F into a torsion -a F at node 1.
Model arm_model(TieMethod method, double factor) {
  Model m;
  m.add_node({0, 0, 0});
  m.add_node({kL, 0, 0});
  m.add_node({kL, 0, kArm});
  m.add_beam(0, 1, test_section(), steel(), {0, 1, 0});
  m.add_rigid_tie(1, 2, method, StiffTieOptions{test_section(), steel(), factor});
  m.clamp(0);
  m.add_load(2, {0, kF, 0});
  return m;
}

double closed_form_arm_tip() {
  const SectionProperties s = test_section();
  const double E = steel().youngs_modulus_Pa, G = steel().shear_modulus_Pa();
  return kF * (kL * kL * kL / (3 * E * s.Iz_m4) + kL / (G * s.shear_area_y_m2)) +
         kArm * kArm * kF * kL / (G * s.J_m4);
}

TEST(RigidLink, ExactLinkMatchesTheClosedForm) {
  const Solution s = StaticSolver(arm_model(TieMethod::ExactConstraint, 1.0)).solve();
  const double theory = closed_form_arm_tip();
  EXPECT_NEAR(s.translation(2).y(), theory, 1e-10 * theory);
  // The slave follows the master rigidly: theta_2 = theta_1.
  EXPECT_LT((s.rotation(2) - s.rotation(1)).norm(), 1e-14);
}

TEST(RigidLink, StiffBeamTiesConvergeToTheExactLink) {
  const double exact =
      StaticSolver(arm_model(TieMethod::ExactConstraint, 1.0)).solve().translation(2).y();
  const double e3 = std::abs(
      StaticSolver(arm_model(TieMethod::StiffBeam, 1e3)).solve().translation(2).y() - exact);
  const double e5 = std::abs(
      StaticSolver(arm_model(TieMethod::StiffBeam, 1e5)).solve().translation(2).y() - exact);
  EXPECT_LT(e3, 1e-3 * std::abs(exact));
  // The tie's own compliance scales as 1/factor: 100x stiffer, about 100x closer.
  EXPECT_NEAR(e3 / e5, 100.0, 5.0);
}

TEST(RigidLink, ReactionsIncludeForcesCarriedThroughTheLink) {
  const Model m = arm_model(TieMethod::ExactConstraint, 1.0);
  StaticSolver solver(m);
  const Eigen::VectorXd f = m.load_vector();
  const Eigen::VectorXd r = solver.reactions(solver.solve(f), f);
  EXPECT_NEAR(r[1], -kF, 1e-9 * kF);        // clamp force along y
  EXPECT_NEAR(r[3], kArm * kF, 1e-9 * kF);  // clamp torsion balances -a F
  EXPECT_NEAR(r[5], -kL * kF, 1e-9 * kF);   // clamp bending moment about z
}

TEST(RigidLink, InvalidLinksAreErrors) {
  Model m;
  for (int i = 0; i < 3; ++i) m.add_node({0.1 * i, 0, 0});
  m.add_rigid_tie(0, 1, TieMethod::ExactConstraint);
  m.add_rigid_tie(1, 2, TieMethod::ExactConstraint);  // chain: 1 is both slave and master
  EXPECT_THROW(StaticSolver{m}, ModelError);
  Model n;
  n.add_node({0, 0, 0});
  n.add_node({0.1, 0, 0});
  n.add_rigid_tie(0, 1, TieMethod::ExactConstraint);
  n.restrain(1, Dof::Ux);
  EXPECT_THROW(StaticSolver{n}, ModelError);
  EXPECT_THROW(n.add_rigid_tie(0, 0, TieMethod::ExactConstraint), ModelError);
  Model z;
  z.add_node({0, 0, 0});
  z.add_node({0, 0, 0});
  EXPECT_THROW(
      z.add_rigid_tie(0, 1, TieMethod::StiffBeam, StiffTieOptions{test_section(), steel(), 1e3}),
      ModelError);  // a stiff beam needs a length
}

}  // namespace
}  // namespace ringtwist::fea
