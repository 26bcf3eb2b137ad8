#include "viz/convergence_plot.hpp"

#include "viz/offscreen_renderer.hpp"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ringtwist::viz {

Image render_convergence(const ConvergenceSeries& s, const ConvergencePlotOptions& o) {
  const std::size_t n = s.objective.size();
  if (n == 0 || s.iterate.size() != n)
    throw std::invalid_argument(
        "convergence plot: needs one objective and one flag per evaluation");
  bool positive = true;
  for (double g : s.objective) positive = positive && g > 0 && std::isfinite(g);

  // Columns: evaluation, every evaluation's G, the best iterate so far.
  vtkNew<vtkTable> table;
  const char* names[] = {"evaluation", "every evaluation", "best iterate so far"};
  for (const char* name : names) {
    vtkNew<vtkDoubleArray> c;
    c->SetName(name);
    table->AddColumn(c);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(n));
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (s.iterate[i]) best = std::min(best, s.objective[i]);
    const auto row = static_cast<vtkIdType>(i);
    table->SetValue(row, 0, static_cast<double>(i));
    table->SetValue(row, 1, s.objective[i]);
    table->SetValue(row, 2, std::isfinite(best) ? best : s.objective[i]);
  }

  OffscreenRenderer win(o.width, o.height);
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(win.window());
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(s.title.c_str());
  chart->GetTitleProperties()->SetFontSize(std::max(14, o.height / 40));
  chart->SetShowLegend(true);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(std::max(12, o.height / 60));
  vtkPlot* dots = chart->AddPlot(vtkChart::POINTS);
  dots->SetInputData(table, 0, 1);
  dots->SetColor(31, 119, 180, 255);
  if (auto* p = vtkPlotPoints::SafeDownCast(dots))
    p->SetMarkerSize(std::max(4.0f, static_cast<float>(o.height) / 150.0f));
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(table, 0, 2);
  line->SetColor(214, 39, 40, 255);
  line->SetWidth(3.0);
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetTitle("evaluation");
  bottom->GetTitleProperties()->SetFontSize(std::max(12, o.height / 55));
  bottom->GetLabelProperties()->SetFontSize(std::max(12, o.height / 60));
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  left->SetTitle("objective G");
  left->SetLogScale(positive);
  left->GetTitleProperties()->SetFontSize(std::max(12, o.height / 55));
  left->GetLabelProperties()->SetFontSize(std::max(12, o.height / 60));
  return win.capture();
}

}  // namespace ringtwist::viz
