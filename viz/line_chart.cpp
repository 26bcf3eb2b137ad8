#include "viz/line_chart.hpp"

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
#include <array>
#include <stdexcept>

namespace ringtwist::viz {

namespace {
constexpr std::array<std::array<unsigned char, 3>, 8> kPalette = {{{0, 0, 0},
                                                                   {214, 39, 40},
                                                                   {31, 119, 180},
                                                                   {44, 160, 44},
                                                                   {255, 127, 14},
                                                                   {148, 103, 189},
                                                                   {140, 86, 75},
                                                                   {23, 190, 207}}};
}  // namespace

Image render_line_chart(const LineChart& chart, const LineChartOptions& o) {
  if (chart.curves.empty())
    throw std::invalid_argument("line chart \"" + chart.title + "\": no curves");
  for (const Curve& c : chart.curves) {
    if (c.x.empty() || c.x.size() != c.y.size())
      throw std::invalid_argument("line chart \"" + chart.title + "\": curve \"" + c.name +
                                  "\" needs as many y as x values (at least one)");
    if (chart.log_y && std::any_of(c.y.begin(), c.y.end(), [](double v) { return !(v > 0.0); }))
      throw std::invalid_argument("line chart \"" + chart.title + "\": curve \"" + c.name +
                                  "\" has a value <= 0 on a log axis");
  }
  OffscreenRenderer win(o.width, o.height);
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(win.window());
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> c;
  view->GetScene()->AddItem(c);
  c->SetTitle(chart.title.c_str());
  c->GetTitleProperties()->SetFontSize(std::max(14, o.height / 40));
  c->SetShowLegend(true);
  c->GetLegend()->GetLabelProperties()->SetFontSize(std::max(12, o.height / 60));
  std::vector<vtkSmartPointer<vtkTable>> tables;  // alive until the capture
  for (std::size_t k = 0; k < chart.curves.size(); ++k) {
    const Curve& cu = chart.curves[k];
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("x");
    y->SetName(cu.name.c_str());
    table->AddColumn(x);
    table->AddColumn(y);
    table->SetNumberOfRows(static_cast<vtkIdType>(cu.x.size()));
    for (std::size_t i = 0; i < cu.x.size(); ++i) {
      table->SetValue(static_cast<vtkIdType>(i), 0, cu.x[i]);
      table->SetValue(static_cast<vtkIdType>(i), 1, cu.y[i]);
    }
    tables.push_back(table);
    vtkPlot* p = c->AddPlot(cu.markers ? vtkChart::POINTS : vtkChart::LINE);
    p->SetInputData(table, 0, 1);
    const auto& col = kPalette[k % kPalette.size()];
    p->SetColor(col[0], col[1], col[2], 255);
    p->SetWidth(cu.markers ? 4.0 : 2.0);
    if (cu.markers)
      if (auto* pts = vtkPlotPoints::SafeDownCast(p)) {
        pts->SetMarkerStyle(vtkPlotPoints::CIRCLE);
        pts->SetMarkerSize(std::max(10.0f, static_cast<float>(o.height) / 60.0f));
      }
  }
  vtkAxis* bottom = c->GetAxis(vtkAxis::BOTTOM);
  bottom->SetTitle(chart.x_title);
  if (chart.x_max > chart.x_min) {
    bottom->SetBehavior(vtkAxis::FIXED);
    bottom->SetRange(chart.x_min, chart.x_max);
  }
  vtkAxis* left = c->GetAxis(vtkAxis::LEFT);
  left->SetTitle(chart.y_title);
  left->SetLogScale(chart.log_y);
  for (vtkAxis* a : {bottom, left}) {
    a->GetTitleProperties()->SetFontSize(std::max(12, o.height / 55));
    a->GetLabelProperties()->SetFontSize(std::max(12, o.height / 60));
  }
  return win.capture();
}

}  // namespace ringtwist::viz
