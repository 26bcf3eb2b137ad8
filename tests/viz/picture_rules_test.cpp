// The pictures read at a glance (issue 16): every label inside its panel and clear of every
// other, axes spanning exactly their data, distinct colours, contacts marked by kind - checked
// on the shipped cases' real results, with the label boxes VTK itself computes.
// RINGTWIST_PICTURES_OUT=DIR also writes the pictures there, to look at them.
#include <gtest/gtest.h>
#include <vtkRenderer.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "io/engine_case_file.hpp"
#include "io/ring_case_file.hpp"
#include "mesh/area_matrix.hpp"
#include "mesh/ring_model.hpp"
#include "ringgas/cycle_solver.hpp"
#include "studies/area_library.hpp"
#include "studies/fe_post_pass.hpp"
#include "test_paths.hpp"
#include "viz/area_surface.hpp"
#include "viz/cycle_plots.hpp"
#include "viz/groove_snapshot.hpp"
#include "viz/labels.hpp"
#include "viz/line_chart.hpp"
#include "viz/map_plots.hpp"
#include "viz/offscreen_renderer.hpp"
#include "viz/palette.hpp"
#include "viz/plot_2d.hpp"

namespace ringtwist::viz {
namespace {

namespace fs = std::filesystem;

void keep(const Image& img, const std::string& name) {
  if (const char* dir = std::getenv("RINGTWIST_PICTURES_OUT"); dir != nullptr && *dir != '\0') {
    fs::create_directories(dir);
    write_png(img, (fs::path(dir) / name).string());
  }
}

void expect_readable(const std::vector<TextBox>& labels, const std::string& picture) {
  EXPECT_FALSE(labels.empty()) << picture;
  for (const std::string& p : label_problems(labels)) ADD_FAILURE() << picture << ": " << p;
}

// The shipped engine's converged cycle (three rings, 13 paths), computed once.
struct Engine {
  studies::AreaLibrary library{2};
  ringgas::EngineCase e =
      io::load_engine_case(std::string(test::kCasesDir) + "/engine_5p4_v8_2000rpm.toml", library);
  ringgas::CycleResult r = ringgas::run_cycles(e);
};
const Engine& engine() {
  static const auto* e = new Engine;
  return *e;
}

// VTK's box of a label holds every pixel of its text, and is not much larger.
TEST(Labels, TheBoxVtkReportsHoldsTheTextsPixels) {
  OffscreenRenderer win(400, 200);
  vtkRenderer* r = win.add_viewport(0, 0, 1, 1);
  LabelSet labels;
  labels.add(r, "Ag 123 [bar]", 200, 100, TextStyle{20, false, Align::Centre, Align::Centre});
  labels.add(r, "up", 30, 100, TextStyle{16, false, Align::Centre, Align::Centre, 90.0});
  const Image img = win.capture();
  const std::vector<TextBox> boxes = labels.boxes(400, 200);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_TRUE(label_problems(boxes).empty());
  for (const TextBox& b : boxes) {
    int inside = 0, outside = 0;
    const bool left = b.text == "up";  // the rotated label left of x = 80, the other right of it
    for (int y = 0; y < img.height; ++y)
      for (int x = left ? 0 : 80; x < (left ? 80 : img.width); ++x) {
        if (img.pixel(x, y)[0] > 128) continue;  // not text
        const bool in = x >= b.box.x0 - 1 && x < b.box.x1 + 1 && y >= b.box.y0 - 1 && y < b.box.y1 + 1;
        (in ? inside : outside) += 1;
      }
    EXPECT_GT(inside, 20) << b.text;
    EXPECT_EQ(outside, 0) << b.text;
    const std::array<int, 2> ext = text_extent(b.text, TextStyle{b.text == "up" ? 16 : 20});
    const int w = b.box.x1 - b.box.x0, h = b.box.y1 - b.box.y0;
    if (b.text == "up") {  // rotated: width and height swap
      EXPECT_NEAR(w, ext[1], 3);
      EXPECT_NEAR(h, ext[0], 3);
    } else {
      EXPECT_NEAR(w, ext[0], 3);
      EXPECT_NEAR(h, ext[1], 3);
    }
  }
}

// What is drawn later lies on top (curves over the grid, narrow curves over the wide ones they
// coincide with).
TEST(Plot2d, LaterDrawingsLieOnTop) {
  OffscreenRenderer win(100, 100);
  {
    Canvas r(win.add_viewport(0, 0, 1, 1));
    draw_line_px(r, {{10, 50}, {90, 50}}, {255, 0, 0}, 10);
    draw_line_px(r, {{50, 10}, {50, 90}}, {0, 0, 255}, 4);
    fill_rect_px(r, 70, 70, 90, 90, {0, 255, 0});
    draw_discs_px(r, {{80, 80}}, {0, 0, 0}, 4);
  }
  const Image img = win.capture();
  const unsigned char* p = img.pixel(50, 50);
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[2], 255);
  const unsigned char* q = img.pixel(80, 20);  // row 20 from the top: y = 80
  EXPECT_EQ(q[0] + q[1] + q[2], 0);
}

TEST(Palette, ColoursAreDistinctAndAPanelNeverRepeatsAStyle) {
  // CIE76 distance in L*a*b* between every pair of the palette's colours.
  auto lab = [](const Rgb& c) {
    double v[3];
    for (int k = 0; k < 3; ++k) {
      const double s = c[k] / 255.0;
      v[k] = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    }
    const double X = (0.4124 * v[0] + 0.3576 * v[1] + 0.1805 * v[2]) / 0.95047;
    const double Y = 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
    const double Z = (0.0193 * v[0] + 0.1192 * v[1] + 0.9505 * v[2]) / 1.08883;
    auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116; };
    return std::array<double, 3>{116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z))};
  };
  for (std::size_t i = 0; i < kLinePalette.size(); ++i)
    for (std::size_t j = i + 1; j < kLinePalette.size(); ++j) {
      const auto a = lab(kLinePalette[i]), b = lab(kLinePalette[j]);
      EXPECT_GT(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), 20.0) << i << " vs " << j;
    }
  for (std::size_t i = 0; i < 2 * kLinePalette.size(); ++i)
    for (std::size_t j = i + 1; j < 2 * kLinePalette.size(); ++j) {
      const LineStyle a = line_style(i), b = line_style(j);
      EXPECT_FALSE(a.colour == b.colour && a.dashed == b.dashed) << i << " vs " << j;
    }
}

