#include "viz/area_surface.hpp"

#include "viz/offscreen_renderer.hpp"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeAxesActor.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>

#include "viz/scene_helpers.hpp"

namespace ringtwist::viz {

Image render_area_surface(const mesh::AreaMatrices& a, Flank which, const AreaSurfaceOptions& o,
                          AreaSurfaceInfo* info) {
  const auto& A = which == Flank::Above ? a.area_above_m2 : a.area_below_m2;
  const std::size_t nf = a.axial_force_N.size(), nm = a.twisting_moment_Nm.size();
  double amin = 1e300, amax = -1e300;
  for (const auto& row : A)
    for (double v : row) {
      amin = std::min(amin, v * 1e6);
      amax = std::max(amax, v * 1e6);
    }
  const double f0 = a.axial_force_N.front(), f1 = a.axial_force_N.back();
  const double m0 = a.twisting_moment_Nm.front(), m1 = a.twisting_moment_Nm.back();
  const double span = amax > amin ? amax - amin : 1.0;
  // Geometry in a unit box (x: F, y: M, z: area); the axes are labelled in real units.
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> val;
  val->SetName("area_mm2");
  for (std::size_t i = 0; i < nf; ++i)
    for (std::size_t j = 0; j < nm; ++j) {
      const double v = A[i][j] * 1e6;
      pts->InsertNextPoint((a.axial_force_N[i] - f0) / (f1 - f0),
                           (a.twisting_moment_Nm[j] - m0) / (m1 - m0), 0.6 * (v - amin) / span);
      val->InsertNextValue(v);
    }
  vtkNew<vtkCellArray> quads;
  for (std::size_t i = 0; i + 1 < nf; ++i)
    for (std::size_t j = 0; j + 1 < nm; ++j) {
      const vtkIdType p = static_cast<vtkIdType>(i * nm + j);
      const vtkIdType q[4] = {p, p + static_cast<vtkIdType>(nm), p + static_cast<vtkIdType>(nm) + 1,
                              p + 1};
      quads->InsertNextCell(4, q);
    }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  pd->GetPointData()->SetScalars(val);
  const double hi = amax > amin ? amax : amin + 1e-12;
  OffscreenRenderer win(o.width, o.height);
  vtkRenderer* ren = win.add_viewport(0, 0, 1, 1);
  const std::string label = which == Flank::Above ? "area above [mm^2]" : "area below [mm^2]";
  const std::array<double, 2> bar_range = add_coloured_surface(ren, pd, amin, hi, label, true);
  vtkNew<vtkCubeAxesActor> axes;
  axes->SetBounds(0, 1, 0, 1, 0, 0.6);
  axes->SetXAxisRange(f0, f1);
  axes->SetYAxisRange(m0, m1);
  axes->SetZAxisRange(amin, amin + span);
  axes->SetXTitle("axial force F [N]");
  axes->SetYTitle("twisting moment M [N m]");
  axes->SetZTitle(label.c_str());
  axes->SetCamera(ren->GetActiveCamera());
  axes->SetFlyModeToOuterEdges();
  axes->SetScreenSize(o.height / 75.0);  // label font size [px]
  axes->SetLabelOffset(o.height / 60.0);
  axes->SetTitleOffset(o.height / 40.0);
  for (int k = 0; k < 3; ++k) {
    axes->GetTitleTextProperty(k)->SetColor(0, 0, 0);
    axes->GetLabelTextProperty(k)->SetColor(0, 0, 0);
  }
  axes->GetXAxesLinesProperty()->SetColor(0, 0, 0);
  axes->GetYAxesLinesProperty()->SetColor(0, 0, 0);
  axes->GetZAxesLinesProperty()->SetColor(0, 0, 0);
  ren->AddActor(axes);
  add_text(ren,
           o.title.empty() ? std::string(which == Flank::Above ? "gas-flow area above the ring"
                                                               : "gas-flow area below the ring")
                           : o.title,
           0.02, 0.95, std::max(14, o.height / 40), kText, true);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0.5, 0.5, 0.25);
  cam->SetPosition(2.3, -1.6, 1.9);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCamera();
  cam->Zoom(0.85);
  if (info) {
    info->colour_min_mm2 = bar_range[0];
    info->colour_max_mm2 = bar_range[1];
    info->data_min_mm2 = amin;
    info->data_max_mm2 = amax;
  }
  return win.capture();
}

}  // namespace ringtwist::viz
