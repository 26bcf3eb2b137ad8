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

/// The loads are linear in the three pressures: precompute the response to each unit pressure
/// once, then combine (the areas are geometric and kept from the first response).
struct FaceLoadResponse {
  FaceLoads above, below, behind;  ///< per 1 Pa
  explicit FaceLoadResponse(const RingSectionGeometry& g)
      : above(face_pressure_loads(g, {1.0, 0.0, 0.0})),
        below(face_pressure_loads(g, {0.0, 1.0, 0.0})),
        behind(face_pressure_loads(g, {0.0, 0.0, 1.0})) {}
  FaceLoadResponse() = default;
  [[nodiscard]] FaceLoads operator()(const FacePressures& p) const {
    FaceLoads f;
    f.axial_force_N = above.axial_force_N * p.above_Pa + below.axial_force_N * p.below_Pa +
                      behind.axial_force_N * p.behind_Pa;
    f.twisting_moment_Nm = above.twisting_moment_Nm * p.above_Pa +
                           below.twisting_moment_Nm * p.below_Pa +
                           behind.twisting_moment_Nm * p.behind_Pa;
    f.radial_force_N = above.radial_force_N * p.above_Pa + below.radial_force_N * p.below_Pa +
                       behind.radial_force_N * p.behind_Pa;
    f.top_area_m2 = above.top_area_m2;
    f.bottom_area_m2 = above.bottom_area_m2;
    return f;
  }
};

}  // namespace ringtwist::ringgas
