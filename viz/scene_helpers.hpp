#pragma once
// Small builders shared by the pictures: filled polygons, lines, points and text in a renderer.
#include <array>
#include <string>
#include <vector>

#include "mesh/polygon.hpp"

class vtkRenderer;
class vtkPolyData;

namespace ringtwist::viz {

using Colour = std::array<double, 3>;

inline constexpr Colour kSteel{0.55, 0.60, 0.68};
inline constexpr Colour kPiston{0.80, 0.76, 0.66};
inline constexpr Colour kLiner{0.35, 0.35, 0.38};
inline constexpr Colour kOutline{0.08, 0.08, 0.10};
inline constexpr Colour kContact{0.85, 0.10, 0.10};
inline constexpr Colour kText{0.05, 0.05, 0.05};

/// A filled polygon (any simple polygon, triangulated) at depth z (larger is in front).
void add_filled_polygon(vtkRenderer* r, const std::vector<mesh::Point2>& ccw, const Colour& c,
                        double z = 0.0);
/// A polyline (closed if `closed`).
void add_polyline(vtkRenderer* r, const std::vector<mesh::Point2>& pts, const Colour& c,
                  double width, bool closed, double z = 0.1);
/// Dots of a given pixel size.
void add_points(vtkRenderer* r, const std::vector<mesh::Point2>& pts, const Colour& c,
                double size_px, double z = 0.2);
/// Text at normalised viewport coordinates (0..1 from the bottom-left of the renderer).
void add_text(vtkRenderer* r, const std::string& text, double x, double y, int font_px,
              const Colour& c = kText, bool bold = false, bool centred = false);

/// A surface coloured by its point scalars on a blue-to-red scale over [lo, hi], with a colour
/// bar titled `bar_title` at the right edge spanning exactly that range. Returns the range the
/// lookup table (and so the colour bar) ended up with.
std::array<double, 2> add_coloured_surface(vtkRenderer* r, vtkPolyData* surface, double lo,
                                           double hi, const std::string& bar_title, bool edges);

}  // namespace ringtwist::viz