// Axes span their data; labels clear; the first panel's curves keep their colours.
void expect_axes_span_data(const LineChartInfo& info, bool fixed_x, const std::string& picture) {
  for (const LineChartInfo::Panel& p : info.panels) {
    const double ty = 1e-12 * std::max(1.0, std::abs(p.data_y_hi - p.data_y_lo));
    EXPECT_NEAR(p.y_lo, p.data_y_lo, ty) << picture;
    EXPECT_NEAR(p.y_hi, p.data_y_hi, ty) << picture;
    if (!fixed_x) {
      EXPECT_DOUBLE_EQ(p.x_lo, p.data_x_lo) << picture;
      EXPECT_DOUBLE_EQ(p.x_hi, p.data_x_hi) << picture;
    }
    for (std::size_t i = 0; i < p.colours.size(); ++i)
      for (std::size_t j = i + 1; j < p.colours.size(); ++j)
        EXPECT_FALSE(p.colours[i] == p.colours[j] && p.dashed[i] == p.dashed[j] &&
                     p.markers[i] == p.markers[j])
            << picture;
  }
}

TEST(CyclePictures, PressuresInTwoPanelsWithTheDeadCentresLabelled) {
  const Engine& en = engine();
  CyclePlotOptions o;
  o.title = "Ford 5.4 L V8, 2000 rpm, 2 inHg";
  LineChartInfo info;
  const Image img = render_pressure_plot(en.r, o, &info);
  keep(img, "pressures.png");
  ASSERT_EQ(info.panels.size(), 2u);
  expect_readable(info.labels, "pressures");
  expect_axes_span_data(info, true, "pressures");
  EXPECT_DOUBLE_EQ(info.panels[0].x_lo, 0.0);
  EXPECT_DOUBLE_EQ(info.panels[0].x_hi, 720.0);
  // The chamber's peak (38 bar) sets the first panel; the lands have their own scale.
  double peak = 0.0;
  for (const ringgas::CycleRow& row : en.r.rows) peak = std::max(peak, row.chamber_pressure_Pa / 1e5);
  EXPECT_DOUBLE_EQ(info.panels[0].y_hi, peak);
  EXPECT_LT(info.panels[1].y_hi, peak);
  int marks = 0;
  for (const TextBox& b : info.labels) marks += b.text == "firing TDC" || b.text == "BDC";
  EXPECT_EQ(marks, 3);  // firing TDC and both BDCs
}

