#pragma once
// Line charts, VTK charts rendered off-screen: each curve with its own x and y, drawn as a line
// or as markers (points). Plain data in: the cycle charts (cycle_plots.hpp: pressures, ring
// positions, flows vs crank angle, seed Fig. 84-87) and the deactivated cylinder's pictures
// (the app: pressure traces over the transient, peak pressure vs cycle, net flow vs reference
// angle with the zero-net-flow angle marked, seed Fig. 14-23, 29-31) are made with it.
#include <string>
#include <vector>

#include "viz/image.hpp"

namespace ringtwist::viz {

struct Curve {
  std::string name;          ///< legend entry
  std::vector<double> x, y;  ///< same length
  bool markers = false;      ///< points (a marker each) instead of a line
};

struct LineChart {
  std::string title, x_title, y_title;  ///< axis titles carry the unit, e.g. "pressure [bar]"
  bool log_y = false;                   ///< every y must then be > 0
  std::vector<Curve> curves;
  /// Fixed x range when x_max > x_min (else fitted to the data).
  double x_min = 0.0, x_max = 0.0;
};

struct LineChartOptions {
  int width = 1200, height = 900;
};

/// Throws std::invalid_argument for no curves, an empty curve, x and y of different lengths, or
/// a non-positive value on a log axis.
Image render_line_chart(const LineChart& chart, const LineChartOptions& o = {});

}  // namespace ringtwist::viz
