#include "viz/area_surface.hpp"

#include "viz/offscreen_renderer.hpp"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeAxesActor.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkActor.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

#include "viz/heat_map.hpp"
#include "viz/labels.hpp"

namespace ringtwist::viz {

namespace {
// The surface on grid-index axes in a unit box (x: F index, y: M index, z: area), coloured
// with the same viridis as the top view.
void add_surface(vtkRenderer* ren, const std::vector<std::vector<double>>& A_mm2, double amin,
                 double amax, const std::string& z_title, int font_px) {
  const std::size_t nf = A_mm2.size(), nm = A_mm2.front().size();
  const double span = amax > amin ? amax - amin : 1.0;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> val;
  for (std::size_t i = 0; i < nf; ++i)
    for (std::size_t j = 0; j < nm; ++j) {
      pts->InsertNextPoint(nf > 1 ? static_cast<double>(i) / static_cast<double>(nf - 1) : 0.5,
                           nm > 1 ? static_cast<double>(j) / static_cast<double>(nm - 1) : 0.5,
                           0.6 * (A_mm2[i][j] - amin) / span);
      val->InsertNextValue(A_mm2[i][j]);
    }
  vtkNew<vtkCellArray> quads;
  for (std::size_t i = 0; i + 1 < nf; ++i)
    for (std::size_t j = 0; j + 1 < nm; ++j) {
      const auto p = static_cast<vtkIdType>(i * nm + j), n = static_cast<vtkIdType>(nm);
      const vtkIdType q[4] = {p, p + n, p + n + 1, p + 1};
      quads->InsertNextCell(4, q);
    }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  pd->GetPointData()->SetScalars(val);
  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(256);
  for (int k = 0; k < 256; ++k) {
    const auto c = viridis(k / 255.0);
    lut->SetTableValue(k, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
  }
  lut->SetTableRange(amin, amax > amin ? amax : amin + 1e-12);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(lut->GetRange());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.25, 0.25, 0.25);
  actor->GetProperty()->SetLineWidth(0.5);
  ren->AddActor(actor);
  vtkNew<vtkCubeAxesActor> axes;
  axes->SetBounds(0, 1, 0, 1, 0, 0.6);
  axes->SetZAxisRange(amin, amin + span);
  axes->SetXTitle("F (grid index)");
  axes->SetYTitle("M (grid index)");
  axes->SetZTitle(z_title.c_str());
  // The shape only: index numbers would read as forces, and the area's scale is the colour bar
  // shared with the top view (the 3-D axes' own labels crowd in a half-width view).
  axes->XAxisLabelVisibilityOff();
  axes->YAxisLabelVisibilityOff();
  axes->ZAxisLabelVisibilityOff();
  axes->SetCamera(ren->GetActiveCamera());
  axes->SetFlyModeToOuterEdges();
  axes->SetScreenSize(font_px);
  axes->SetLabelOffset(font_px);
  axes->SetTitleOffset(1.5 * font_px);
  for (int k = 0; k < 3; ++k) {
    axes->GetTitleTextProperty(k)->SetColor(0, 0, 0);
    axes->GetLabelTextProperty(k)->SetColor(0, 0, 0);
  }
  axes->GetXAxesLinesProperty()->SetColor(0, 0, 0);
  axes->GetYAxesLinesProperty()->SetColor(0, 0, 0);
  axes->GetZAxesLinesProperty()->SetColor(0, 0, 0);
  ren->AddActor(axes);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0.5, 0.5, 0.25);
  cam->SetPosition(2.3, -1.6, 1.9);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCamera();
  cam->Zoom(0.95);
}
}  // namespace

Image render_area_surface(const mesh::AreaMatrices& a, Flank which, const AreaSurfaceOptions& o,
                          AreaSurfaceInfo* info) {
  const auto& A = which == Flank::Above ? a.area_above_m2 : a.area_below_m2;
  const std::size_t nf = a.axial_force_N.size(), nm = a.twisting_moment_Nm.size();
  if (nf == 0 || nm == 0 || A.size() != nf || A.front().size() != nm)
    throw std::invalid_argument("area surface: the matrix does not match its grid");
  std::vector<std::vector<double>> mm2(nf, std::vector<double>(nm));
  std::vector<double> flat;
  double amin = 1e300, amax = -1e300;
  for (std::size_t i = 0; i < nf; ++i)
    for (std::size_t j = 0; j < nm; ++j) {
      mm2[i][j] = A[i][j] * 1e6;
      flat.push_back(mm2[i][j]);
      amin = std::min(amin, mm2[i][j]);
      amax = std::max(amax, mm2[i][j]);
    }
  const std::string label = which == Flank::Above ? "area above [mm^2]" : "area below [mm^2]";
  const std::string title =
      o.title.empty() ? std::string(which == Flank::Above ? "gas-flow area above the ring"
                                                          : "gas-flow area below the ring")
                      : o.title;
  OffscreenRenderer win(o.width, o.height);
  LabelSet labels;
  TextStyle ts{std::max(14, o.height / 40), true, Align::Centre, Align::Centre};
  ts.font_px = fitting_font(title, ts, o.width - 20, 10);
  const int title_h = text_extent("Ag", ts)[1] + 16;
  const double tf = static_cast<double>(title_h) / o.height;
  vtkRenderer* head = win.add_viewport(0, 1 - tf, 1, 1);
  labels.add(head, title, 0.5 * o.width, 0.5 * title_h, ts);
  const double split = 0.45;
  vtkRenderer* left = win.add_viewport(0, 0, split, 1 - tf);
  add_surface(left, mm2, amin, amax, label, std::max(11, o.height / 75));
  {
    const int lw = static_cast<int>(std::lround(split * o.width));
    const std::string note = "3-D view: F and M by grid index as in the top view; area as its colours";
    TextStyle ns{std::max(11, o.height / 70), false, Align::Start, Align::Start};
    ns.font_px = fitting_font(note, ns, lw - 12, 8);
    labels.add(left, note, 6, 6, ns);
  }
  vtkRenderer* right = win.add_viewport(split, 0, 1, 1 - tf);
  HeatMapSpec s;
  s.x = a.axial_force_N;
  s.y = a.twisting_moment_Nm;
  s.x_by_index = s.y_by_index = true;
  s.values = flat;
  s.lo = amin;
  s.hi = amax > amin ? amax : amin + 1e-12;
  s.title = "top view (graded grid: every step drawn alike, ticks at true values)";
  s.x_title = "axial force F [N] (positive: up)";
  s.y_title = "twisting moment M [N m]";
  s.bar_title = label;
  s.tick_font = std::max(11, o.height / 70);
  s.title_font = std::max(12, o.height / 56);
  const int rw = static_cast<int>(std::lround(o.width * (1 - split)));
  const int rh = static_cast<int>(std::lround(o.height * (1 - tf)));
  const HeatMapLayout lay = draw_heat_map(right, rw, rh, s, labels);
  Image img = win.capture();
  if (info) {
    info->colour_min_mm2 = lay.bar_lo;
    info->colour_max_mm2 = lay.bar_hi;
    info->data_min_mm2 = amin;
    info->data_max_mm2 = amax;
    info->labels = labels.boxes(o.width, o.height);
  }
  return img;
}

}  // namespace ringtwist::viz
