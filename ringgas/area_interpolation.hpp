#pragma once
// Gas-flow areas of a twisted ring from its area matrices by bilinear interpolation of the four
// neighbouring entries (seed Eq. 45). A load pair outside the grid is clamped to its edge and
// counted, never extrapolated.
#include <atomic>
#include <vector>

#include "mesh/area_matrix.hpp"

namespace ringtwist::ringgas {

struct InterpolatedAreas {
  double above_m2 = 0.0;
  double below_m2 = 0.0;
  /// Face path: the light gap a distorted bore leaves (0 without area_face_m2, a round bore).
  double face_m2 = 0.0;
  bool clamped = false;  ///< F or M was outside the grid
};

class AreaTable {
 public:
  AreaTable() = default;
  /// Throws std::invalid_argument for grids of < 2 points or matrices of the wrong shape.
  explicit AreaTable(mesh::AreaMatrices m);

  [[nodiscard]] InterpolatedAreas lookup(double axial_force_N, double twisting_moment_Nm) const;
  [[nodiscard]] const mesh::AreaMatrices& matrices() const { return m_; }

 private:
  mesh::AreaMatrices m_;
};

/// Bilinear interpolation weights on a monotone grid: index i and fraction t in [0, 1] with
/// value = (1 - t) g[i] + t g[i + 1]; clamped (and flagged) outside.
void bracket(const std::vector<double>& grid, double x, std::size_t& i, double& t, bool& clamped);

}  // namespace ringtwist::ringgas
