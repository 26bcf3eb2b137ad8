#include "viz/ring_view_3d.hpp"

#include "viz/offscreen_renderer.hpp"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mesh/polygon.hpp"
#include "viz/scene_helpers.hpp"

namespace ringtwist::viz {

Image render_ring_3d(const SnapshotRing& ring, const RingViewOptions& o, RingViewInfo* info) {
  const std::vector<mesh::SectionPosition>& sec = ring.position.sections;
  if (sec.size() < 2)
    throw std::invalid_argument("ring view: the position has fewer than 2 sections");
  // Sections from -theta_end to theta_end (mirror image of the half ring: same twist; a
  // whole-ring model, whose first section lies at -theta_end, as it is).
  std::vector<const mesh::SectionPosition*> order;
  std::vector<double> theta;
  const bool half = sec.front().theta_rad >= 0.0;
  for (std::size_t i = sec.size(); half && i-- > 1;) {
    order.push_back(&sec[i]);
    theta.push_back(-sec[i].theta_rad);
  }
  for (const mesh::SectionPosition& s : sec) {
    order.push_back(&s);
    theta.push_back(s.theta_rad);
  }
  const std::vector<mesh::Point2>& poly = ring.section.polygon;
  const std::size_t nv = poly.size();
  const mesh::Point2 c = mesh::polygon_moments(poly).centroid;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> twist;
  twist->SetName("twist_mrad");
  for (std::size_t k = 0; k < order.size(); ++k) {
    const mesh::SectionPosition& s = *order[k];
    const double ct = std::cos(theta[k]), st = std::sin(theta[k]);
    for (const mesh::Point2& p : poly) {
      const mesh::Point2 d = p - c;
      const double r = ring.inner_radius_m + p.x() + s.centroid_dr_m - s.twist_rad * d.y();
      const double z = p.y() + s.centroid_dz_m + s.twist_rad * d.x();
      pts->InsertNextPoint(1e3 * r * ct, 1e3 * r * st, 1e3 * z);
      twist->InsertNextValue(1e3 * s.twist_rad);
    }
  }
  vtkNew<vtkCellArray> quads;
  for (std::size_t k = 0; k + 1 < order.size(); ++k)
    for (std::size_t v = 0; v < nv; ++v) {
      const vtkIdType a = static_cast<vtkIdType>(k * nv + v),
                      b = static_cast<vtkIdType>(k * nv + (v + 1) % nv);
      const vtkIdType q[4] = {a, b, b + static_cast<vtkIdType>(nv), a + static_cast<vtkIdType>(nv)};
      quads->InsertNextCell(4, q);
    }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  pd->GetPointData()->SetScalars(twist);
  double range[2];
  twist->GetRange(range);
  if (range[1] - range[0] < 1e-9) {
    range[0] -= 1e-3;
    range[1] += 1e-3;
  }
  OffscreenRenderer win(o.width, o.height);
  vtkRenderer* ren = win.add_viewport(0, 0, 1, 1);
  const std::array<double, 2> bar_range =
      add_coloured_surface(ren, pd, range[0], range[1], "twist [mrad]", false);
  add_text(ren,
           (o.title.empty() ? ring.name : o.title) +
               "   F = " + std::to_string(ring.position.axial_force_N).substr(0, 7) +
               " N, M = " + std::to_string(ring.position.twisting_moment_Nm).substr(0, 7) +
               " N m (end gap at -x)",
           0.02, 0.95, std::max(14, o.height / 45));
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(0, -150, 110);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCamera();
  cam->Zoom(1.3);
  if (info) {
    info->twist_min_rad = bar_range[0] * 1e-3;
    info->twist_max_rad = bar_range[1] * 1e-3;
  }
  return win.capture();
}

}  // namespace ringtwist::viz
