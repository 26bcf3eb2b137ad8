#include "viz/line_chart.hpp"

#include "viz/offscreen_renderer.hpp"

#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "viz/axis_ticks.hpp"
#include "viz/labels.hpp"
#include "viz/plot_2d.hpp"

namespace ringtwist::viz {

namespace {
constexpr Rgb kBlack{0, 0, 0}, kGrid{225, 225, 225}, kMarkLine{150, 150, 150};

struct PanelSpec {
  std::string title, y_title;
  bool log_y = false;
  const std::vector<Curve>* curves = nullptr;
};

void check(const LineChart& chart, const PanelSpec& p) {
  const std::string where = "line chart \"" + chart.title + "\"";
  if (p.curves->empty()) throw std::invalid_argument(where + ": a panel has no curves");
  if (p.curves->size() > 2 * kLinePalette.size())
    throw std::invalid_argument(where + ": more than 16 curves in one panel");
  for (std::size_t i = 0; i < p.curves->size(); ++i)
    for (std::size_t j = i + 1; j < p.curves->size(); ++j) {
      const Curve &a = (*p.curves)[i], &b = (*p.curves)[j];
      const int sa = a.style >= 0 ? a.style : static_cast<int>(i);
      const int sb = b.style >= 0 ? b.style : static_cast<int>(j);
      if (sa == sb && a.markers == b.markers)
        throw std::invalid_argument(where + ": curves \"" + a.name + "\" and \"" + b.name +
                                    "\" would be drawn alike");
    }
  for (const Curve& c : *p.curves) {
    if (c.style >= static_cast<int>(2 * kLinePalette.size()))
      throw std::invalid_argument(where + ": curve \"" + c.name + "\" has no palette entry " +
                                  std::to_string(c.style));
    if (!(c.width_px > 0.0 && c.width_px <= 20.0))
      throw std::invalid_argument(where + ": curve \"" + c.name + "\" needs a line width in (0, 20] px");
    if (c.x.empty() || c.x.size() != c.y.size())
      throw std::invalid_argument(where + ": curve \"" + c.name +
                                  "\" needs as many y as x values (at least one)");
    for (std::size_t i = 0; i < c.x.size(); ++i)
      if (!std::isfinite(c.x[i]) || !std::isfinite(c.y[i]))
        throw std::invalid_argument(where + ": curve \"" + c.name + "\" has a value that is not "
                                    "a finite number");
    if (p.log_y && std::any_of(c.y.begin(), c.y.end(), [](double v) { return !(v > 0.0); }))
      throw std::invalid_argument(where + ": curve \"" + c.name +
                                  "\" has a value <= 0 on a log axis");
  }
}

// Fonts: from the window height, never below a readable size.
// Fonts: from the window height, never below a readable size unless the panels need room
// (scale < 1: a small picture with many panels).
struct Fonts {
  int title, axis_title, tick, legend;
  Fonts(int height, double scale)
      : title(sized(std::max(14, height / 40), scale)),
        axis_title(sized(std::max(12, height / 58), scale)),
        tick(sized(std::max(11, height / 66), scale)),
        legend(sized(std::max(11, height / 66), scale)) {}
  static int sized(int px, double scale) {
    return std::max(7, static_cast<int>(std::lround(px * scale)));
  }
};
}  // namespace

Image render_line_chart(const LineChart& chart, const LineChartOptions& o, LineChartInfo* info) {
  std::vector<PanelSpec> panels{{chart.panel_title, chart.y_title, chart.log_y, &chart.curves}};
  for (const ChartPanel& p : chart.more_panels)
    panels.push_back({p.title, p.y_title, p.log_y, &p.curves});
  for (const PanelSpec& p : panels) check(chart, p);

  // The shared x range: fixed, or every panel's data.
  double x_lo = 1e300, x_hi = -1e300;
  for (const PanelSpec& p : panels)
    for (const Curve& c : *p.curves)
      for (double x : c.x) {
        x_lo = std::min(x_lo, x);
        x_hi = std::max(x_hi, x);
      }
  const double data_x_lo = x_lo, data_x_hi = x_hi;
  bool integer_x = true;
  for (const PanelSpec& p : panels)
    for (const Curve& c : *p.curves)
      for (double x : c.x) integer_x = integer_x && x == std::round(x);
  if (chart.x_max > chart.x_min) {
    x_lo = chart.x_min;
    x_hi = chart.x_max;
  }
  axis_range(x_lo, x_hi, false);

  // The largest fonts with which every panel keeps a plot at least three tick labels high.
  const int n_panels = static_cast<int>(panels.size());
  auto fits = [&](const Fonts& g) {
    const TextStyle ts{g.title, true};
    const int th = chart.title.empty() ? 8 : text_extent("Ag", ts)[1] + 16;
    const int tick_h = text_extent("0123456789", TextStyle{g.tick})[1];
    const int axis_h = text_extent("Ag", TextStyle{g.axis_title, true})[1];
    const double panel_h = static_cast<double>(o.height - th) / n_panels;
    for (int k = 0; k < n_panels; ++k) {
      const int T = 6 + (panels[k].title.empty() ? 0 : axis_h + 4) +
                    (k == 0 && !chart.x_marks.empty() ? tick_h + tick_h / 2 + 6 : 0) + tick_h / 2 + 2;
      const int B = 6 + (k == n_panels - 1 && !chart.x_title.empty() ? axis_h + 4 : 0) + tick_h +
                    std::max(8, tick_h / 2 + 3);
      if (panel_h - 1 - T - B < 3 * tick_h) return false;
    }
    return true;
  };
  double scale = 1.0;
  while (scale > 0.4 && !fits(Fonts(o.height, scale))) scale *= 0.9;
  const Fonts f(o.height, scale);
  OffscreenRenderer win(o.width, o.height);
  LabelSet labels;
  LineChartInfo out;
  // Title strip.
  TextStyle title_style{f.title, true, Align::Centre, Align::Centre};
  title_style.font_px = fitting_font(chart.title, title_style, o.width - 20, 10);
  const int title_h = chart.title.empty() ? 8 : text_extent("Ag", title_style)[1] + 16;
  const double title_frac = static_cast<double>(title_h) / o.height;
  if (!chart.title.empty()) {
    vtkRenderer* t = win.add_viewport(0, 1 - title_frac, 1, 1);
    labels.add(t, chart.title, 0.5 * o.width, 0.5 * title_h, title_style);
  }
  const int n = static_cast<int>(panels.size());
  const double panel_frac = (1 - title_frac) / n;
  const int pad = 6, tick_len = 5;
  const TextStyle tick_style{f.tick};
  const int tick_h = text_extent("0123456789", tick_style)[1];
  // Every panel's left margin (y ticks and title) and right margin (legend): the widest wins,
  // so that the panels' plots line up over the shared x axis.
  int L_all = 0, R_all = 0;
  for (int pass = 0; pass < 2; ++pass)
  for (int k = 0; k < n; ++k) {
    const PanelSpec& p = panels[k];
    const bool top = k == 0, bottom = k == n - 1;
    const double y1f = 1 - title_frac - k * panel_frac, y0f = y1f - panel_frac;
    const int W = o.width;
    const int H = static_cast<int>(std::lround(y1f * o.height)) -
                  static_cast<int>(std::lround(y0f * o.height));
    // Vertical layout.
    TextStyle ptitle{f.axis_title, true, Align::Start, Align::End};
    TextStyle xtitle{f.axis_title, false, Align::Centre, Align::Start};
    TextStyle mark_style{f.tick, false, Align::Centre, Align::Start};
    const int ptitle_h = p.title.empty() ? 0 : text_extent("Ag", ptitle)[1] + 4;
    const int mark_h = top && !chart.x_marks.empty() ? tick_h + tick_h / 2 + 6 : 0;
    const int xtitle_h = bottom && !chart.x_title.empty() ? text_extent("Ag", xtitle)[1] + 4 : 0;
    const int T = pad + ptitle_h + mark_h + tick_h / 2 + 2;
    const int x_label_drop = std::max(tick_len + 3, tick_h / 2 + 3);  // below the plot's bottom
    const int B = pad + xtitle_h + tick_h + x_label_drop;
    const int plot_h = H - T - B;
    vtkRenderer* ren = pass == 1 ? win.add_viewport(0, y0f, 1, y1f) : nullptr;
    std::unique_ptr<Canvas> canvas = pass == 1 ? std::make_unique<Canvas>(ren) : nullptr;
    if (plot_h < 3 * tick_h)
      throw std::invalid_argument("line chart \"" + chart.title + "\": " + std::to_string(n) +
                                  " panels do not fit in " + std::to_string(o.height) +
                                  " pixels");
    // The y data range and ticks.
    double y_lo = 1e300, y_hi = -1e300;
    for (const Curve& c : *p.curves)
      for (double y : c.y) {
        y_lo = std::min(y_lo, y);
        y_hi = std::max(y_hi, y);
      }
    LineChartInfo::Panel pi;
    pi.data_x_lo = data_x_lo;
    pi.data_x_hi = data_x_hi;
    pi.data_y_lo = y_lo;
    pi.data_y_hi = y_hi;
    axis_range(y_lo, y_hi, p.log_y);
    const std::vector<Tick> yt =
        axis_ticks(y_lo, y_hi, std::max(2, plot_h / (2 * tick_h + 4)), p.log_y);
    int ytw = 0;
    for (const Tick& t : yt) ytw = std::max(ytw, text_extent(t.text, tick_style)[0]);
    TextStyle ytitle{f.axis_title, false, Align::Centre, Align::Centre, 90.0};
    ytitle.font_px = fitting_font(p.y_title, ytitle, plot_h, 9);
    const int ytitle_h = p.y_title.empty() ? 0 : text_extent("Ag", ytitle)[1];
    const int L = std::max(L_all, pad + ytitle_h + 6 + ytw + tick_len + 4);
    // Legend: right of the plot, as wide as its longest entry.
    TextStyle leg{f.legend, false, Align::Start, Align::Centre};
    const int sample = 28;
    int leg_w = 0, leg_h = 0;
    for (int tries = 0; tries < 8; ++tries) {
      leg_w = 0;
      leg_h = text_extent("Ag", leg)[1] + 4;
      for (const Curve& c : *p.curves) leg_w = std::max(leg_w, text_extent(c.name, leg)[0]);
      if (static_cast<int>(p.curves->size()) * leg_h <= plot_h && leg_w <= W / 4) break;
      if (leg.font_px <= 8) break;
      --leg.font_px;
    }
    if (pass == 0) {
      L_all = std::max(L_all, pad + ytitle_h + 6 + ytw + tick_len + 4);
      R_all = std::max(R_all, pad + sample + 6 + leg_w + 12);
      continue;
    }
    const int R = R_all;
    const int plot_w = W - L - R;
    const double px0 = L, px1 = L + plot_w, py0 = B, py1 = B + plot_h;
    auto X = [&](double x) { return px0 + (x - x_lo) / (x_hi - x_lo) * (px1 - px0); };
    auto Y = [&](double y) {
      if (p.log_y) return py0 + std::log(y / y_lo) / std::log(y_hi / y_lo) * (py1 - py0);
      return py0 + (y - y_lo) / (y_hi - y_lo) * (py1 - py0);
    };
    // x ticks: as many as fit with a gap of two characters between labels.
    std::vector<Tick> xt;
    for (int max_ticks = 16; max_ticks >= 2; --max_ticks) {
      xt = axis_ticks(x_lo, x_hi, max_ticks, false);
      // Counted data (cycles, evaluations) gets whole-number ticks.
      const bool fractional = std::any_of(xt.begin(), xt.end(), [](const Tick& t) {
        return t.value != std::round(t.value);
      });
      const double step = chart.x_tick_step > 0.0 ? chart.x_tick_step
                          : integer_x && fractional ? 1.0
                                                    : 0.0;
      if (step > 0.0) {  // multiples of the step, every n-th if they do not fit
        xt.clear();
        const double first = std::ceil(x_lo / step - 1e-9);
        const double count = std::floor(x_hi / step + 1e-9) - first + 1;
        const int every = static_cast<int>(std::ceil(count / max_ticks));
        for (double m = first; m * step <= x_hi * (1 + 1e-12) + 1e-12; m += every) {
          char b[32];
          const double v = m * step + 0.0;  // + 0.0: no "-0"
          std::snprintf(b, sizeof b, "%g", v);
          xt.push_back({v, b});
        }
      }
      int widest = 0;
      for (const Tick& t : xt) widest = std::max(widest, text_extent(t.text, tick_style)[0]);
      if (xt.size() < 2 || (widest + 2 * f.tick) * static_cast<double>(xt.size() - 1) <=
                               plot_w * (xt.back().value - xt.front().value) / (x_hi - x_lo))
        break;
    }
    // Grid, marks, curves, frame.
    std::vector<PixelPoint> grid, ticks;
    for (const Tick& t : xt) {
      grid.insert(grid.end(), {{X(t.value), py0}, {X(t.value), py1}});
      ticks.insert(ticks.end(), {{X(t.value), py0}, {X(t.value), py0 - tick_len}});
    }
    for (const Tick& t : yt) {
      grid.insert(grid.end(), {{px0, Y(t.value)}, {px1, Y(t.value)}});
      ticks.insert(ticks.end(), {{px0, Y(t.value)}, {px0 - tick_len, Y(t.value)}});
    }
    draw_segments_px(*canvas, grid, kGrid, 1.0);
    std::vector<PixelPoint> marks;
    for (const XMark& m : chart.x_marks)
      if (m.x >= x_lo && m.x <= x_hi) marks.insert(marks.end(), {{X(m.x), py0}, {X(m.x), py1}});
    draw_segments_px(*canvas, marks, kMarkLine, 1.0);
    for (std::size_t c = 0; c < p.curves->size(); ++c) {
      const Curve& cu = (*p.curves)[c];
      const LineStyle st = line_style(cu.style >= 0 ? static_cast<std::size_t>(cu.style) : c);
      pi.colours.push_back(st.colour);
      pi.dashed.push_back(st.dashed ? 1 : 0);
      pi.markers.push_back(cu.markers ? 1 : 0);
      std::vector<PixelPoint> pts;
      auto flush = [&] {
        draw_line_px(*canvas, pts, st.colour, cu.width_px, st.dashed);
        // Wide lines are drawn segment by segment: round joins close the gaps between them.
        if (cu.width_px > 2.5 && !st.dashed) draw_discs_px(*canvas, pts, st.colour, 0.5 * cu.width_px);
        pts.clear();
      };
      std::vector<PixelPoint> dots;
      for (std::size_t i = 0; i < cu.x.size(); ++i) {
        if (cu.x[i] < x_lo || cu.x[i] > x_hi) {  // outside a fixed x range: the line breaks
          flush();
          continue;
        }
        (cu.markers ? dots : pts).push_back({X(cu.x[i]), Y(cu.y[i])});
      }
      flush();
      draw_discs_px(*canvas, dots, st.colour, std::max(4.0, o.height / 160.0));
      // The legend entry.
      const double ly = py1 - (static_cast<double>(c) + 0.5) * leg_h;
      const double lx = px1 + 12;
      if (cu.markers)
        draw_discs_px(*canvas, {{lx + 0.5 * sample, ly}}, st.colour, std::max(4.0, o.height / 160.0));
      else
        draw_line_px(*canvas, {{lx, ly}, {lx + sample, ly}}, st.colour, std::min(cu.width_px, 4.0),
                     st.dashed);
      labels.add(ren, cu.name, lx + sample + 6, ly, leg);
    }
    draw_segments_px(*canvas, ticks, kBlack, 1.0);
    draw_line_px(*canvas, {{px0, py0}, {px1, py0}, {px1, py1}, {px0, py1}, {px0, py0}}, kBlack, 1.0);
    // Texts: tick labels, axis titles, panel title, marks.
    for (const Tick& t : yt)
      labels.add(ren, t.text, px0 - tick_len - 4, Y(t.value),
                 TextStyle{f.tick, false, Align::End, Align::Centre});
    for (const Tick& t : xt)
      labels.add(ren, t.text, X(t.value), py0 - x_label_drop,
                 TextStyle{f.tick, false, Align::Centre, Align::End});
    if (!p.y_title.empty()) labels.add(ren, p.y_title, pad + 0.5 * ytitle_h, 0.5 * (py0 + py1), ytitle);
    if (xtitle_h > 0) {
      xtitle.font_px = fitting_font(chart.x_title, xtitle, plot_w, 9);
      labels.add(ren, chart.x_title, 0.5 * (px0 + px1), pad, xtitle);
    }
    if (!p.title.empty()) {
      ptitle.font_px = fitting_font(p.title, ptitle, W - L - pad, 9);
      labels.add(ren, p.title, px0, H - pad, ptitle);
    }
    if (mark_h > 0) {
      double last_right = -1e9;
      for (const XMark& m : chart.x_marks) {
        if (m.x < x_lo || m.x > x_hi || m.label.empty()) continue;
        const int w = text_extent(m.label, mark_style)[0];
        const double x = X(m.x);
        if (x - 0.5 * w < last_right + 6) continue;  // would touch its neighbour: unlabelled
        labels.add(ren, m.label, x, py1 + tick_h / 2 + 3, mark_style);
        last_right = x + 0.5 * w;
      }
    }
    const int top_px = static_cast<int>(std::lround((1 - y1f) * o.height));
    pi.x_lo = x_lo;
    pi.x_hi = x_hi;
    pi.y_lo = y_lo;
    pi.y_hi = y_hi;
    pi.plot = {static_cast<int>(px0), top_px + H - static_cast<int>(py1), static_cast<int>(px1),
               top_px + H - static_cast<int>(py0)};
    out.panels.push_back(pi);
  }
  Image img = win.capture();
  out.labels = labels.boxes(o.width, o.height);
  if (info) *info = std::move(out);
  return img;
}

}  // namespace ringtwist::viz
