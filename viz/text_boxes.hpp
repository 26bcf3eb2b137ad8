#pragma once
// Where a picture's labels landed, for checking that an engineer can read them: every label's
// box (measured by VTK after rendering) must lie inside the box of the viewport (panel) it
// belongs to, and no two labels may overlap. VTK-free: the command line and the tests use it.
#include <string>
#include <vector>

namespace ringtwist::viz {

/// A rectangle in pixels from the picture's top-left corner; x1, y1 exclusive.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] bool contains(const PixelBox& b) const {
    return b.x0 >= x0 && b.y0 >= y0 && b.x1 <= x1 && b.y1 <= y1;
  }
  [[nodiscard]] bool overlaps(const PixelBox& b) const {
    return b.x0 < x1 && x0 < b.x1 && b.y0 < y1 && y0 < b.y1;
  }
};

/// One label: its text, its box and the box of its viewport.
struct TextBox {
  std::string text;
  PixelBox box, viewport;
};

/// What is wrong with a picture's labels, one sentence each naming the labels (empty: nothing):
/// a label not inside its viewport, two labels that overlap, a label with no text.
std::vector<std::string> label_problems(const std::vector<TextBox>& labels);

}  // namespace ringtwist::viz
