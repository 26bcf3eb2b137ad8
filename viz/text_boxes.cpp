#include "viz/text_boxes.hpp"

namespace ringtwist::viz {

namespace {
std::string describe(const PixelBox& b) {
  return "[" + std::to_string(b.x0) + ", " + std::to_string(b.x1) + ") x [" +
         std::to_string(b.y0) + ", " + std::to_string(b.y1) + ")";
}
}  // namespace

std::vector<std::string> label_problems(const std::vector<TextBox>& labels) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const TextBox& a = labels[i];
    if (a.text.empty()) out.push_back("a label at " + describe(a.box) + " has no text");
    if (!a.viewport.contains(a.box))
      out.push_back("label \"" + a.text + "\" at " + describe(a.box) +
                    " is not inside its viewport " + describe(a.viewport));
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      if (a.box.overlaps(labels[j].box))
        out.push_back("labels \"" + a.text + "\" at " + describe(a.box) + " and \"" +
                      labels[j].text + "\" at " + describe(labels[j].box) + " overlap");
  }
  return out;
}

}  // namespace ringtwist::viz
