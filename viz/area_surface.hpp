#pragma once
// Gas-flow area matrices as 3D surfaces over (F, M) (seed Fig. 80, 81): the area on the
// vertical axis and as colour, with labelled axes in the user's units (N, N m, mm^2) and a colour
// bar spanning the data range.
#include <string>

#include "mesh/area_matrix.hpp"
#include "viz/image.hpp"

namespace ringtwist::viz {

enum class Flank { Above, Below };

struct AreaSurfaceOptions {
  int width = 1200, height = 900;
  std::string title;
};

struct AreaSurfaceInfo {
  double colour_min_mm2 = 0.0, colour_max_mm2 = 0.0;  ///< colour bar range
  double data_min_mm2 = 0.0, data_max_mm2 = 0.0;
};

Image render_area_surface(const mesh::AreaMatrices& a, Flank which, const AreaSurfaceOptions& o,
                          AreaSurfaceInfo* info = nullptr);

}  // namespace ringtwist::viz
