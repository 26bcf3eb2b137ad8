#pragma once
// Straight two-node 3D Timoshenko beam element (seed Eq. 48-83, SPEC 3.1).
//
// Local frame: x from node I to node J; y and z are the section's principal axes. The local
// y axis is the component of a reference vector v perpendicular to x (v and x span the
// seed's K-plane, Fig. 73): z = (x cross v)/|x cross v|, y = z cross x.
//
// Local DOF order (per node: ux uy uz rx ry rz), node I then node J:
//   0..5 = node I, 6..11 = node J  (the seed's S1..S12 with 0-based indices).
//
// Stiffness (derived; the seed's printed Eq. 80-83 is OCR-damaged):
//   axial   k(0,0)  = EA/L                     (Eq. 50)
//   torsion k(3,3)  = GJ/L                     (Eq. 54)
//   bending in x-y (v, rz), phi_y = 12 E Iz / (G A_sy L^2)       (Eq. 60)
//     k(1,1) = 12EIz/((1+phi_y)L^3)   k(1,5) = 6EIz/((1+phi_y)L^2)             (Eq. 63, 64)
//     k(5,5) = (4+phi_y)EIz/((1+phi_y)L)   k(5,11) = (2-phi_y)EIz/((1+phi_y)L) (Eq. 73, 75)
//   bending in x-z (w, ry), phi_z = 12 E Iy / (G A_sz L^2), same block with the signs of
//     the 1-5 / 7-11 couplings mirrored (a positive ry lowers w).
// Exact for a uniform straight beam with end loads (one element reproduces
// delta = PL^3/(3EI) + PL/(G A_s) of a cantilever).
#include <Eigen/Dense>

#include "fea/material.hpp"
#include "fea/section_properties.hpp"

namespace ringtwist::fea {

using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Vector12 = Eigen::Matrix<double, 12, 1>;

/// The 12x12 local stiffness [N/m, N, N m] of a beam of length L [m].
Matrix12 timoshenko_local_stiffness(const SectionProperties& s, const Material& m, double length_m);

/// Direction-cosine matrix lambda (Eq. 46): rows are the local x, y, z unit vectors in global
/// coordinates, so u_local = lambda * u_global. Throws ModelError if the element has zero
/// length or the reference vector is (nearly) parallel to the element axis.
Eigen::Matrix3d direction_cosines(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj,
                                  const Eigen::Vector3d& reference);

/// Block-diagonal 12x12 transformation T = diag(lambda, lambda, lambda, lambda).
Matrix12 element_transformation(const Eigen::Matrix3d& lambda);

/// Global 12x12 stiffness T^T k T of the element between points xi and xj.
Matrix12 global_beam_stiffness(const SectionProperties& s, const Material& m,
                               const Eigen::Vector3d& xi, const Eigen::Vector3d& xj,
                               const Eigen::Vector3d& reference);

}  // namespace ringtwist::fea
