#include "mesh/torsion_constant.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <map>
#include <stdexcept>

namespace ringtwist::mesh {

namespace {
// J on one triangulation: P1 stiffness, load 2 per unit area, Phi = 0 on boundary nodes
// (nodes of edges that belong to one triangle only).
double solve_prandtl(const Triangulation& t) {
  const int n = static_cast<int>(t.points.size());
  std::map<std::pair<int, int>, int> edge_count;
  for (const auto& tri : t.triangles)
    for (int e = 0; e < 3; ++e) ++edge_count[std::minmax(tri[e], tri[(e + 1) % 3])];
  std::vector<char> boundary(n, 0);
  for (const auto& [edge, count] : edge_count)
    if (count == 1) boundary[edge.first] = boundary[edge.second] = 1;
  std::vector<int> dof(n, -1);
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (!boundary[i]) dof[i] = m++;
  if (m == 0) return 0.0;

  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m);
  for (const auto& tri : t.triangles) {
    const Point2& a = t.points[tri[0]];
    const Point2& b = t.points[tri[1]];
    const Point2& c = t.points[tri[2]];
    const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    // Gradients of the barycentric functions: grad(l_i) = rot90(opposite edge) / (2 area).
    const Point2 e[3] = {c - b, a - c, b - a};
    for (int i = 0; i < 3; ++i) {
      const int di = dof[tri[i]];
      if (di < 0) continue;
      f[di] += 2.0 * area / 3.0;
      for (int j = 0; j < 3; ++j) {
        const int dj = dof[tri[j]];
        if (dj < 0) continue;
        trip.emplace_back(di, dj, e[i].dot(e[j]) / (4.0 * area));
      }
    }
  }
  Eigen::SparseMatrix<double> K(m, m);
  K.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("torsion solver: factorisation failed");
  const Eigen::VectorXd phi = solver.solve(f);
  // J = 2 integral Phi dA = 2 f . phi (f_i = integral of 2 l_i, so f.phi = 2 integral Phi).
  return f.dot(phi);
}
}  // namespace

TorsionResult torsion_constant(const std::vector<Point2>& ccw, int target_triangles) {
  Triangulation coarse = triangulate(ccw);
  while (static_cast<int>(coarse.triangles.size()) * 4 < target_triangles) coarse = refine(coarse);
  const Triangulation fine = refine(coarse);
  const double Jc = solve_prandtl(coarse), Jf = solve_prandtl(fine);
  TorsionResult r;
  r.J_fine_m4 = Jf;
  r.J_m4 = Jf + (Jf - Jc) / 3.0;
  r.estimated_rel_error = std::abs(r.J_m4 - Jf) / r.J_m4;
  r.triangles = static_cast<int>(fine.triangles.size());
  return r;
}

}  // namespace ringtwist::mesh
