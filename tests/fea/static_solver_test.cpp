// Linear static solution (fea/static_solver.hpp): invariance, equilibrium, prescribed
// displacements, springs with rigid offsets, input errors.
#include "fea/static_solver.hpp"

#include <gtest/gtest.h>

#include "fea/error.hpp"
#include "test_frames.hpp"

namespace ringtwist::fea {
namespace {

using Eigen::Vector3d;
using test::steel;
using test::test_section;

// A small irregular space frame: a bent three-member cantilever with a branch.
Model space_frame(const Eigen::Matrix3d& Q, const Vector3d& shift) {
  Model m;
  const Vector3d p[] = {{0, 0, 0}, {0.4, 0, 0}, {0.4, 0.3, 0}, {0.4, 0.3, 0.5}, {0.1, 0.3, 0.2}};
  for (const Vector3d& x : p) m.add_node(Q * x + shift);
  m.add_beam(0, 1, test_section(), steel(), Q * Vector3d(0, 0, 1));
  m.add_beam(1, 2, test_section(), steel(), Q * Vector3d(1, 0, 1));
  m.add_beam(2, 3, test_section(), steel(), Q * Vector3d(0, 1, 0.2));
  m.add_beam(2, 4, test_section(), steel(), Q * Vector3d(0, 0, 1));
  m.clamp(0);
  m.add_load(3, Q * Vector3d(120, -80, 40), Q * Vector3d(3, 5, -2));
  m.add_load(4, Q * Vector3d(-30, 60, 90));
  return m;
}

TEST(StaticSolver, ResultsRotateWithTheModel) {
  const Solution a =
      StaticSolver(space_frame(Eigen::Matrix3d::Identity(), Vector3d::Zero())).solve();
  const Eigen::Matrix3d Q = test::test_rotation();
  const Solution b = StaticSolver(space_frame(Q, Vector3d(1, 2, 3))).solve();
  for (int n = 0; n < 5; ++n) {
    const double scale = a.displacement.norm();
    EXPECT_LT((Q * a.translation(n) - b.translation(n)).norm(), 1e-10 * scale) << "node " << n;
    EXPECT_LT((Q * a.rotation(n) - b.rotation(n)).norm(), 1e-10 * scale) << "node " << n;
  }
}

TEST(StaticSolver, ReactionsBalanceTheLoads) {
  const Model m = space_frame(test::test_rotation(), Vector3d(0.2, 0, 0));
  StaticSolver solver(m);
  const Eigen::VectorXd f = m.load_vector();
  const Solution s = solver.solve(f);
  const Eigen::VectorXd r = solver.reactions(s, f);
  // Sum of forces and of moments about the origin of loads + reactions vanish.
  Vector3d F = Vector3d::Zero(), M = Vector3d::Zero();
  for (int n = 0; n < m.node_count(); ++n) {
    const Vector3d fn = f.segment<3>(6 * n) + r.segment<3>(6 * n);
    F += fn;
    M += f.segment<3>(6 * n + 3) + r.segment<3>(6 * n + 3) + m.node(n).cross(fn);
  }
  EXPECT_LT(F.norm(), 1e-9 * 150.0);
  EXPECT_LT(M.norm(), 1e-9 * 150.0);
}

TEST(StaticSolver, PrescribedEndRotationGivesTheTimoshenkoEndMoment) {
  // Beam clamped at J, rotation theta prescribed at I about local z: M_I = k66 theta,
  // k66 = (4 + phi) E I / ((1 + phi) L) with phi = 12 E I / (G A_s L^2).
  const double L = 0.2, theta = 1e-3;
  Model m;
  m.add_node({0, 0, 0});
  m.add_node({L, 0, 0});
  m.add_beam(0, 1, test_section(), steel(), {0, 1, 0});
  m.clamp(1);
  for (Dof d : {Dof::Ux, Dof::Uy, Dof::Uz, Dof::Rx, Dof::Ry}) m.restrain(0, d);
  m.restrain(0, Dof::Rz, theta);
  StaticSolver solver(m);
  const Eigen::VectorXd f = m.load_vector();
  const Solution s = solver.solve(f);
  const SectionProperties sec = test_section();
  const double E = steel().youngs_modulus_Pa, G = steel().shear_modulus_Pa();
  const double phi = 12 * E * sec.Iz_m4 / (G * sec.shear_area_y_m2 * L * L);
  const double k66 = (4 + phi) * E * sec.Iz_m4 / ((1 + phi) * L);
  EXPECT_NEAR(solver.reactions(s, f)[5], k66 * theta, 1e-10 * k66 * theta);
  EXPECT_DOUBLE_EQ(s.rotation(0).z(), theta);
}

TEST(StaticSolver, OffsetSpringCouplesRotationAndTranslation) {
  // A node free only to rotate about z, held by a spring along x acting at an offset
  // r = (0, a, 0): the spring point moves by theta x r = -a theta along x, so a moment M
  // about z gives theta = M / (k a^2) and a spring force of M / a.
  const double a = 0.05, k = 2e6, M = 3.0;
  Model m;
  m.add_node({0, 0, 0});
  for (Dof d : {Dof::Ux, Dof::Uy, Dof::Uz, Dof::Rx, Dof::Ry}) m.restrain(0, d);
  Spring s;
  s.node = 0;
  s.direction = {1, 0, 0};
  s.offset_m = {0, a, 0};
  s.stiffness_N_per_m = k;
  m.add_spring(s);
  m.add_load(0, Vector3d::Zero(), {0, 0, M});
  const Solution sol = StaticSolver(m).solve();
  EXPECT_NEAR(sol.rotation(0).z(), M / (k * a * a), 1e-12 * M / (k * a * a));
  EXPECT_NEAR(std::abs(sol.spring_force_N[0]), M / a, 1e-9 * M / a);
}

TEST(StaticSolver, TipSpringActsInParallelWithTheCantilever) {
  const double L = 0.3, k = 5e5, P = 200.0;
  Model m;
  m.add_node({0, 0, 0});
  m.add_node({L, 0, 0});
  m.add_beam(0, 1, test_section(), steel(), {0, 1, 0});
  m.clamp(0);
  Spring s;
  s.node = 1;
  s.direction = {0, 1, 0};
  s.stiffness_N_per_m = k;
  m.add_spring(s);
  m.add_load(1, {0, P, 0});
  const SectionProperties sec = test_section();
  const double E = steel().youngs_modulus_Pa, G = steel().shear_modulus_Pa();
  const double k_beam = 1.0 / (L * L * L / (3 * E * sec.Iz_m4) + L / (G * sec.shear_area_y_m2));
  const Solution sol = StaticSolver(m).solve();
  EXPECT_NEAR(sol.translation(1).y(), P / (k_beam + k), 1e-10 * P / (k_beam + k));
}

TEST(StaticSolver, BadInputIsAClearError) {
  Model m;
  m.add_node({0, 0, 0});
  m.add_node({1, 0, 0});
  Material bad = steel();
  bad.youngs_modulus_Pa = -1.0;
  EXPECT_THROW(m.add_beam(0, 1, test_section(), bad, {0, 0, 1}), ModelError);
  bad = steel();
  bad.poisson_ratio = 0.5;
  EXPECT_THROW(m.add_beam(0, 1, test_section(), bad, {0, 0, 1}), ModelError);
  SectionProperties s = test_section();
  s.J_m4 = 0.0;
  EXPECT_THROW(m.add_beam(0, 1, s, steel(), {0, 0, 1}), ModelError);
  EXPECT_THROW(m.add_beam(0, 7, test_section(), steel(), {0, 0, 1}), ModelError);
  EXPECT_THROW(m.add_beam(0, 1, test_section(), steel(), {2, 0, 0}), ModelError);
  Spring sp;
  sp.node = 0;
  sp.stiffness_N_per_m = -5;
  EXPECT_THROW(m.add_spring(sp), ModelError);
  m.restrain(0, Dof::Ux, 0.0);
  m.restrain(0, Dof::Ux, 1.0);
  EXPECT_THROW(StaticSolver{m}, ModelError);
  try {
    m.add_beam(0, 1, test_section(), bad, {0, 0, 1});
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("(-1, 0.5)"), std::string::npos) << e.what();
  }
}

TEST(StaticSolver, WrongLoadVectorSizeIsAnError) {
  Model m = space_frame(Eigen::Matrix3d::Identity(), Vector3d::Zero());
  StaticSolver solver(m);
  EXPECT_THROW(solver.solve(Eigen::VectorXd::Zero(7)), ModelError);
  Eigen::VectorXd f = m.load_vector();
  f[3] = std::nan("");
  EXPECT_THROW(solver.solve(f), ModelError);
}

}  // namespace
}  // namespace ringtwist::fea
