#pragma once
// Gas-flow area matrices over (F, M) (seed Fig. 80, 81), two views side by side: a 3-D surface
// (the area on the vertical axis and as colour) and a top view (filled cells, the colour bar
// spanning the data range). The force and moment grids are graded (dense near zero load, where
// the ring changes flank), so both views put F and M on grid-index axes: every grid step is
// as wide as the next, and the top view's ticks carry the grid's true values (N, N m).
#include <string>

#include "mesh/area_matrix.hpp"
#include "viz/image.hpp"
#include "viz/text_boxes.hpp"

namespace ringtwist::viz {

enum class Flank { Above, Below };

struct AreaSurfaceOptions {
  int width = 1200, height = 900;
  std::string title;
};

struct AreaSurfaceInfo {
  double colour_min_mm2 = 0.0, colour_max_mm2 = 0.0;  ///< colour bar range
  double data_min_mm2 = 0.0, data_max_mm2 = 0.0;
  std::vector<TextBox> labels;  ///< the 2-D labels (title, top view); the 3-D axes are VTK's
};

Image render_area_surface(const mesh::AreaMatrices& a, Flank which, const AreaSurfaceOptions& o,
                          AreaSurfaceInfo* info = nullptr);

}  // namespace ringtwist::viz
