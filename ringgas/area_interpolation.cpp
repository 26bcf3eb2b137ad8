#include "ringgas/area_interpolation.hpp"

#include <algorithm>
#include <stdexcept>

namespace ringtwist::ringgas {

void bracket(const std::vector<double>& g, double x, std::size_t& i, double& t, bool& clamped) {
  if (x <= g.front()) {
    clamped = clamped || x < g.front();
    i = 0;
    t = 0.0;
    return;
  }
  if (x >= g.back()) {
    clamped = clamped || x > g.back();
    i = g.size() - 2;
    t = 1.0;
    return;
  }
  i = static_cast<std::size_t>(std::upper_bound(g.begin(), g.end(), x) - g.begin()) - 1;
  t = (x - g[i]) / (g[i + 1] - g[i]);
}

AreaTable::AreaTable(mesh::AreaMatrices m) : m_(std::move(m)) {
  const std::size_t nf = m_.axial_force_N.size(), nm = m_.twisting_moment_Nm.size();
  if (nf < 2 || nm < 2)
    throw std::invalid_argument("area matrices need at least 2 x 2 grid points");
  // Matrices built without the face path (a round bore) have an empty area_face_m2.
  for (const auto* a : {&m_.area_above_m2, &m_.area_below_m2, &m_.area_face_m2}) {
    if (a == &m_.area_face_m2 && a->empty()) continue;
    if (a->size() != nf)
      throw std::invalid_argument("area matrix rows do not match the force grid");
    for (const auto& row : *a)
      if (row.size() != nm)
        throw std::invalid_argument("area matrix columns do not match the moment grid");
  }
}

InterpolatedAreas AreaTable::lookup(double F, double M) const {
  InterpolatedAreas out;
  std::size_t i = 0, j = 0;
  double u = 0, v = 0;
  bracket(m_.axial_force_N, F, i, u, out.clamped);
  bracket(m_.twisting_moment_Nm, M, j, v, out.clamped);
  auto interp = [&](const std::vector<std::vector<double>>& A) {  // Eq. 45
    return A[i][j] * (1 - u) * (1 - v) + A[i + 1][j] * u * (1 - v) + A[i + 1][j + 1] * u * v +
           A[i][j + 1] * (1 - u) * v;
  };
  out.above_m2 = interp(m_.area_above_m2);
  out.below_m2 = interp(m_.area_below_m2);
  if (!m_.area_face_m2.empty()) out.face_m2 = interp(m_.area_face_m2);
  return out;
}

}  // namespace ringtwist::ringgas
