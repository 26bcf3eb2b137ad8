#include "fea/dof.hpp"

namespace ringtwist::fea {

std::string dof_name(Dof d) {
  static const std::array<const char*, 6> names = {"ux", "uy", "uz", "rx", "ry", "rz"};
  return names[static_cast<std::size_t>(d)];
}

std::string describe_global_dof(int global_index) {
  return "node " + std::to_string(global_index / kDofsPerNode) + " " +
         dof_name(static_cast<Dof>(global_index % kDofsPerNode));
}

}  // namespace ringtwist::fea
