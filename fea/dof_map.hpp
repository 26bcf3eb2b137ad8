#pragma once
// The map from the model's full DOFs (6 per node) to the reduced unknowns of the linear
// system: restrained DOFs are eliminated (their prescribed values go to u0) and the DOFs of
// exact-rigid-link slaves are expressed through their master's DOFs.
//
//   u_full = T u_reduced + u0
#include <Eigen/Sparse>
#include <vector>

#include "fea/model.hpp"

namespace ringtwist::fea {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// 6x6 matrix A with [u_s; theta_s] = A [u_m; theta_m] for a slave at offset r = x_s - x_m.
Eigen::Matrix<double, 6, 6> rigid_link_matrix(const Eigen::Vector3d& r);

class DofMap {
 public:
  /// Builds the map. Throws ModelError for conflicting restraints, a slave that is also a
  /// master or is restrained, or a node that is slave of two masters.
  explicit DofMap(const Model& model);

  [[nodiscard]] int full_size() const { return full_size_; }
  [[nodiscard]] int reduced_size() const { return reduced_size_; }
  /// T (full_size x reduced_size).
  [[nodiscard]] const SparseMatrix& T() const { return T_; }
  /// Prescribed part of the full displacement (restraint values and their slave images).
  [[nodiscard]] const Eigen::VectorXd& u0() const { return u0_; }
  /// Reduced index of a full DOF, or -1 if it is restrained or belongs to a slave.
  [[nodiscard]] int reduced_index(int full_dof) const { return reduced_of_[full_dof]; }
  /// The full DOF carried by a reduced unknown.
  [[nodiscard]] int full_index(int reduced) const { return full_of_[reduced]; }
  /// True if the full DOF is restrained.
  [[nodiscard]] bool is_restrained(int full_dof) const { return restrained_[full_dof] != 0; }
  /// Master of a node (itself if it is not a slave).
  [[nodiscard]] int master_of(int node) const { return master_of_[node]; }

  [[nodiscard]] Eigen::VectorXd expand(const Eigen::VectorXd& reduced) const {
    return T_ * reduced + u0_;
  }

 private:
  int full_size_ = 0;
  int reduced_size_ = 0;
  SparseMatrix T_;
  Eigen::VectorXd u0_;
  std::vector<int> reduced_of_;
  std::vector<int> full_of_;
  std::vector<char> restrained_;
  std::vector<int> master_of_;
};

}  // namespace ringtwist::fea