TEST(CyclePictures, FlowsInAPanelPerRingAndTheCumulativeMassEndsAtThePathTotals) {
  const Engine& en = engine();
  CyclePlotOptions o;
  LineChartInfo info;
  keep(render_flow_plot(en.r, o, &info), "flows.png");
  ASSERT_EQ(info.panels.size(), 1 + en.e.rings.size());  // chamber - top land, then each ring
  expect_readable(info.labels, "flows");
  expect_axes_span_data(info, true, "flows");
  LineChartInfo cum;
  keep(render_cumulative_flow_plot(en.r, en.e.speed_rpm, o, &cum), "flows_cumulative.png");
  expect_readable(cum.labels, "cumulative flows");
  expect_axes_span_data(cum, true, "cumulative flows");
  const LineChart c = cumulative_flow_chart(en.r, en.e.speed_rpm, o);
  std::vector<const Curve*> curves;
  for (const Curve& cu : c.curves) curves.push_back(&cu);
  for (const ChartPanel& p : c.more_panels)
    for (const Curve& cu : p.curves) curves.push_back(&cu);
  ASSERT_EQ(curves.size(), en.r.paths.size());
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const ringgas::PathTotal& t = en.r.paths[k];
    const double net_mg = (t.forward_kg - t.backward_kg) * 1e6;
    const double through_mg = (t.forward_kg + t.backward_kg) * 1e6;
    EXPECT_NEAR(curves[k]->y.back(), net_mg, 0.02 * through_mg + 1e-6) << t.name;
  }
  EXPECT_THROW(cumulative_flow_chart(en.r, 0.0, o), std::invalid_argument);
}

TEST(CyclePictures, TheRingsInTheirGroovesAreLabelledInsideTheirPanels) {
  const Engine& en = engine();
  studies::FePostPass post(en.e);
  const std::vector<mesh::RingPosition> at = post.solve(en.r, 346.0);
  std::vector<SnapshotRing> rings;
  for (std::size_t k = 0; k < at.size(); ++k)
    rings.push_back(snapshot_ring(post.model(k), at[k], en.e.rings[k].name));
  SnapshotOptions o;
  o.title = "crank angle 346.0 deg";
  SnapshotLayout lay;
  const Image img = render_groove_snapshot(rings, o, &lay);
  keep(img, "groove_346deg.png");
  expect_readable(lay.labels, "groove");
  int scale_bars = 0, noise = 0;
  for (const TextBox& b : lay.labels) {
    scale_bars += b.text.find("m displacement") != std::string::npos;
    noise += b.text.find("e-") != std::string::npos;  // "-2.72e-06 mrad": round-off printed
  }
  EXPECT_EQ(scale_bars, static_cast<int>(lay.panels.size()));
  EXPECT_EQ(noise, 0);
  // Both kinds of contact are drawn in their colours.
  auto count = [&](const Rgb& c) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const unsigned char* p = img.pixel(x, y);
        n += std::abs(p[0] - c[0]) < 12 && std::abs(p[1] - c[1]) < 12 && std::abs(p[2] - c[2]) < 12;
      }
    return n;
  };
  EXPECT_GT(count({213, 94, 0}), 100);  // corners on a flank
  EXPECT_GT(count({0, 114, 178}), 100);  // faces on the liner
}

