// Principal axes of a plane section (fea/principal_axes.hpp).
#include "fea/principal_axes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ringtwist::fea {
namespace {

// Second-moment tensor of a b x h rectangle whose b side is turned by gamma from the r axis.
void rotated_rectangle(double b, double h, double gamma, double& Irr, double& Izz, double& Irz) {
  const double Iu = b * h * h * h / 12.0;  // about the axis along b
  const double Iv = h * b * b * b / 12.0;  // about the axis along h
  const double c = std::cos(gamma), s = std::sin(gamma);
  // Tensor of integrals [r^2, rz; rz, z^2] = Q diag(int u^2, int v^2) Q^T, u along b.
  const double uu = Iv, vv = Iu;
  Izz = c * c * uu + s * s * vv;
  Irr = s * s * uu + c * c * vv;
  Irz = c * s * (uu - vv);
}

TEST(PrincipalAxes, RecoversTheTurnOfARotatedRectangle) {
  double Irr = 0, Izz = 0, Irz = 0;
  const double gamma = 0.21;
  rotated_rectangle(3.5e-3, 1.5e-3, gamma, Irr, Izz, Irz);
  const PrincipalAxes2D p = principal_axes(Irr, Izz, Irz);
  EXPECT_NEAR(p.angle_rad, gamma, 1e-12);
  EXPECT_NEAR(p.I1_m4, 3.5e-3 * std::pow(1.5e-3, 3) / 12.0, 1e-24);
  EXPECT_NEAR(p.I2_m4, 1.5e-3 * std::pow(3.5e-3, 3) / 12.0, 1e-24);
}

TEST(PrincipalAxes, PrincipalMomentsAreStationaryAndConserveTheTrace) {
  const double Irr = 2.0, Izz = 5.0, Irz = 0.8;
  const PrincipalAxes2D p = principal_axes(Irr, Izz, Irz);
  const double h = 1e-6;
  const double d = (second_moment_about_axis(Irr, Izz, Irz, p.angle_rad + h) -
                    second_moment_about_axis(Irr, Izz, Irz, p.angle_rad - h)) /
                   (2 * h);
  EXPECT_NEAR(d, 0.0, 1e-8);
  EXPECT_NEAR(p.I1_m4 + p.I2_m4, Irr + Izz, 1e-14);
  EXPECT_NEAR(p.I1_m4 * p.I2_m4, Irr * Izz - Irz * Irz, 1e-12);
}

TEST(PrincipalAxes, SymmetricSectionIsNotTurned) {
  const PrincipalAxes2D p = principal_axes(1.0, 3.0, 0.0);
  EXPECT_EQ(p.angle_rad, 0.0);
  EXPECT_EQ(p.I1_m4, 1.0);
}

}  // namespace
}  // namespace ringtwist::fea
