#include "viz/plot_2d.hpp"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>

#include <cmath>
#include <numbers>

namespace ringtwist::viz {

namespace {
void add(Canvas& r, vtkPolyData* pd, const Rgb& c, double width) {
  vtkNew<vtkCoordinate> viewport;
  viewport->SetCoordinateSystemToViewport();
  vtkNew<vtkPolyDataMapper2D> m;
  m->SetInputData(pd);
  m->SetTransformCoordinate(viewport);
  vtkNew<vtkActor2D> a;
  a->SetMapper(m);
  a->GetProperty()->SetColor(c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
  if (width > 0) a->GetProperty()->SetLineWidth(static_cast<float>(width));
  r.add(a);
}

// Splits a polyline into dashes of `on` pixels every `on + off`.
std::vector<std::vector<PixelPoint>> dashes(const std::vector<PixelPoint>& p, double on,
                                            double off) {
  std::vector<std::vector<PixelPoint>> out;
  double phase = 0.0;  // distance into the current on+off period
  std::vector<PixelPoint> cur;
  if (!p.empty()) cur.push_back(p.front());
  for (std::size_t i = 1; i < p.size(); ++i) {
    PixelPoint a = p[i - 1];
    const PixelPoint b = p[i];
    double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    while (len > 0.0) {
      const bool drawing = phase < on;
      const double left = drawing ? on - phase : on + off - phase;
      const double step = std::min(left, len);
      const double t = step / len;
      const PixelPoint q{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
      if (drawing) cur.push_back(q);
      phase += step;
      len -= step;
      a = q;
      if (drawing && phase >= on) {
        if (cur.size() >= 2) out.push_back(cur);
        cur.clear();
      }
      if (phase >= on + off) {
        phase = 0.0;
        cur = {a};
      }
    }
  }
  if (cur.size() >= 2) out.push_back(cur);
  return out;
}

void polyline(vtkPolyData* pd, vtkPoints* pts, vtkCellArray* lines,
              const std::vector<PixelPoint>& p) {
  std::vector<vtkIdType> ids;
  for (const PixelPoint& q : p) ids.push_back(pts->InsertNextPoint(q[0], q[1], 0.0));
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  (void)pd;
}
}  // namespace

void Canvas::add(vtkActor2D* a) {
  pending_.emplace_back(a);
}

void Canvas::flush() {
  for (auto it = pending_.rbegin(); it != pending_.rend(); ++it) renderer_->AddActor2D(*it);
  pending_.clear();
}

void fill_cells_px(Canvas& r, const std::vector<std::array<double, 4>>& rects,
                   const std::vector<Rgb>& colours) {
  if (rects.empty()) return;
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  for (std::size_t k = 0; k < rects.size(); ++k) {
    const auto& q = rects[k];
    const vtkIdType ids[4] = {pts->InsertNextPoint(q[0], q[1], 0), pts->InsertNextPoint(q[2], q[1], 0),
                              pts->InsertNextPoint(q[2], q[3], 0), pts->InsertNextPoint(q[0], q[3], 0)};
    polys->InsertNextCell(4, ids);
    rgb->InsertNextTypedTuple(colours[k].data());
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->GetCellData()->SetScalars(rgb);
  vtkNew<vtkCoordinate> viewport;
  viewport->SetCoordinateSystemToViewport();
  vtkNew<vtkPolyDataMapper2D> m;
  m->SetInputData(pd);
  m->SetTransformCoordinate(viewport);
  m->SetColorModeToDirectScalars();
  m->ScalarVisibilityOn();
  m->SetScalarModeToUseCellData();
  vtkNew<vtkActor2D> a;
  a->SetMapper(m);
  r.add(a);
}

void draw_line_px(Canvas& r, const std::vector<PixelPoint>& p, const Rgb& c, double width,
                  bool dashed) {
  if (p.size() < 2) return;
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  if (dashed)
    for (const auto& d : dashes(p, 10.0, 6.0)) polyline(pd, pts, lines, d);
  else
    polyline(pd, pts, lines, p);
  pd->SetPoints(pts);
  pd->SetLines(lines);
  add(r, pd, c, width);
}

void draw_segments_px(Canvas& r, const std::vector<PixelPoint>& ends, const Rgb& c,
                      double width) {
  if (ends.size() < 2) return;
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  for (std::size_t i = 0; i + 1 < ends.size(); i += 2) polyline(pd, pts, lines, {ends[i], ends[i + 1]});
  pd->SetPoints(pts);
  pd->SetLines(lines);
  add(r, pd, c, width);
}

void draw_discs_px(Canvas& r, const std::vector<PixelPoint>& centres, const Rgb& c,
                   double radius) {
  if (centres.empty()) return;
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  constexpr int kSides = 16;
  for (const PixelPoint& q : centres) {
    vtkIdType ids[kSides];
    for (int k = 0; k < kSides; ++k) {
      const double a = 2 * std::numbers::pi * k / kSides;
      ids[k] = pts->InsertNextPoint(q[0] + radius * std::cos(a), q[1] + radius * std::sin(a), 0);
    }
    polys->InsertNextCell(kSides, ids);
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  add(r, pd, c, 0);
}

void fill_rect_px(Canvas& r, double x0, double y0, double x1, double y1, const Rgb& c) {
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[4] = {pts->InsertNextPoint(x0, y0, 0), pts->InsertNextPoint(x1, y0, 0),
                            pts->InsertNextPoint(x1, y1, 0), pts->InsertNextPoint(x0, y1, 0)};
  polys->InsertNextCell(4, ids);
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  add(r, pd, c, 0);
}

}  // namespace ringtwist::viz
