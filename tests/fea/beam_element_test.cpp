// The 12x12 Timoshenko element (fea/beam_element.hpp) against beam theory and its invariants.
#include "fea/beam_element.hpp"

#include <gtest/gtest.h>

#include "fea/error.hpp"
#include "test_frames.hpp"

namespace ringtwist::fea {
namespace {

using test::steel;
using test::test_section;

// Rigid-body modes of a two-node element in global coordinates: 3 translations and 3
// rotations about the origin.
Eigen::Matrix<double, 12, 6> rigid_modes(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj) {
  Eigen::Matrix<double, 12, 6> R = Eigen::Matrix<double, 12, 6>::Zero();
  const Eigen::Vector3d x[2] = {xi, xj};
  for (int n = 0; n < 2; ++n) {
    for (int a = 0; a < 3; ++a) {
      R(6 * n + a, a) = 1.0;
      const Eigen::Vector3d w = Eigen::Vector3d::Unit(a);
      R.block<3, 1>(6 * n, 3 + a) = w.cross(x[n]);
      R(6 * n + 3 + a, 3 + a) = 1.0;
    }
  }
  return R;
}

TEST(BeamElement, LocalStiffnessIsSymmetric) {
  const Matrix12 k = timoshenko_local_stiffness(test_section(), steel(), 0.37);
  EXPECT_LT((k - k.transpose()).norm(), 1e-14 * k.norm());
}

TEST(BeamElement, GlobalStiffnessHasSixRigidBodyModesAndRankSix) {
  const Eigen::Vector3d xi(0.1, -0.2, 0.3), xj(0.5, 0.4, -0.1);
  const Matrix12 K =
      global_beam_stiffness(test_section(), steel(), xi, xj, Eigen::Vector3d(0.2, 1.0, 0.4));
  EXPECT_LT((K - K.transpose()).norm(), 1e-13 * K.norm());
  // Every rigid-body motion produces zero force (scaled by the stiffness magnitude).
  const Eigen::Matrix<double, 12, 6> R = rigid_modes(xi, xj);
  EXPECT_LT((K * R).norm(), 1e-10 * K.norm() * R.norm());
  // ... and nothing else does: exactly six positive eigenvalues.
  Eigen::SelfAdjointEigenSolver<Matrix12> eig(K);
  int positive = 0;
  for (int i = 0; i < 12; ++i)
    positive += eig.eigenvalues()[i] > 1e-9 * eig.eigenvalues().maxCoeff();
  EXPECT_EQ(positive, 6);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-9 * eig.eigenvalues().maxCoeff());
}

// Clamping node I and inverting the node-J block gives the cantilever flexibility, which
// Timoshenko beam theory gives in closed form (independent of the element's derivation).
TEST(BeamElement, CantileverFlexibilityMatchesBeamTheory) {
  const SectionProperties s = test_section();
  const Material m = steel();
  const double L = 0.25, E = m.youngs_modulus_Pa, G = m.shear_modulus_Pa();
  const Matrix12 k = timoshenko_local_stiffness(s, m, L);
  const Eigen::Matrix<double, 6, 6> f = k.block<6, 6>(6, 6).inverse();
  const double rel = 1e-10;
  EXPECT_NEAR(f(0, 0), L / (E * s.area_m2), rel * f(0, 0));
  EXPECT_NEAR(f(1, 1), L * L * L / (3 * E * s.Iz_m4) + L / (G * s.shear_area_y_m2), rel * f(1, 1));
  EXPECT_NEAR(f(2, 2), L * L * L / (3 * E * s.Iy_m4) + L / (G * s.shear_area_z_m2), rel * f(2, 2));
  EXPECT_NEAR(f(3, 3), L / (G * s.J_m4), rel * f(3, 3));
  EXPECT_NEAR(f(4, 4), L / (E * s.Iy_m4), rel * f(4, 4));
  EXPECT_NEAR(f(5, 5), L / (E * s.Iz_m4), rel * f(5, 5));
  // Coupling: a tip force along y turns the tip about +z by L^2/(2 E Iz); along z, about -y.
  EXPECT_NEAR(f(1, 5), L * L / (2 * E * s.Iz_m4), rel * f(1, 5));
  EXPECT_NEAR(f(2, 4), -L * L / (2 * E * s.Iy_m4), rel * std::abs(f(2, 4)));
}

TEST(BeamElement, DirectionCosinesAreOrthonormalAndFollowTheReferenceVector) {
  const Eigen::Vector3d xi(0, 0, 0), xj(1, 1, 0), ref(0, 0, 1);
  const Eigen::Matrix3d lam = direction_cosines(xi, xj, ref);
  EXPECT_LT((lam * lam.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(lam.determinant(), 1.0, 1e-15);
  EXPECT_LT((lam.row(0).transpose() - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-15);
  EXPECT_LT((lam.row(1).transpose() - ref).norm(), 1e-15);  // local y lies along the K-plane vector
}

TEST(BeamElement, BadGeometryIsAnError) {
  EXPECT_THROW(direction_cosines({0, 0, 0}, {0, 0, 0}, {0, 0, 1}), ModelError);
  EXPECT_THROW(direction_cosines({0, 0, 0}, {0, 0, 1}, {0, 0, 2}), ModelError);
  EXPECT_THROW(timoshenko_local_stiffness(test_section(), steel(), 0.0), ModelError);
}

TEST(BeamElement, ShearFlexibilityVanishesForLargeShearArea) {
  // With A_s -> infinity the element tends to Euler-Bernoulli: k22 -> 12 EI / L^3.
  SectionProperties s = test_section();
  s.shear_area_y_m2 = 1e12;
  const double L = 0.3, E = steel().youngs_modulus_Pa;
  const Matrix12 k = timoshenko_local_stiffness(s, steel(), L);
  EXPECT_NEAR(k(1, 1), 12 * E * s.Iz_m4 / (L * L * L), 1e-9 * k(1, 1));
  EXPECT_NEAR(k(5, 11), 2 * E * s.Iz_m4 / L, 1e-9 * k(5, 11));
}

}  // namespace
}  // namespace ringtwist::fea
