#pragma once
// Direct-stiffness assembly (seed Eq. 47): element matrices T^T k T summed into the global
// stiffness, and the kinematics of a spring point.
#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "fea/dof_map.hpp"
#include "fea/model.hpp"

namespace ringtwist::fea {

/// Full (6n x 6n) stiffness of all beams [N/m, N, N m], both triangles stored.
SparseMatrix assemble_beam_stiffness(const Model& model);

/// Row b (length 6, on the spring's node DOFs) with penetration = b . u_node - gap:
/// b = [n, offset x n] (since n . (theta x r) = (r x n) . theta).
Eigen::Matrix<double, 6, 1> spring_kinematic_row(const Spring& s);

/// Penetration [m] of spring s for the full displacement vector u.
double spring_penetration(const Spring& s, const Eigen::VectorXd& u_full);

/// Element end forces in LOCAL axes (seed S1..S12, Fig. 74) for full displacements u:
/// S = k_local * T * u_element. [N, N m]
Eigen::Matrix<double, 12, 1> beam_end_forces_local(const Model& model, int beam,
                                                   const Eigen::VectorXd& u_full);

}  // namespace ringtwist::fea
