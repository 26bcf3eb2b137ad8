#include "fea/principal_axes.hpp"

#include <cmath>
#include <numbers>

namespace ringtwist::fea {

double second_moment_about_axis(double I_rr, double I_zz, double I_rz, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  return c * c * I_rr - 2.0 * s * c * I_rz + s * s * I_zz;
}

PrincipalAxes2D principal_axes(double I_rr, double I_zz, double I_rz) {
  PrincipalAxes2D p;
  const double d = I_zz - I_rr;
  if (d == 0.0)
    p.angle_rad = I_rz == 0.0 ? 0.0 : std::copysign(std::numbers::pi / 4.0, I_rz);
  else
    p.angle_rad = 0.5 * std::atan(2.0 * I_rz / d);
  p.I1_m4 = second_moment_about_axis(I_rr, I_zz, I_rz, p.angle_rad);
  p.I2_m4 = second_moment_about_axis(I_rr, I_zz, I_rz, p.angle_rad + std::numbers::pi / 2.0);
  return p;
}

}  // namespace ringtwist::fea
