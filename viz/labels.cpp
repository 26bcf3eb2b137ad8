#include "viz/labels.hpp"

#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkStdString.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <cmath>

namespace ringtwist::viz {

namespace {
constexpr int kDpi = 72;  // vtkRenderWindow's default: one point is one pixel

void apply(vtkTextProperty* p, const TextStyle& s) {
  p->SetFontSize(s.font_px);
  p->SetFontFamilyToArial();
  p->SetBold(s.bold);
  p->SetColor(s.colour[0], s.colour[1], s.colour[2]);
  p->SetJustification(s.h == Align::Start    ? VTK_TEXT_LEFT
                      : s.h == Align::Centre ? VTK_TEXT_CENTERED
                                             : VTK_TEXT_RIGHT);
  p->SetVerticalJustification(s.v == Align::Start    ? VTK_TEXT_BOTTOM
                              : s.v == Align::Centre ? VTK_TEXT_CENTERED
                                                     : VTK_TEXT_TOP);
  p->SetOrientation(s.angle_deg);
  if (s.background) {
    p->SetBackgroundColor(1.0, 1.0, 1.0);
    p->SetBackgroundOpacity(0.8);
  }
}
}  // namespace

std::array<int, 2> text_extent(const std::string& text, const TextStyle& s) {
  vtkNew<vtkTextProperty> p;
  TextStyle flat = s;
  flat.angle_deg = 0.0;
  apply(p, flat);
  int bb[4] = {0, 0, 0, 0};
  vtkTextRenderer* tr = vtkTextRenderer::GetInstance();
  if (tr == nullptr || !tr->GetBoundingBox(p, vtkStdString(text), bb, kDpi)) return {0, 0};
  return {bb[1] - bb[0] + 1, bb[3] - bb[2] + 1};
}

int fitting_font(const std::string& text, TextStyle s, int max_width_px, int min_px) {
  for (; s.font_px > min_px; --s.font_px)
    if (text_extent(text, s)[0] <= max_width_px) return s.font_px;
  return min_px;
}

vtkTextActor* LabelSet::add(vtkRenderer* r, const std::string& text, double x_px, double y_px,
                            const TextStyle& s) {
  auto t = vtkSmartPointer<vtkTextActor>::New();
  t->SetInput(text.c_str());
  t->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  t->GetPositionCoordinate()->SetValue(x_px, y_px);
  apply(t->GetTextProperty(), s);
  r->AddActor2D(t);
  items_.push_back({t, r, text});
  return t;
}

std::vector<TextBox> LabelSet::boxes(int window_width, int window_height) const {
  std::vector<TextBox> out;
  for (const Item& it : items_) {
    // VTK's box (xmin, xmax, ymin, ymax) is relative to the actor's anchor: add the anchor's
    // display position (pixels from the window's bottom-left).
    double bb[4];
    it.actor->GetBoundingBox(it.renderer, bb);
    const double* anchor = it.actor->GetPositionCoordinate()->GetComputedDoubleDisplayValue(it.renderer);
    bb[0] += anchor[0];
    bb[1] += anchor[0];
    bb[2] += anchor[1];
    bb[3] += anchor[1];
    const double* vp = it.renderer->GetViewport();  // normalised x0, y0, x1, y1
    TextBox b;
    b.text = it.text;
    b.box = {static_cast<int>(std::floor(bb[0])), window_height - static_cast<int>(std::ceil(bb[3])),
             static_cast<int>(std::ceil(bb[1])), window_height - static_cast<int>(std::floor(bb[2]))};
    b.viewport = {static_cast<int>(std::lround(vp[0] * window_width)),
                  window_height - static_cast<int>(std::lround(vp[3] * window_height)),
                  static_cast<int>(std::lround(vp[2] * window_width)),
                  window_height - static_cast<int>(std::lround(vp[1] * window_height))};
    out.push_back(b);
  }
  return out;
}

}  // namespace ringtwist::viz
