#include "fea/assembly.hpp"

#include <vector>

#include "fea/beam_element.hpp"

namespace ringtwist::fea {

SparseMatrix assemble_beam_stiffness(const Model& model) {
  std::vector<Eigen::Triplet<double, int>> trip;
  trip.reserve(144 * model.beams().size());
  for (const Beam& b : model.beams()) {
    const Matrix12 k = global_beam_stiffness(b.section, b.material, model.node(b.node_i),
                                             model.node(b.node_j), b.reference);
    const int base[2] = {kDofsPerNode * b.node_i, kDofsPerNode * b.node_j};
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j)
        if (k(i, j) != 0.0) trip.emplace_back(base[i / 6] + i % 6, base[j / 6] + j % 6, k(i, j));
  }
  SparseMatrix K(model.dof_count(), model.dof_count());
  K.setFromTriplets(trip.begin(), trip.end());
  K.makeCompressed();
  return K;
}

Eigen::Matrix<double, 6, 1> spring_kinematic_row(const Spring& s) {
  Eigen::Matrix<double, 6, 1> b;
  if (s.rotational)
    b << Eigen::Vector3d::Zero(), s.direction;
  else
    b << s.direction, s.offset_m.cross(s.direction);
  return b;
}

double spring_penetration(const Spring& s, const Eigen::VectorXd& u_full) {
  return spring_kinematic_row(s).dot(u_full.segment<6>(kDofsPerNode * s.node)) - s.gap_m;
}

Eigen::Matrix<double, 12, 1> beam_end_forces_local(const Model& model, int beam,
                                                   const Eigen::VectorXd& u_full) {
  const Beam& b = model.beams().at(beam);
  const Eigen::Vector3d& xi = model.node(b.node_i);
  const Eigen::Vector3d& xj = model.node(b.node_j);
  const Matrix12 T = element_transformation(direction_cosines(xi, xj, b.reference));
  Vector12 ue;
  ue << u_full.segment<6>(kDofsPerNode * b.node_i), u_full.segment<6>(kDofsPerNode * b.node_j);
  return timoshenko_local_stiffness(b.section, b.material, (xj - xi).norm()) * (T * ue);
}

}  // namespace ringtwist::fea
