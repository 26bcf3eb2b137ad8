#pragma once
// Lines, dots and rectangles drawn in a renderer's own pixels (origin at its bottom-left), for
// the charts: what is drawn lands exactly where the layout computed it.
#include <vtkSmartPointer.h>

#include <array>
#include <vector>

#include "viz/palette.hpp"

class vtkActor2D;
class vtkRenderer;

namespace ringtwist::viz {

using PixelPoint = std::array<double, 2>;

/// The drawings of one renderer, in the order they should stack: VTK draws 2-D actors at one
/// depth and keeps the first one drawn where they overlap, so the canvas hands them to the
/// renderer in reverse when it is flushed (or destroyed): what is drawn later lies on top.
class Canvas {
 public:
  explicit Canvas(vtkRenderer* r) : renderer_(r) {}
  ~Canvas() { flush(); }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  void add(vtkActor2D* a);
  void flush();

 private:
  vtkRenderer* renderer_;
  std::vector<vtkSmartPointer<vtkActor2D>> pending_;
};

/// A polyline (dashed: 10 px on, 6 px off).
void draw_line_px(Canvas& r, const std::vector<PixelPoint>& pts, const Rgb& colour,
                  double width, bool dashed = false);
/// Separate segments (grid lines, ticks): pairs of points.
void draw_segments_px(Canvas& r, const std::vector<PixelPoint>& ends, const Rgb& colour,
                      double width);
/// Filled discs of a given radius at each point.
void draw_discs_px(Canvas& r, const std::vector<PixelPoint>& centres, const Rgb& colour,
                   double radius);
/// Cells (axis-aligned rectangles x0, y0, x1, y1), each filled with its colour.
void fill_cells_px(Canvas& r, const std::vector<std::array<double, 4>>& rects,
                   const std::vector<Rgb>& colours);
/// A filled axis-aligned rectangle.
void fill_rect_px(Canvas& r, double x0, double y0, double x1, double y1, const Rgb& colour);

}  // namespace ringtwist::viz
