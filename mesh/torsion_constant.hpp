#pragma once
// Saint-Venant torsion constant of a solid polygonal section by the Prandtl stress function:
//   laplacian(Phi) = -2 in the section, Phi = 0 on its boundary,  J = 2 integral Phi dA.
// Solved with linear triangles on a Delaunay-improved triangulation refined uniformly; J from
// two refinement levels is Richardson-extrapolated (the P1 energy error is O(h^2)).
// Accuracy against the rectangle series: tests/mesh/torsion_constant_test.cpp (about 1e-5
// relative at the default refinement).
#include <vector>

#include "mesh/polygon.hpp"

namespace ringtwist::mesh {

struct TorsionResult {
  double J_m4 = 0.0;                 ///< extrapolated value
  double J_fine_m4 = 0.0;            ///< on the finest mesh
  double estimated_rel_error = 0.0;  ///< |J - J_fine| / J, an error indicator
  int triangles = 0;                 ///< on the finest mesh
};

/// `target_triangles`: the finest mesh has at least this many triangles.
TorsionResult torsion_constant(const std::vector<Point2>& ccw, int target_triangles = 20000);

}  // namespace ringtwist::mesh
