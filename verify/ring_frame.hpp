#pragma once
// Rings made of straight beams between centroid nodes on a circle of radius R in the global
// x-y plane (z = cylinder axis), for the closed-form ring problems of SPEC 6.2-6.5.
//
// Section coordinates: r radial (outward), z axial. Each beam is oriented along the section's
// principal axes (fea/principal_axes.hpp): its reference vector is principal axis 1,
// cos(alpha) e_r + sin(alpha) e_z at the element's mid angle, so local Iy = I1, Iz = I2.
#include <Eigen/Dense>
#include <vector>

#include "fea/model.hpp"

namespace ringtwist::verify {

/// Section of a ring in (r, z) coordinates about its centroid.
struct RingSection {
  double area_m2 = 0.0;
  double I_rr_m4 = 0.0;  ///< integral z^2 dA: out-of-plane bending and ring twist
  double I_zz_m4 = 0.0;  ///< integral r^2 dA: in-plane bending
  double I_rz_m4 = 0.0;  ///< integral r z dA (0 for a symmetric section)
  double J_m4 = 0.0;
  double shear_area_r_m2 = 0.0;  ///< for shear force along e_r (in-plane)
  double shear_area_z_m2 = 0.0;  ///< for shear force along e_z (out of plane)

  /// Solid rectangle: radial width b, axial height h; J by the Saint-Venant series,
  /// shear areas 5/6 A.
  static RingSection rectangle(double radial_width_m, double height_m);
};

/// Saint-Venant torsion constant of a solid rectangle (series, converged to round-off).
double rectangle_torsion_constant(double side_a_m, double side_b_m);

struct RingFrame {
  fea::Model model;
  std::vector<double> theta_rad;  ///< angle of each node (node i at theta_rad[i])
  double radius_m = 0.0;

  [[nodiscard]] Eigen::Vector3d e_r(int node) const;
  [[nodiscard]] Eigen::Vector3d e_theta(int node) const;
};

/// Closed N-gon: nodes at theta_i = 2 pi i / N, beams i -> i+1 (mod N).
RingFrame closed_ring(double radius_m, int elements, const RingSection& s, const fea::Material& m);

/// Half of a split ring: nodes at theta_i = pi i / M, i = 0..M, beams i -> i+1.
RingFrame half_ring(double radius_m, int elements, const RingSection& s, const fea::Material& m);

/// The six statically determinate restraints of a closed ring that react to no
/// self-equilibrated load symmetric about the x and y axes: tangential translation at
/// theta = 0, pi/2, pi and axial translation at the same three nodes. N must be a multiple of 4.
void restrain_closed_ring_rigid_modes(RingFrame& ring);

}  // namespace ringtwist::verify
