#include "viz/area_surface.hpp"

#include "viz/offscreen_renderer.hpp"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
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
#include <array>
#include <cmath>
#include <numbers>

#include "viz/axis_ticks.hpp"
#include "viz/heat_map.hpp"
#include "viz/labels.hpp"

namespace ringtwist::viz {

namespace {
// The surface on grid-index axes in a unit box (x: F index, y: M index, z: area), coloured
// with the same viridis as the top view.
void add_surface(vtkRenderer* ren, double aspect, const std::vector<std::vector<double>>& A_mm2,
                 double amin, double amax) {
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
  // The camera as vtkRenderer::ResetCamera would place it for the unit box [0, 1]^2 x
  // [0, 0.6], but with the viewport's aspect given: before the first render, ResetCamera reads
  // the aspect from the window, and that read is not reliable off-screen (now and then 1
  // instead of 0.63: a camera 20 % closer and the axes' labels outside the view).
  const double centre[3] = {0.5, 0.5, 0.3}, radius = 0.5 * std::sqrt(1.0 + 1.0 + 0.36);
  double dir[3] = {2.3 - 0.5, -1.6 - 0.5, 1.9 - 0.25};
  const double norm = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  vtkCamera* cam = ren->GetActiveCamera();
  const double half = 0.5 * cam->GetViewAngle() * std::numbers::pi / 180.0;
  const double fit = aspect < 1.0 ? std::atan(std::tan(half) * aspect) : half;
  const double distance = radius / std::sin(fit);
  cam->SetFocalPoint(centre);
  cam->SetPosition(centre[0] + distance * dir[0] / norm, centre[1] + distance * dir[1] / norm,
                   centre[2] + distance * dir[2] / norm);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCameraClippingRange();
  cam->Zoom(0.85);  // room for the axes' labels
}

// Black line segments in 3-D (pairs of points).
void add_segments(vtkRenderer* ren, const std::vector<std::array<double, 3>>& ends, double width) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  for (std::size_t k = 0; k + 1 < ends.size(); k += 2) {
    const vtkIdType a = pts->InsertNextPoint(ends[k].data());
    const vtkIdType b = pts->InsertNextPoint(ends[k + 1].data());
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(kText[0], kText[1], kText[2]);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->LightingOff();
  ren->AddActor(actor);
}

// Pixel position (from the viewport's bottom-left) of a world point seen by the renderer's
// camera in a viewport of w x h pixels. Computed from the camera itself: before the first
// render VTK's own WorldToDisplay still uses a default aspect ratio.
struct Projector {
  vtkRenderer* ren;
  double w_px, h_px;
  [[nodiscard]] std::array<double, 2> operator()(const std::array<double, 3>& p) const {
    vtkMatrix4x4* m =
        ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(w_px / h_px, -1.0, 1.0);
    double in[4] = {p[0], p[1], p[2], 1.0}, out[4];
    m->MultiplyPoint(in, out);
    return {0.5 * (out[0] / out[3] + 1.0) * w_px, 0.5 * (out[1] / out[3] + 1.0) * h_px};
  }
};

// The surface's three axes on the box's front edges, seen from the camera of add_surface:
// F along the front (y = 0) edge, M along the right (x = 1) edge, the area up the front-left
// corner; ticks at grid points labelled with their true values (F and M, as the top view) and
// at round areas.
void add_surface_axes(vtkRenderer* ren, const std::array<double, 2>& view_px,
                      const std::vector<double>& F, const std::vector<double>& M, double amin,
                      double span, const std::string& z_title, int font_px, LabelSet& labels) {
  const Projector to_viewport_px{ren, view_px[0], view_px[1]};
  const double zmax = 0.6, tick = 0.025;
  const auto fx = [&](double i) { return F.size() > 1 ? i / static_cast<double>(F.size() - 1) : 0.5; };
  const auto my = [&](double j) { return M.size() > 1 ? j / static_cast<double>(M.size() - 1) : 0.5; };
  const std::vector<Tick> ft = index_axis_ticks(F, 5), mt = index_axis_ticks(M, 5);
  const std::vector<Tick> zt = axis_ticks(amin, amin + span, 4, false);
  std::vector<std::array<double, 3>> seg{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0},
                                         {0, 0, 0}, {0, 0, zmax}};
  for (const Tick& t : ft) seg.insert(seg.end(), {{fx(t.value), 0, 0}, {fx(t.value), -tick, 0}});
  for (const Tick& t : mt) seg.insert(seg.end(), {{1, my(t.value), 0}, {1 + tick, my(t.value), 0}});
  const auto z_of = [&](double v) { return zmax * (v - amin) / span; };
  for (const Tick& t : zt) seg.insert(seg.end(), {{0, 0, z_of(t.value)}, {-tick, -tick, z_of(t.value)}});
  add_segments(ren, seg, 1.5);
  const TextStyle right{font_px, false, Align::End, Align::Centre};
  const TextStyle left{font_px, false, Align::Start, Align::Centre};
  const TextStyle below{font_px, false, Align::Centre, Align::End};
  for (const Tick& t : ft) {
    const auto p = to_viewport_px({fx(t.value), -3 * tick, 0});
    labels.add(ren, t.text, p[0], p[1], below);
  }
  for (const Tick& t : mt) {
    const auto p = to_viewport_px({1 + 2 * tick, my(t.value), 0});
    labels.add(ren, t.text, p[0], p[1], left);
  }
  for (const Tick& t : zt) {
    const auto p = to_viewport_px({-2 * tick, -2 * tick, z_of(t.value)});
    labels.add(ren, t.text, p[0], p[1], right);
  }
  const TextStyle title_below{font_px, false, Align::Centre, Align::End};
  auto p = to_viewport_px({0.5, -10 * tick, 0});
  labels.add(ren, "F (N)", p[0], p[1], title_below);
  p = to_viewport_px({1 + 9 * tick, 0.5, 0});
  labels.add(ren, "M (N m)", p[0], p[1], left);
  // The area's title above its axis, kept inside the view (the axis stands near its left edge).
  const TextStyle z_style{font_px, false, Align::Start, Align::Start};
  p = to_viewport_px({0, 0, zmax});
  const double x0 = std::max(4.0, p[0] - 0.5 * text_extent(z_title, z_style)[0]);
  labels.add(ren, z_title, x0, p[1] + font_px, z_style);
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
  add_surface(left, split * o.width / ((1 - tf) * o.height), mm2, amin, amax);
  add_surface_axes(left, {split * o.width, (1 - tf) * o.height}, a.axial_force_N,
                   a.twisting_moment_Nm, amin,
                   amax > amin ? amax - amin : 1.0, label, std::max(11, o.height / 75), labels);
  {
    const int lw = static_cast<int>(std::lround(split * o.width));
    const std::string note = "3-D view: F and M by grid index, as the top view";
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
