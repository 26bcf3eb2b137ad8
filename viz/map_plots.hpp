#pragma once
// Engine maps as pictures (seed Fig. 32-44): one scalar over speed x manifold vacuum, each grid
// point a cell coloured by its value (viridis, viz/heat_map.hpp), speed and vacuum axes with
// their units, ticks at the grid's points, and a colour bar with the quantity's name and unit. Points
// without a value (failed) are left blank (NaN).
#include <limits>
#include <string>
#include <vector>

#include "viz/image.hpp"
#include "viz/text_boxes.hpp"

namespace ringtwist::viz {

struct MapField {
  std::vector<double> speeds_rpm;    ///< x, increasing
  std::vector<double> vacuums_inHg;  ///< y, increasing
  std::vector<double> values;        ///< speed-major: [i * vacuums + j]; NaN: no value
  std::string title;                 ///< e.g. "blow-by"
  std::string unit;                  ///< e.g. "L/min"
};

struct MapPlotOptions {
  int width = 1200, height = 900;
  /// Colour range; NaN (default): the field's own minimum and maximum. Two maps side by side
  /// share one range so that their colours compare.
  double value_min = std::numeric_limits<double>::quiet_NaN();
  double value_max = std::numeric_limits<double>::quiet_NaN();
};

/// Where things landed, for checking pictures.
struct MapPlotInfo {
  double colour_min = 0.0, colour_max = 0.0;  ///< the colour bar's range
  std::vector<TextBox> labels;
};

/// Throws std::invalid_argument if the sizes disagree or the grid is empty.
Image render_map(const MapField& field, const MapPlotOptions& o = {}, MapPlotInfo* info = nullptr);

}  // namespace ringtwist::viz
