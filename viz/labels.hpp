#pragma once
// Text that knows where it landed: every label of a picture goes through a LabelSet, which
// measures text before it is placed (so that layouts can make room for it) and reads VTK's
// own bounding box of each text actor after rendering (viz/text_boxes.hpp checks them).
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

#include "viz/scene_helpers.hpp"
#include "viz/text_boxes.hpp"

class vtkRenderer;
class vtkTextActor;

namespace ringtwist::viz {

enum class Align { Start, Centre, End };  ///< horizontally left / centre / right, vertically bottom / centre / top

struct TextStyle {
  int font_px = 14;
  bool bold = false;
  Align h = Align::Start, v = Align::Start;
  double angle_deg = 0.0;  ///< 90: reading upwards
  Colour colour = kText;
  bool background = false;  ///< a white box behind the text (over drawings)
};

/// Width and height [px] of a text as a text actor draws it (unrotated).
std::array<int, 2> text_extent(const std::string& text, const TextStyle& s);

/// The largest font size <= s.font_px (and >= min_px) at which the text is at most max_width_px
/// wide; min_px if none is.
int fitting_font(const std::string& text, TextStyle s, int max_width_px, int min_px = 9);

class LabelSet {
 public:
  /// A text actor in renderer r, anchored at (x, y) pixels from the renderer's bottom-left.
  vtkTextActor* add(vtkRenderer* r, const std::string& text, double x_px, double y_px,
                    const TextStyle& s);
  /// After rendering: each label's box as VTK computes it and its renderer's box, in pixels
  /// from the window's top-left. window_height: of the render window.
  [[nodiscard]] std::vector<TextBox> boxes(int window_width, int window_height) const;

 private:
  struct Item {
    vtkSmartPointer<vtkTextActor> actor;
    vtkRenderer* renderer;
    std::string text;
  };
  std::vector<Item> items_;
};

}  // namespace ringtwist::viz
