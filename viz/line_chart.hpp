#pragma once
// Line charts drawn off-screen: one or more panels stacked over a shared x axis, each curve with
// its own x and y, drawn as a line or as markers. Plain data in: the cycle charts
// (cycle_plots.hpp: pressures, ring positions, flows vs crank angle, seed Fig. 84-87), the
// deactivated cylinder's pictures (the app: seed Fig. 14-23, 29-31) and the optimiser's
// convergence are made with it.
//
// Conventions (docs/pictures.md): every axis spans exactly its data (or the fixed x range given),
// ticks at round numbers inside it; the legend sits right of its panel, never over a curve;
// colours from viz/palette.hpp, no two curves of a panel alike; vertical marks (the dead
// centres) across every panel, labelled above the top one; every label measured and placed so
// that none overlaps another or leaves its panel (LineChartInfo reports where they landed).
#include <array>
#include <string>
#include <vector>

#include "viz/image.hpp"
#include "viz/text_boxes.hpp"

namespace ringtwist::viz {

struct Curve {
  std::string name;          ///< legend entry
  std::vector<double> x, y;  ///< same length
  bool markers = false;      ///< points (a marker each) instead of a line
  double width_px = 2.0;     ///< line width (curves that coincide: wider first, drawn nested)
  /// The palette entry (viz/palette.hpp) to draw with; -1: the curve's place in its panel. A
  /// marker series may take its line's entry (the zero crossing of a speed's curve).
  int style = -1;
};

/// A panel below the first one (the first one is the chart's own curves).
struct ChartPanel {
  std::string title, y_title;
  bool log_y = false;
  std::vector<Curve> curves;
};

/// A vertical line at x across every panel, labelled above the top panel (e.g. "firing TDC").
struct XMark {
  double x = 0.0;
  std::string label;
};

struct LineChart {
  std::string title, x_title, y_title;  ///< axis titles carry the unit, e.g. "pressure [bar]"
  bool log_y = false;                   ///< every y must then be > 0
  std::vector<Curve> curves;            ///< the first panel's curves
  std::string panel_title;              ///< the first panel's title (optional)
  /// Fixed x range when x_max > x_min (else fitted to the data).
  double x_min = 0.0, x_max = 0.0;
  /// Ticks at multiples of this step when > 0 (crank angles: 90 deg), else round numbers
  /// (whole numbers when every x is one: cycles, evaluations).
  double x_tick_step = 0.0;
  std::vector<ChartPanel> more_panels;  ///< stacked below the first, sharing its x axis
  std::vector<XMark> x_marks;
};

struct LineChartOptions {
  int width = 1200, height = 900;
};

/// Where things landed, for checking pictures.
struct LineChartInfo {
  struct Panel {
    double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;                      ///< the axes' ranges
    double data_x_lo = 0, data_x_hi = 0, data_y_lo = 0, data_y_hi = 0;  ///< the curves' ranges
    PixelBox plot;                                                      ///< the plot area
    std::vector<std::array<unsigned char, 3>> colours;                  ///< per curve
    std::vector<char> dashed;                                           ///< per curve
    std::vector<char> markers;                                          ///< per curve
  };
  std::vector<Panel> panels;
  std::vector<TextBox> labels;  ///< every text of the picture (viz/text_boxes.hpp)
};

/// Throws std::invalid_argument for a panel without curves, an empty curve, x and y of
/// different lengths, a value that is not finite, a non-positive value on a log axis, a
/// panel with more than 16 curves, or two curves of a panel drawn alike (the same style and
/// both lines or both markers).
Image render_line_chart(const LineChart& chart, const LineChartOptions& o = {},
                        LineChartInfo* info = nullptr);

}  // namespace ringtwist::viz
