#pragma once
// Degrees of freedom of a 3D frame node.
//
// Every node carries six DOFs in the GLOBAL frame: three translations [m] and three
// small rotations [rad] (right-hand rule about the global axes). The global DOF index of
// (node n, dof d) is 6 n + d.
#include <array>
#include <string>

namespace ringtwist::fea {

enum class Dof : int { Ux = 0, Uy = 1, Uz = 2, Rx = 3, Ry = 4, Rz = 5 };

inline constexpr int kDofsPerNode = 6;

inline constexpr std::array<Dof, 6> kAllDofs = {Dof::Ux, Dof::Uy, Dof::Uz,
                                                Dof::Rx, Dof::Ry, Dof::Rz};

/// Global DOF index of (node, dof).
inline constexpr int global_dof(int node, Dof d) {
  return kDofsPerNode * node + static_cast<int>(d);
}

/// "ux", "uy", "uz", "rx", "ry", "rz".
std::string dof_name(Dof d);

/// "node 12 uz" for a global DOF index.
std::string describe_global_dof(int global_index);

}  // namespace ringtwist::fea
