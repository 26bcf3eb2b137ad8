#include "fea/dof_map.hpp"

#include <cmath>
#include <string>

#include "fea/error.hpp"

namespace ringtwist::fea {

Eigen::Matrix<double, 6, 6> rigid_link_matrix(const Eigen::Vector3d& r) {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Identity();
  // u_s = u_m + theta_m x r = u_m - [r]x theta_m
  A(0, 4) = r.z();
  A(0, 5) = -r.y();
  A(1, 3) = -r.z();
  A(1, 5) = r.x();
  A(2, 3) = r.y();
  A(2, 4) = -r.x();
  return A;
}

DofMap::DofMap(const Model& model) {
  const int nn = model.node_count();
  full_size_ = kDofsPerNode * nn;
  u0_ = Eigen::VectorXd::Zero(full_size_);
  restrained_.assign(full_size_, 0);
  master_of_.resize(nn);
  for (int i = 0; i < nn; ++i) master_of_[i] = i;

  for (const Restraint& r : model.restraints()) {
    const int d = global_dof(r.node, r.dof);
    if (restrained_[d] && u0_[d] != r.value)
      throw ModelError("conflicting restraints on " + describe_global_dof(d) + ": " +
                       std::to_string(u0_[d]) + " and " + std::to_string(r.value));
    restrained_[d] = 1;
    u0_[d] = r.value;
  }
  std::vector<char> is_master(nn, 0);
  for (const RigidLink& l : model.rigid_links()) {
    if (master_of_[l.slave] != l.slave)
      throw ModelError("node " + std::to_string(l.slave) + " is the slave of two rigid links");
    master_of_[l.slave] = l.master;
    is_master[l.master] = 1;
  }
  for (const RigidLink& l : model.rigid_links()) {
    if (master_of_[l.master] != l.master)
      throw ModelError("rigid link: master node " + std::to_string(l.master) +
                       " is itself a slave (chains of rigid links are not supported)");
    for (Dof d : kAllDofs)
      if (restrained_[global_dof(l.slave, d)])
        throw ModelError("restraint on " + describe_global_dof(global_dof(l.slave, d)) +
                         ", a rigid-link slave: restrain its master node " +
                         std::to_string(l.master) + " instead");
  }

  reduced_of_.assign(full_size_, -1);
  for (int n = 0; n < nn; ++n) {
    if (master_of_[n] != n) continue;
    for (int k = 0; k < kDofsPerNode; ++k) {
      const int d = kDofsPerNode * n + k;
      if (restrained_[d]) continue;
      reduced_of_[d] = reduced_size_++;
      full_of_.push_back(d);
    }
  }

  std::vector<Eigen::Triplet<double, int>> trip;
  trip.reserve(full_size_ + 6 * model.rigid_links().size());
  for (int d = 0; d < full_size_; ++d)
    if (reduced_of_[d] >= 0) trip.emplace_back(d, reduced_of_[d], 1.0);

  // Slave rows: u_s = u_m + theta_m x r, theta_s = theta_m, r = x_s - x_m.
  for (const RigidLink& l : model.rigid_links()) {
    const Eigen::Matrix<double, 6, 6> A =
        rigid_link_matrix(model.node(l.slave) - model.node(l.master));
    for (int i = 0; i < 6; ++i) {
      const int ds = kDofsPerNode * l.slave + i;
      for (int j = 0; j < 6; ++j) {
        if (A(i, j) == 0.0) continue;
        const int dm = kDofsPerNode * l.master + j;
        if (reduced_of_[dm] >= 0)
          trip.emplace_back(ds, reduced_of_[dm], A(i, j));
        else
          u0_[ds] += A(i, j) * u0_[dm];
      }
    }
  }
  T_.resize(full_size_, reduced_size_);
  T_.setFromTriplets(trip.begin(), trip.end());
  T_.makeCompressed();
}

}  // namespace ringtwist::fea
