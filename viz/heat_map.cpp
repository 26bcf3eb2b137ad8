#include "viz/heat_map.hpp"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkActor2D.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkPolyDataMapper2D.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "viz/axis_ticks.hpp"
#include "viz/plot_2d.hpp"

namespace ringtwist::viz {

namespace {
constexpr double kViridis[5][3] = {{0.267, 0.005, 0.329},
                                   {0.229, 0.322, 0.546},
                                   {0.128, 0.567, 0.551},
                                   {0.369, 0.789, 0.383},
                                   {0.993, 0.906, 0.144}};

// Cell edges along one axis, in axis units (index or value).
std::vector<double> edges(const std::vector<double>& g, bool by_index) {
  const std::size_t n = g.size();
  std::vector<double> e(n + 1);
  if (by_index) {
    for (std::size_t i = 0; i <= n; ++i) e[i] = static_cast<double>(i) - 0.5;
    return e;
  }
  if (n == 1) return {g[0] - 0.5, g[0] + 0.5};
  e[0] = g[0] - 0.5 * (g[1] - g[0]);
  for (std::size_t i = 1; i < n; ++i) e[i] = 0.5 * (g[i - 1] + g[i]);
  e[n] = g[n - 1] + 0.5 * (g[n - 1] - g[n - 2]);
  return e;
}

// Ticks of one axis: round values inside the range, or for an index axis every k-th grid point
// labelled with its true value.
std::vector<Tick> ticks(const std::vector<double>& g, bool by_index, double lo, double hi,
                        int max_ticks) {
  return by_index ? index_axis_ticks(g, max_ticks) : axis_ticks(lo, hi, max_ticks, false);
}

}  // namespace

std::array<unsigned char, 3> viridis(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(t));
  const double u = t - k;
  std::array<unsigned char, 3> c{};
  for (int i = 0; i < 3; ++i)
    c[i] = static_cast<unsigned char>(
        std::lround(255.0 * ((1 - u) * kViridis[k][i] + u * kViridis[k + 1][i])));
  return c;
}

