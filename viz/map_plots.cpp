#include "viz/map_plots.hpp"

#include "viz/offscreen_renderer.hpp"

#include <vtkAxis.h>
#include <vtkChartHistogram2D.h>
#include <vtkColorLegend.h>
#include <vtkColorTransferFunction.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ringtwist::viz {

namespace {
// Viridis at five stops (perceptually ordered, colour-blind safe).
constexpr double kViridis[5][3] = {{0.267, 0.005, 0.329},
                                   {0.229, 0.322, 0.546},
                                   {0.128, 0.567, 0.551},
                                   {0.369, 0.789, 0.383},
                                   {0.993, 0.906, 0.144}};

// The step of a grid (first to second value); 1 for a single value.
double step(const std::vector<double>& g) {
  return g.size() > 1 ? g[1] - g[0] : 1.0;
}

void style_axis(vtkAxis* a, const std::string& title, double lo, double hi, int height) {
  a->SetTitle(title);
  a->SetBehavior(vtkAxis::FIXED);
  a->SetRange(lo, hi);
  a->GetTitleProperties()->SetFontSize(std::max(14, height / 45));
  a->GetLabelProperties()->SetFontSize(std::max(12, height / 55));
}
}  // namespace

Image render_map(const MapField& f, const MapPlotOptions& o) {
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
  // One pixel per grid point, centred on it (the image spans half a step beyond each end).
  const double ds = step(f.speeds_rpm), dv = step(f.vacuums_inHg);
  vtkNew<vtkImageData> image;
  image->SetExtent(0, static_cast<int>(ns) - 1, 0, static_cast<int>(nv) - 1, 0, 0);
  image->SetOrigin(f.speeds_rpm.front() - 0.5 * ds, f.vacuums_inHg.front() - 0.5 * dv, 0.0);
  image->SetSpacing(ds, dv, 1.0);
  image->AllocateScalars(VTK_DOUBLE, 1);
  for (std::size_t i = 0; i < ns; ++i)
    for (std::size_t j = 0; j < nv; ++j)
      *static_cast<double*>(image->GetScalarPointer(static_cast<int>(i), static_cast<int>(j), 0)) =
          f.values[i * nv + j];
  vtkNew<vtkColorTransferFunction> colours;
  for (int k = 0; k < 5; ++k)
    colours->AddRGBPoint(lo + (hi - lo) * k / 4.0, kViridis[k][0], kViridis[k][1], kViridis[k][2]);
  colours->SetNanColor(1.0, 1.0, 1.0);

  OffscreenRenderer win(o.width, o.height);
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(win.window());
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartHistogram2D> chart;
  view->GetScene()->AddItem(chart);
  chart->SetInputData(image);
  chart->SetTransferFunction(colours);
  chart->SetTitle(f.title + " [" + f.unit + "]");
  chart->GetTitleProperties()->SetFontSize(std::max(16, o.height / 38));
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), "engine speed [rpm]", f.speeds_rpm.front() - 0.5 * ds,
             f.speeds_rpm.back() + 0.5 * ds, o.height);
  style_axis(chart->GetAxis(vtkAxis::LEFT), "manifold vacuum [inHg]",
             f.vacuums_inHg.front() - 0.5 * dv, f.vacuums_inHg.back() + 0.5 * dv, o.height);
  if (auto* legend = vtkColorLegend::SafeDownCast(chart->GetLegend())) {
    legend->SetTitle(f.unit.c_str());
    legend->GetLabelProperties()->SetFontSize(std::max(12, o.height / 55));
  }
  return win.capture();
}

}  // namespace ringtwist::viz