TEST(AreaPictures, BothRingsTopViewsAreLabelledAndTheColourBarSpansTheData) {
  for (const char* name : {"top_ring_barrel", "second_ring_taper_bevel"}) {
    const mesh::RingCase c = io::read_ring_case(std::string(test::kCasesDir) + "/" + name + ".toml");
    const mesh::AreaMatrices a = mesh::compute_area_matrices(c, 2);
    for (Flank f : {Flank::Above, Flank::Below}) {
      AreaSurfaceInfo info;
      AreaSurfaceOptions o;
      o.title = c.name + (f == Flank::Above ? ": gas-flow area above the ring" : ": below");
      const Image img = render_area_surface(a, f, o, &info);
      keep(img, std::string("areas_") + (f == Flank::Above ? "above_" : "below_") + name + ".png");
      expect_readable(info.labels, o.title);
      EXPECT_DOUBLE_EQ(info.colour_min_mm2, info.data_min_mm2);
      EXPECT_DOUBLE_EQ(info.colour_max_mm2, info.data_max_mm2);
      // Both force axes, the top view's and the 3-D view's, carry the grid's true end value;
      // the 3-D view's axes are titled.
      int ends = 0, titles = 0;
      for (const TextBox& b : info.labels) {
        char t[32];
        std::snprintf(t, sizeof t, "%.4g", a.axial_force_N.front());
        ends += b.text == t;
        titles += b.text == "F (N)" || b.text == "M (N m)";
      }
      EXPECT_EQ(ends, 2) << name;
      EXPECT_EQ(titles, 2) << name;
    }
  }
}

TEST(MapPictures, LabelledWithTheColourBarOverTheData) {
  MapField f;
  f.speeds_rpm = {1000, 1500, 2000, 2500, 3000, 3500, 4000, 4500, 5000};
  f.vacuums_inHg = {0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22};
  for (double s : f.speeds_rpm)
    for (double v : f.vacuums_inHg) f.values.push_back(1e-3 * s + 0.1 * v);
  f.values[5] = std::nan("");
  f.title = "Ford 5.4 L V8: blow-by";
  f.unit = "L/min";
  MapPlotInfo info;
  keep(render_map(f, {}, &info), "map_blowby.png");
  expect_readable(info.labels, "map");
  EXPECT_DOUBLE_EQ(info.colour_min, 1.0);
  EXPECT_DOUBLE_EQ(info.colour_max, 5.0 + 2.2);
}

// A legend never covers a curve: it sits right of the plot, whatever the curves (the
// deactivation net-flow chart's legend once hid the 500 rpm curve).
TEST(LineChart, TheLegendSitsBesideThePlotAndTheMarksAreLabelledOnce) {
  LineChart c;
  c.title = "net flow from the chamber per cycle";
  c.x_title = "reference angle [deg]";
  c.y_title = "net flow [mg/cycle]";
  for (int k = 0; k < 10; ++k) {
    Curve cu{std::to_string(500 + 500 * k) + " rpm", {}, {}, k == 9};
    for (int a = 0; a <= 90; a += 5) {
      cu.x.push_back(a);
      cu.y.push_back((k + 1) * std::sin(a * 0.05));
    }
    c.curves.push_back(cu);
  }
  c.x_marks = {{45.0, "zero net flow"}};
  LineChartInfo info;
  keep(render_line_chart(c, {}, &info), "legend.png");
  expect_readable(info.labels, "legend");
  expect_axes_span_data(info, false, "legend");
  ASSERT_EQ(info.panels.size(), 1u);
  for (const TextBox& b : info.labels) {
    if (b.text.find("rpm") != std::string::npos) {
      EXPECT_GE(b.box.x0, info.panels[0].plot.x1) << b.text;
    }
  }
  EXPECT_TRUE(info.panels[0].dashed[8]);  // the ninth curve: the palette again, dashed
  // A marker series may share its line's colour; two lines drawn alike are an error.
  LineChart same = c;
  same.curves[9].style = 0;  // the markers of the first curve's colour: allowed
  EXPECT_NO_THROW(render_line_chart(same, {600, 400}));
  same.curves[1].style = 0;  // a second line like the first: refused
  EXPECT_THROW(render_line_chart(same, {600, 400}), std::invalid_argument);
}

}  // namespace
}  // namespace ringtwist::viz
