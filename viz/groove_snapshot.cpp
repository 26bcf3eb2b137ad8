#include "viz/groove_snapshot.hpp"

#include "viz/offscreen_renderer.hpp"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "mesh/polygon.hpp"
#include "viz/labels.hpp"
#include "viz/plot_2d.hpp"
#include "viz/scene_helpers.hpp"
#include "viz/value_text.hpp"

namespace ringtwist::viz {

namespace {
using mesh::Point2;
constexpr double kMm = 1e3;  // drawings are in millimetres
constexpr double kTouch_m = 1e-8;  // a corner this close to its flank is in contact
constexpr Rgb kFlankContact{213, 94, 0}, kLinerContact{0, 114, 178};  // viz/palette.hpp

// A round displacement [um] whose magnified length is between lo and hi pixels (0: none).
double scale_bar_um(double px_per_um, double lo, double hi) {
  for (double e = 1e-3; e <= 1e4; e *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (m * e * px_per_um >= lo) return m * e * px_per_um <= hi ? m * e : 0.0;
  return 0.0;
}

std::string fmt(const char* f, double v) {
  char b[96];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// The section of the FE result nearest to angle theta.
const mesh::SectionPosition& nearest(const mesh::RingPosition& p, double theta) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < p.sections.size(); ++i)
    if (std::abs(p.sections[i].theta_rad - theta) < std::abs(p.sections[best].theta_rad - theta))
      best = i;
  return p.sections[best];
}

struct PanelGeometry {
  std::vector<Point2> ring;  ///< drawn ring polygon [mm]
  std::vector<Point2> contacts;        ///< corners on a flank
  std::vector<Point2> liner_contacts;  ///< the face's contact point, pressed on the liner
  double y_lower = 0, y_upper = 0;  ///< drawn flank heights at the bore radius [mm]
  double slope_lower = 0, slope_upper = 0;
};

PanelGeometry panel_geometry(const SnapshotRing& r, const mesh::SectionPosition& s, double m) {
  PanelGeometry g;
  const mesh::PolygonMoments pm = mesh::polygon_moments(r.section.polygon);
  const Point2 c = pm.centroid;
  const double h = r.section.height_m;
  const double gap_up = r.groove.height_m - h - r.bottom_offset_m;
  // Ring nominally with its bottom at y = 0; flanks at the magnified clearances.
  g.y_lower = -m * r.bottom_offset_m * kMm;
  g.y_upper = (h + m * gap_up) * kMm;
  g.slope_lower = m * std::tan(r.groove.lower_flank_tilt_rad);
  g.slope_upper = m * std::tan(r.groove.upper_flank_tilt_rad);
  auto draw = [&](const Point2& p) {
    const Point2 d = p - c;
    // Linearised rigid motion: u = (dr, dz) + phi (-dz, dr); positive twist lifts the outer edge.
    const double ur = s.centroid_dr_m - s.twist_rad * d.y();
    const double uz = s.centroid_dz_m + s.twist_rad * d.x();
    return Point2((r.inner_radius_m + p.x() + m * ur) * kMm, (p.y() + m * uz) * kMm);
  };
  for (const Point2& p : r.section.polygon) g.ring.push_back(draw(p));
  const double touch = kTouch_m;
  if (s.liner_force_N > 0.0) g.liner_contacts.push_back(draw(r.section.liner_contact));
  if (s.gap_outer_top_m < touch) g.contacts.push_back(draw(r.section.outer_top));
  if (s.gap_inner_top_m < touch) g.contacts.push_back(draw(r.section.inner_top));
  if (s.gap_outer_bottom_m < touch) g.contacts.push_back(draw(r.section.outer_bottom));
  if (s.gap_inner_bottom_m < touch) g.contacts.push_back(draw(r.section.inner_bottom));
  return g;
}

double flank_y(double y_at_bore, double slope, double x_mm, double bore_mm) {
  return y_at_bore + slope * (x_mm - bore_mm);
}
}  // namespace

SnapshotRing snapshot_ring(const mesh::RingModel& model, const mesh::RingPosition& position,
                           std::string name) {
  SnapshotRing r;
  r.name = name.empty() ? model.ring_case().name : std::move(name);
  r.section = model.section();
  r.groove = model.ring_case().groove;
  r.inner_radius_m = model.inner_radius_m();
  r.bottom_offset_m = model.bottom_offset_m();
  r.bore_radius_m = 0.5 * model.ring_case().bore_diameter_m;
  r.position = position;
  return r;
}

Image render_groove_snapshot(const std::vector<SnapshotRing>& rings, const SnapshotOptions& o,
                             SnapshotLayout* layout) {
  if (rings.empty()) throw std::invalid_argument("snapshot: no rings to draw");
  for (const SnapshotRing& r : rings)
    if (r.position.sections.empty())
      throw std::invalid_argument("snapshot: ring " + r.name + " has no position");
  std::vector<double> thetas = o.theta_rad;
  if (thetas.empty())
    thetas = {0.0, 0.5 * std::numbers::pi, rings.front().position.sections.back().theta_rad};
  const int rows = static_cast<int>(rings.size()), cols = static_cast<int>(thetas.size());
  double m = o.magnification;
  if (m <= 0) {
    const SnapshotRing& r = rings.front();
    m = std::max(1.0,
                 std::round(0.2 * r.section.height_m / (r.groove.height_m - r.section.height_m)));
  }
  OffscreenRenderer win(o.width, o.height);
  const double title_frac = 0.07;  // top strip for the title and the contact legend
  vtkRenderer* title = win.add_viewport(0, 1 - title_frac, 1, 1);
  LabelSet labels;
  const int strip_h = static_cast<int>(std::lround(title_frac * o.height));
  {
    std::string head = o.title.empty() ? "" : o.title + "   ";
    head += "displacements x " + fmt("%.0f", m);
    const TextStyle legend{std::max(11, o.height / 60), false, Align::Start, Align::Centre};
    const std::string flank = "corner on a flank", liner = "face on the liner";
    const int dot = std::max(4, o.height / 150);
    const int wf = text_extent(flank, legend)[0], wl = text_extent(liner, legend)[0];
    const double y = 0.5 * strip_h;
    double x = o.width - 10 - wl;
    Canvas cv(title);
    labels.add(title, liner, x, y, legend);
    draw_discs_px(cv, {{x - dot - 6, y}}, kLinerContact, dot);
    x -= 2 * dot + 30 + wf;
    labels.add(title, flank, x, y, legend);
    draw_discs_px(cv, {{x - dot - 6, y}}, kFlankContact, dot);
    TextStyle ts{std::max(14, o.height / 40), true, Align::Start, Align::Centre};
    ts.font_px = fitting_font(head, ts, static_cast<int>(x) - 2 * dot - 40, 10);
    labels.add(title, head, 10, y, ts);
  }
  SnapshotLayout lay;
  lay.magnification = m;
  const double panel_w = 1.0 / cols, panel_h = (1.0 - title_frac) / rows;
  for (int i = 0; i < rows; ++i) {
    const SnapshotRing& r = rings[i];
    const double bore_mm = r.bore_radius_m * kMm;
    const double root_mm = 0.5 * r.groove.root_diameter_m * kMm;
    for (int j = 0; j < cols; ++j) {
      const mesh::SectionPosition& s = nearest(r.position, thetas[j]);
      const PanelGeometry g = panel_geometry(r, s, m);
      const double x0 = j * panel_w, y1 = 1.0 - title_frac - i * panel_h, y0 = y1 - panel_h;
      vtkRenderer* ren = win.add_viewport(x0, y0, x0 + panel_w, y1);
      // World window: from 0.6 mm inside the root to 0.9 mm beyond the bore, flanks +- 0.6 mm.
      const double xmin = root_mm - 0.6, xmax = bore_mm + 0.9;
      const double ymin = std::min(g.y_lower, 0.0) - 0.6,
                   ymax = std::max(g.y_upper, r.section.height_m * kMm) + 0.6;
      const double land_mm = bore_mm - 0.35;  // piston lands, short of the liner
      auto fy_l = [&](double x) { return flank_y(g.y_lower, g.slope_lower, x, bore_mm); };
      auto fy_u = [&](double x) { return flank_y(g.y_upper, g.slope_upper, x, bore_mm); };
      add_filled_polygon(ren,
                         {{xmin - 5, ymin - 5},
                          {land_mm, ymin - 5},
                          {land_mm, fy_l(land_mm)},
                          {xmin - 5, fy_l(xmin - 5)}},
                         kPiston, -0.3);
      add_filled_polygon(ren,
                         {{xmin - 5, fy_u(xmin - 5)},
                          {land_mm, fy_u(land_mm)},
                          {land_mm, ymax + 5},
                          {xmin - 5, ymax + 5}},
                         kPiston, -0.3);
      add_filled_polygon(ren,
                         {{xmin - 5, fy_l(xmin - 5)},
                          {root_mm, fy_l(root_mm)},
                          {root_mm, fy_u(root_mm)},
                          {xmin - 5, fy_u(xmin - 5)}},
                         kPiston, -0.3);
      add_filled_polygon(
          ren,
          {{bore_mm, ymin - 5}, {xmax + 5, ymin - 5}, {xmax + 5, ymax + 5}, {bore_mm, ymax + 5}},
          kLiner, -0.3);
      add_polyline(ren, {{xmin - 5, fy_l(xmin - 5)}, {land_mm, fy_l(land_mm)}}, kOutline, 2, false,
                   -0.2);
      add_polyline(ren, {{xmin - 5, fy_u(xmin - 5)}, {land_mm, fy_u(land_mm)}}, kOutline, 2, false,
                   -0.2);
      add_filled_polygon(ren, g.ring, kSteel, 0.0);
      add_polyline(ren, g.ring, kOutline, 2, true, 0.1);
      add_points(ren, g.contacts, {kFlankContact[0] / 255.0, kFlankContact[1] / 255.0,
                                   kFlankContact[2] / 255.0}, std::max(6.0, o.height / 90.0), 0.3);
      add_points(ren, g.liner_contacts,
                 {kLinerContact[0] / 255.0, kLinerContact[1] / 255.0, kLinerContact[2] / 255.0},
                 std::max(6.0, o.height / 90.0), 0.3);
      // Parallel camera: the panel shows [xmin, xmax] x [ymin, ymax] (the larger fit wins).
      const double vw = panel_w * o.width, vh = panel_h * o.height;
      const double half_h = std::max(0.5 * (ymax - ymin), 0.5 * (xmax - xmin) * vh / vw) * 1.02;
      const double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
      vtkCamera* cam = ren->GetActiveCamera();
      cam->ParallelProjectionOn();
      cam->SetFocalPoint(cx, cy, 0);
      cam->SetPosition(cx, cy, 10);
      cam->SetViewUp(0, 1, 0);
      cam->SetParallelScale(half_h);
      cam->SetClippingRange(1, 20);
      // Texts fitted to the panel: the ring and angle at the top, the loads and the twist
      // (rounded to what the model resolves) at the bottom, the scale bar above them.
      const int margin = 6;
      const int avail = static_cast<int>(vw) - 2 * margin;
      TextStyle top_style{std::max(12, o.height / (45 * rows)), true, Align::Start, Align::End};
      top_style.background = true;
      const std::string name = r.name + "   theta = " + fmt("%.0f deg", thetas[j] * 180 / std::numbers::pi);
      top_style.font_px = fitting_font(name, top_style, avail, 8);
      labels.add(ren, name, margin, vh - margin, top_style);
      const double twist_resolution_rad = kTouch_m / r.section.radial_width_m;
      const std::string values =
          "F = " + fmt("%.4g N", r.position.axial_force_N) +
          "   M = " + fmt("%.4g N m", r.position.twisting_moment_Nm) +
          "   twist = " + resolved_text(s.twist_rad * 1e3, twist_resolution_rad * 1e3) + " mrad";
      TextStyle bottom_style{top_style.font_px, false, Align::Start, Align::Start};
      bottom_style.background = true;
      bottom_style.font_px = fitting_font(values, bottom_style, avail, 8);
      labels.add(ren, values, margin, margin, bottom_style);
      const double px_per_um = m * 1e-3 * 0.5 * vh / half_h;  // a magnified micron [px]
      const double bar_um = scale_bar_um(px_per_um, 30, 0.3 * vw);
      if (bar_um > 0) {
        const double by = margin + text_extent("Ag", bottom_style)[1] + 10;
        const double len = bar_um * px_per_um;
        const TextStyle bar_style{bottom_style.font_px, false, Align::Start, Align::Centre,
                                  0.0, kText, true};
        Canvas cv(ren);
        draw_segments_px(cv, {{margin + 2.0, by}, {margin + 2.0 + len, by}, {margin + 2.0, by - 4},
                               {margin + 2.0, by + 4}, {margin + 2.0 + len, by - 4},
                               {margin + 2.0 + len, by + 4}},
                         {0, 0, 0}, 2.0);
        labels.add(ren, resolved_text(bar_um, bar_um < 1 ? 1e-3 : 1.0) + " \u00b5m displacement", margin + len + 10, by,
                   bar_style);
      }
      // Pixel rows (from the top) where the camera puts the flanks at the panel's centre column.
      auto row = [&](double y) {
        const double top = (1.0 - y1) * o.height;
        return static_cast<int>(std::lround(top + 0.5 * vh * (1.0 - (y - cy) / half_h)));
      };
      SnapshotLayout::Panel p;
      p.theta_rad = s.theta_rad;
      p.column_px = static_cast<int>(std::lround((x0 + 0.5 * panel_w) * o.width));
      p.upper_flank_row_px = row(fy_u(cx));
      p.lower_flank_row_px = row(fy_l(cx));
      // The drawn ring's top and bottom along the centre line x = cx.
      double top = -1e9, bottom = 1e9;
      for (std::size_t k = 0; k < g.ring.size(); ++k) {
        const Point2& a = g.ring[k];
        const Point2& b = g.ring[(k + 1) % g.ring.size()];
        if ((a.x() - cx) * (b.x() - cx) > 0 || a.x() == b.x()) continue;
        const double y = a.y() + (b.y() - a.y()) * (cx - a.x()) / (b.x() - a.x());
        top = std::max(top, y);
        bottom = std::min(bottom, y);
      }
      p.ring_top_row_px = row(top);
      p.ring_bottom_row_px = row(bottom);
      lay.panels.push_back(p);
    }
  }
  Image img = win.capture();
  lay.labels = labels.boxes(o.width, o.height);
  if (layout) *layout = lay;
  return img;
}

}  // namespace ringtwist::viz