HeatMapLayout draw_heat_map(vtkRenderer* r, int W, int H, const HeatMapSpec& s, LabelSet& labels) {
  const std::size_t nx = s.x.size(), ny = s.y.size();
  if (nx == 0 || ny == 0 || s.values.size() != nx * ny)
    throw std::invalid_argument("heat map \"" + s.title + "\": needs x times y values");
  if (!(s.hi > s.lo)) throw std::invalid_argument("heat map \"" + s.title + "\": empty colour range");
  const std::vector<double> ex = edges(s.x, s.x_by_index), ey = edges(s.y, s.y_by_index);
  HeatMapLayout lay;
  lay.x_lo = ex.front();
  lay.x_hi = ex.back();
  lay.y_lo = ey.front();
  lay.y_hi = ey.back();
  lay.bar_lo = s.lo;
  lay.bar_hi = s.hi;
  const int pad = 6, tick_len = 5;
  const TextStyle tick{s.tick_font};
  const int th = text_extent("0123456789", tick)[1];
  TextStyle title{s.title_font, true, Align::Start, Align::End};
  TextStyle axis_t{s.title_font, false, Align::Centre, Align::Start};
  TextStyle axis_y{s.title_font, false, Align::Centre, Align::Centre, 90.0};
  const int title_h = s.title.empty() ? 0 : text_extent("Ag", title)[1] + 6;
  const int xt_h = text_extent("Ag", axis_t)[1];
  const int drop = std::max(tick_len + 3, th / 2 + 3);
  const int B = pad + xt_h + 4 + th + drop;
  // The colour bar column: bar, its tick labels; its title above it.
  const std::vector<Tick> bt = axis_ticks(s.lo, s.hi, std::max(2, (H - B - title_h) / (3 * th)), false);
  int btw = 0;
  for (const Tick& t : bt) btw = std::max(btw, text_extent(t.text, tick)[0]);
  const int bar_w = std::max(16, W / 50);
  TextStyle bar_title{s.title_font, false, Align::End, Align::Start};
  const int col_w = std::max(bar_w + 6 + btw, std::min(W / 4, text_extent(s.bar_title, bar_title)[0]));
  bar_title.font_px = fitting_font(s.bar_title, bar_title, col_w, 9);
  const int bar_title_h = text_extent("Ag", bar_title)[1] + 6;
  const int T = pad + title_h + bar_title_h + th / 2 + 4;
  const int plot_h = H - T - B;
  const std::vector<Tick> yt = ticks(s.y, s.y_by_index, lay.y_lo, lay.y_hi, std::max(2, plot_h / (2 * th + 4)));
  int ytw = 0;
  for (const Tick& t : yt) ytw = std::max(ytw, text_extent(t.text, tick)[0]);
  axis_y.font_px = fitting_font(s.y_title, axis_y, plot_h, 9);
  const int yt_h = text_extent("Ag", axis_y)[1];
  const int L = pad + yt_h + 6 + ytw + tick_len + 4;
  const int R = pad + col_w + 16;
  const int plot_w = W - L - R;
  if (plot_w < 40 || plot_h < 40)
    throw std::invalid_argument("heat map \"" + s.title + "\": too small to draw");
  const double px0 = L, px1 = L + plot_w, py0 = B, py1 = B + plot_h;
  lay.plot = {px0, py0, px1, py1};
  auto X = [&](double v) { return px0 + (v - lay.x_lo) / (lay.x_hi - lay.x_lo) * plot_w; };
  auto Y = [&](double v) { return py0 + (v - lay.y_lo) / (lay.y_hi - lay.y_lo) * plot_h; };
  std::vector<std::array<double, 4>> rects;
  std::vector<Rgb> colours;
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j) {
      const double v = s.values[i * ny + j];
      if (!std::isfinite(v)) continue;
      rects.push_back({X(ex[i]), Y(ey[j]), X(ex[i + 1]), Y(ey[j + 1])});
      colours.push_back(viridis((v - s.lo) / (s.hi - s.lo)));
    }
  Canvas cv(r);
  fill_cells_px(cv, rects, colours);
  // x ticks: as many as fit.
  std::vector<Tick> xt;
  for (int max_ticks = 16; max_ticks >= 2; --max_ticks) {
    xt = ticks(s.x, s.x_by_index, lay.x_lo, lay.x_hi, max_ticks);
    int widest = 0;
    for (const Tick& t : xt) widest = std::max(widest, text_extent(t.text, tick)[0]);
    if (xt.size() < 2 || X(xt[1].value) - X(xt[0].value) >= widest + 2 * s.tick_font) break;
  }
  const Rgb black{0, 0, 0};
  std::vector<PixelPoint> tk;
  for (const Tick& t : xt) tk.insert(tk.end(), {{X(t.value), py0}, {X(t.value), py0 - tick_len}});
  for (const Tick& t : yt) tk.insert(tk.end(), {{px0, Y(t.value)}, {px0 - tick_len, Y(t.value)}});
  draw_segments_px(cv, tk, black, 1.0);
  draw_line_px(cv, {{px0, py0}, {px1, py0}, {px1, py1}, {px0, py1}, {px0, py0}}, black, 1.0);
  for (const Tick& t : xt)
    labels.add(r, t.text, X(t.value), py0 - drop, TextStyle{s.tick_font, false, Align::Centre, Align::End});
  for (const Tick& t : yt)
    labels.add(r, t.text, px0 - tick_len - 4, Y(t.value), TextStyle{s.tick_font, false, Align::End, Align::Centre});
  axis_t.font_px = fitting_font(s.x_title, axis_t, plot_w, 9);
  labels.add(r, s.x_title, 0.5 * (px0 + px1), pad, axis_t);
  labels.add(r, s.y_title, pad + 0.5 * yt_h, 0.5 * (py0 + py1), axis_y);
  if (!s.title.empty()) {
    title.font_px = fitting_font(s.title, title, W - L - pad, 9);
    labels.add(r, s.title, px0, H - pad, title);
  }
  // The colour bar: 64 slices over [lo, hi], tick labels right of it, title above.
  const double bx0 = px1 + 16, bx1 = bx0 + bar_w;
  std::vector<std::array<double, 4>> slices;
  std::vector<Rgb> sc;
  for (int k = 0; k < 64; ++k) {
    slices.push_back({bx0, py0 + plot_h * k / 64.0, bx1, py0 + plot_h * (k + 1) / 64.0});
    sc.push_back(viridis((k + 0.5) / 64.0));
  }
  fill_cells_px(cv, slices, sc);
  draw_line_px(cv, {{bx0, py0}, {bx1, py0}, {bx1, py1}, {bx0, py1}, {bx0, py0}}, black, 1.0);
  std::vector<PixelPoint> btk;
  auto BY = [&](double v) { return py0 + (v - s.lo) / (s.hi - s.lo) * plot_h; };
  for (const Tick& t : bt) {
    btk.insert(btk.end(), {{bx1, BY(t.value)}, {bx1 + 4, BY(t.value)}});
    labels.add(r, t.text, bx1 + 6, BY(t.value), TextStyle{s.tick_font, false, Align::Start, Align::Centre});
  }
  draw_segments_px(cv, btk, black, 1.0);
  labels.add(r, s.bar_title, W - pad, py1 + th / 2 + 4, bar_title);
  return lay;
}

}  // namespace ringtwist::viz
