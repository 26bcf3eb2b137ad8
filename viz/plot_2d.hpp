#pragma once
// Lines, dots and rectangles drawn in a renderer's own pixels (origin at its bottom-left), for
// the charts: what is drawn lands exactly where the layout computed it.
#include <array>
#include <vector>

#include "viz/palette.hpp"

class vtkRenderer;

namespace ringtwist::viz {

using PixelPoint = std::array<double, 2>;

/// A polyline (dashed: 10 px on, 6 px off).
void draw_line_px(vtkRenderer* r, const std::vector<PixelPoint>& pts, const Rgb& colour,
                  double width, bool dashed = false);
/// Separate segments (grid lines, ticks): pairs of points.
void draw_segments_px(vtkRenderer* r, const std::vector<PixelPoint>& ends, const Rgb& colour,
                      double width);
/// Filled discs of a given radius at each point.
void draw_discs_px(vtkRenderer* r, const std::vector<PixelPoint>& centres, const Rgb& colour,
                   double radius);
/// A filled axis-aligned rectangle.
void fill_rect_px(vtkRenderer* r, double x0, double y0, double x1, double y1, const Rgb& colour);

}  // namespace ringtwist::viz
