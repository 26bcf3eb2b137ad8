#pragma once
// Principal axes of a plane cross-section given its second moments about the centroid in
// section coordinates (r, z): I_rr = integral z^2 dA, I_zz = integral r^2 dA,
// I_rz = integral r z dA (the ring's radial and axial coordinates; any 2D pair works).
//
// The second moment about a centroidal axis with direction (cos psi, sin psi) in (r, z) is
//   I(psi) = cos^2(psi) I_rr - 2 sin(psi) cos(psi) I_rz + sin^2(psi) I_zz,
// stationary at tan(2 psi) = 2 I_rz / (I_zz - I_rr).
namespace ringtwist::fea {

struct PrincipalAxes2D {
  double angle_rad = 0.0;  ///< axis 1 angle from the r axis toward z, in (-pi/4, pi/4]
  double I1_m4 = 0.0;      ///< second moment about axis 1 (the one nearest the r axis)
  double I2_m4 = 0.0;      ///< second moment about axis 2 = axis 1 rotated by +pi/2
};

/// Second moment about the centroidal axis at angle psi (see above) [m^4].
double second_moment_about_axis(double I_rr, double I_zz, double I_rz, double psi_rad);

PrincipalAxes2D principal_axes(double I_rr, double I_zz, double I_rz);

}  // namespace ringtwist::fea
