#pragma once
// Gas-pressure loads on a ring's four faces (SPEC 4.4, 4.5).
//
// The section polygon (absolute radius r, axial z) is split into its faces by the named corners:
// bottom (inner-bottom -> outer-bottom), outer (outer-bottom -> outer-top, split at the liner
// contact point), top (outer-top -> inner-top), inner (inner-top -> inner-bottom, bevels and
// steps included). Pressures:
// - outer face: the land above (p_above) above the contact line, the land below (p_below) under it;
// - inner face: the groove behind the ring (p_behind);
// - top face: linear in arc length from p_above at the outer corner to p_behind at the inner;
// - bottom face: linear from p_below at the outer corner to p_behind at the inner.
// (Gas crossing a flank drops from one volume's pressure to the other's along the face; a face
// pressed flat on a flank carries the same linear distribution in its contact band.)
//
// Resultants over the whole ring (length 2 theta_end at each point's radius):
//   F_z  [N]   axial force, positive up;
//   M    [N m] twisting moment about the centroid, positive when it lifts the outer edge:
//              M = sum (r - r_c) f_z - (z - z_c) f_r;
//   F_r  [N]   net radial force (negative: pushes the ring inward, per whole ring).
// Gauss-Legendre quadrature of order 2 on each edge is exact (cubic integrands).
#include <vector>

#include "mesh/polygon.hpp"

namespace ringtwist::ringgas {

struct RingSectionGeometry {
  std::vector<mesh::Point2> polygon;  ///< (r absolute [m], z [m]) counter-clockwise
  int outer_top = 0, outer_bottom = 0, inner_top = 0, inner_bottom = 0;  ///< vertex indices
  mesh::Point2 liner_contact = mesh::Point2::Zero();
  mesh::Point2 centroid = mesh::Point2::Zero();
  double arc_rad = 0.0;  ///< angle the ring spans (2 theta_end)
};

struct FacePressures {
  double above_Pa = 0.0, below_Pa = 0.0, behind_Pa = 0.0;
};

struct FaceLoads {
  double axial_force_N = 0.0;
  double twisting_moment_Nm = 0.0;
  double radial_force_N = 0.0;
  double top_area_m2 = 0.0;     ///< axial projection of the top face (A1 of Eq. 18)
  double bottom_area_m2 = 0.0;  ///< axial projection of the bottom face (A3 of Eq. 18)
};

FaceLoads face_pressure_loads(const RingSectionGeometry& g, const FacePressures& p);

}  // namespace ringtwist::ringgas
