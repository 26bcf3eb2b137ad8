#pragma once
// A scalar over a 2-D grid drawn as coloured cells (viridis: perceptually ordered, colour-blind
// safe) with axes, tick labels and a colour bar, in a renderer's own pixels. Used by the engine
// maps (speed x vacuum) and the top view of the area matrices (force x moment), whose grids
// are graded: such an axis is drawn by grid index (every cell as wide as the next) and labelled
// with the grid's true values.
#include <array>
#include <string>
#include <vector>

#include "viz/labels.hpp"
#include "viz/text_boxes.hpp"

class vtkRenderer;

namespace ringtwist::viz {

struct HeatMapSpec {
  std::vector<double> x, y;           ///< grid values, increasing; cells centred on them
  bool x_by_index = false, y_by_index = false;
  std::vector<double> values;         ///< x-major: [i * y.size() + j]; NaN: blank cell
  double lo = 0.0, hi = 1.0;          ///< colour range (hi > lo)
  std::string title, x_title, y_title, bar_title;
  int tick_font = 12, title_font = 14;
};

/// What the heat map drew, in the renderer's pixels from its bottom-left.
struct HeatMapLayout {
  std::array<double, 4> plot{};  ///< x0, y0, x1, y1 of the cells
  double bar_lo = 0.0, bar_hi = 0.0;  ///< the colour bar's range
  double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;  ///< the axes' ranges (index or value)
};

/// The viridis colour of t in [0, 1].
std::array<unsigned char, 3> viridis(double t);

/// Draws into r, which covers width x height pixels. Throws std::invalid_argument for sizes that
/// disagree or an empty grid.
HeatMapLayout draw_heat_map(vtkRenderer* r, int width, int height, const HeatMapSpec& s,
                            LabelSet& labels);

}  // namespace ringtwist::viz
