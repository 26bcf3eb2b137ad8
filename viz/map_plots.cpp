#include "viz/map_plots.hpp"

#include "viz/offscreen_renderer.hpp"

#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "viz/heat_map.hpp"
#include "viz/labels.hpp"

namespace ringtwist::viz {

Image render_map(const MapField& f, const MapPlotOptions& o, MapPlotInfo* info) {
  const std::size_t ns = f.speeds_rpm.size(), nv = f.vacuums_inHg.size();
  if (ns == 0 || nv == 0 || f.values.size() != ns * nv)
    throw std::invalid_argument("map plot: needs speeds x vacuums values");
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : f.values)
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!std::isfinite(lo)) lo = hi = 0.0;
  if (std::isfinite(o.value_min)) lo = o.value_min;
  if (std::isfinite(o.value_max)) hi = o.value_max;
  if (hi <= lo) hi = lo + 1.0;
  OffscreenRenderer win(o.width, o.height);
  vtkRenderer* r = win.add_viewport(0, 0, 1, 1);
  LabelSet labels;
  HeatMapSpec s;
  s.x = f.speeds_rpm;
  s.y = f.vacuums_inHg;
  // Ticks at the grid's own points (a cell per point; a listed grid may be uneven).
  s.x_by_index = s.y_by_index = true;
  s.values = f.values;
  s.lo = lo;
  s.hi = hi;
  s.title = f.title + " [" + f.unit + "]" +
            (std::any_of(f.values.begin(), f.values.end(), [](double v) { return !std::isfinite(v); })
                 ? "  (blank: failed point)"
                 : "");
  s.x_title = "engine speed [rpm]";
  s.y_title = "manifold vacuum [inHg]";
  s.bar_title = f.unit;
  s.tick_font = std::max(12, o.height / 60);
  s.title_font = std::max(14, o.height / 45);
  const HeatMapLayout lay = draw_heat_map(r, o.width, o.height, s, labels);
  Image img = win.capture();
  if (info) {
    info->colour_min = lay.bar_lo;
    info->colour_max = lay.bar_hi;
    info->labels = labels.boxes(o.width, o.height);
  }
  return img;
}

}  // namespace ringtwist::viz
