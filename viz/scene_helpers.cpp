#include "viz/scene_helpers.hpp"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace ringtwist::viz {

namespace {
vtkNew<vtkPoints> to_points(const std::vector<mesh::Point2>& p, double z) {
  vtkNew<vtkPoints> pts;
  for (const mesh::Point2& q : p) pts->InsertNextPoint(q.x(), q.y(), z);
  return pts;
}

void add_actor(vtkRenderer* r, vtkPolyData* pd, const Colour& c, double line_width,
               double point_size) {
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputData(pd);
  vtkNew<vtkActor> a;
  a->SetMapper(m);
  a->GetProperty()->SetColor(c[0], c[1], c[2]);
  a->GetProperty()->SetLighting(false);  // flat colours: pictures read like drawings
  if (line_width > 0) a->GetProperty()->SetLineWidth(static_cast<float>(line_width));
  if (point_size > 0) {
    a->GetProperty()->SetPointSize(static_cast<float>(point_size));
    a->GetProperty()->SetRenderPointsAsSpheres(true);
  }
  r->AddActor(a);
}
}  // namespace

void add_filled_polygon(vtkRenderer* r, const std::vector<mesh::Point2>& ccw, const Colour& c,
                        double z) {
  const mesh::Triangulation t = mesh::triangulate(ccw);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(to_points(t.points, z));
  vtkNew<vtkCellArray> tris;
  for (const auto& tri : t.triangles) {
    const vtkIdType ids[3] = {tri[0], tri[1], tri[2]};
    tris->InsertNextCell(3, ids);
  }
  pd->SetPolys(tris);
  add_actor(r, pd, c, 0, 0);
}

void add_polyline(vtkRenderer* r, const std::vector<mesh::Point2>& p, const Colour& c, double width,
                  bool closed, double z) {
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(to_points(p, z));
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> ids;
  for (std::size_t i = 0; i < p.size(); ++i) ids.push_back(static_cast<vtkIdType>(i));
  if (closed && !p.empty()) ids.push_back(0);
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  pd->SetLines(lines);
  add_actor(r, pd, c, width, 0);
}

void add_points(vtkRenderer* r, const std::vector<mesh::Point2>& p, const Colour& c, double size_px,
                double z) {
  if (p.empty()) return;
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(to_points(p, z));
  vtkNew<vtkCellArray> verts;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const vtkIdType id = static_cast<vtkIdType>(i);
    verts->InsertNextCell(1, &id);
  }
  pd->SetVerts(verts);
  add_actor(r, pd, c, 0, size_px);
}

void add_text(vtkRenderer* r, const std::string& text, double x, double y, int font_px,
              const Colour& c, bool bold, bool centred) {
  vtkNew<vtkTextActor> t;
  t->SetInput(text.c_str());
  t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  t->GetPositionCoordinate()->SetValue(x, y);
  vtkTextProperty* p = t->GetTextProperty();
  p->SetFontSize(font_px);
  p->SetColor(c[0], c[1], c[2]);
  p->SetBold(bold);
  p->SetFontFamilyToArial();
  if (centred) p->SetJustificationToCentered();
  p->SetBackgroundColor(1.0, 1.0, 1.0);  // legible over any fill
  p->SetBackgroundOpacity(0.75);
  r->AddActor2D(t);
}

std::array<double, 2> add_coloured_surface(vtkRenderer* r, vtkPolyData* surface, double lo,
                                           double hi, const std::string& bar_title, bool edges) {
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);  // blue (low) to red (high)
  lut->SetTableRange(lo, hi);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(lo, hi);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  if (edges) {
    actor->GetProperty()->EdgeVisibilityOn();
    actor->GetProperty()->SetEdgeColor(0.2, 0.2, 0.2);
    actor->GetProperty()->SetLineWidth(0.5);
  }
  r->AddActor(actor);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle(bar_title.c_str());
  bar->SetNumberOfLabels(5);
  bar->GetTitleTextProperty()->SetColor(0, 0, 0);
  bar->GetLabelTextProperty()->SetColor(0, 0, 0);
  bar->SetPosition(0.87, 0.1);
  bar->SetWidth(0.1);
  bar->SetHeight(0.8);
  r->AddActor2D(bar);
  const double* range = bar->GetLookupTable()->GetRange();
  return {range[0], range[1]};
}

}  // namespace ringtwist::viz
