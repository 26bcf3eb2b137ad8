// Headless pictures (viz/): rendering with DISPLAY unset, pictures checked against the camera
// model and the data, VTK files read back with VTK's own readers.
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLStructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mesh/area_matrix.hpp"
#include "mesh/ring_model.hpp"
#include "tests/mesh/test_rings.hpp"
#include "tests/ringgas/test_engines.hpp"
#include "viz/area_surface.hpp"
#include "viz/cycle_plots.hpp"
#include "viz/groove_snapshot.hpp"
#include "viz/line_chart.hpp"
#include "viz/offscreen_renderer.hpp"
#include "viz/palette.hpp"
#include "viz/ring_view_3d.hpp"
#include "viz/scene_helpers.hpp"
#include "viz/vtk_export.hpp"

namespace ringtwist::viz {
namespace {

namespace fs = std::filesystem;

class NoDisplay : public ::testing::Environment {
 public:
  void SetUp() override { ::unsetenv("DISPLAY"); }  // every picture below renders without X
};
const auto* const kNoDisplay = ::testing::AddGlobalTestEnvironment(new NoDisplay);

bool near_colour(const unsigned char* p, const Colour& c, int tol = 8) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(p[k] - static_cast<int>(std::lround(c[k] * 255))) > tol) return false;
  return true;
}
bool is_white(const unsigned char* p) {
  return p[0] > 245 && p[1] > 245 && p[2] > 245;
}

TEST(Offscreen, RendersAKnownSquareWhereTheCameraPutsIt) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  OffscreenRenderer win(400, 300);
  vtkRenderer* r = win.add_viewport(0, 0, 1, 1);
  add_filled_polygon(r, {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, kSteel);
  vtkCamera* cam = r->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetPosition(0, 0, 10);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetParallelScale(2.0);  // half-height 2: the square spans rows 75..225 of 300
  const Image img = win.capture();
  ASSERT_EQ(img.width, 400);
  ASSERT_EQ(img.height, 300);
  EXPECT_TRUE(near_colour(img.pixel(200, 150), kSteel));
  EXPECT_TRUE(near_colour(img.pixel(200, 80), kSteel));
  EXPECT_TRUE(is_white(img.pixel(200, 70)));
  EXPECT_TRUE(is_white(img.pixel(200, 230)));
  EXPECT_TRUE(is_white(img.pixel(120, 150)));  // x: +-1 maps to 200 +- 75 px
  EXPECT_TRUE(near_colour(img.pixel(130, 150), kSteel));
}

TEST(Offscreen, PngRoundTrip) {
  OffscreenRenderer win(64, 48);
  win.add_viewport(0, 0, 1, 1, 0.2, 0.4, 0.6);
  const Image img = win.capture();
  const fs::path p = fs::temp_directory_path() / "ringtwist_viz_roundtrip.png";
  write_png(img, p.string());
  const Image back = read_png(p.string());
  EXPECT_EQ(back.width, 64);
  EXPECT_EQ(back.height, 48);
  EXPECT_EQ(back.rgb, img.rgb);
  fs::remove(p);
}

// Top ring pushed up (seated on the upper flank) and down (on the lower flank).
struct Seated {
  mesh::RingModel model{test::top_ring()};
  SnapshotRing up = snapshot_ring(model, model.solve(200.0, 0.0));
  SnapshotRing down = snapshot_ring(model, model.solve(-200.0, 0.0));
};

TEST(GrooveSnapshot, FlankLinesSitAtThePredictedRowsAndTheSeatedRingTouchesThem) {
  Seated s;
  SnapshotOptions o;
  o.theta_rad = {0.0};
  SnapshotLayout lay;
  const Image img = render_groove_snapshot({s.up, s.down}, o, &lay);
  ASSERT_EQ(img.width, 1200);
  ASSERT_EQ(img.height, 900);
  EXPECT_GT(img.distinct_colours(), 20u);
  ASSERT_EQ(lay.panels.size(), 2u);
  for (const SnapshotLayout::Panel& p : lay.panels) {
    // The flank lines are drawn (dark) at the predicted rows; the piston is beyond them.
    bool dark_upper = false, dark_lower = false;
    for (int dy = -2; dy <= 2; ++dy) {
      dark_upper |= near_colour(img.pixel(p.column_px, p.upper_flank_row_px + dy), kOutline, 40);
      dark_lower |= near_colour(img.pixel(p.column_px, p.lower_flank_row_px + dy), kOutline, 40);
    }
    EXPECT_TRUE(dark_upper) << "upper flank row " << p.upper_flank_row_px;
    EXPECT_TRUE(dark_lower) << "lower flank row " << p.lower_flank_row_px;
    EXPECT_TRUE(near_colour(img.pixel(p.column_px, p.upper_flank_row_px - 6), kPiston));
    EXPECT_TRUE(near_colour(img.pixel(p.column_px, p.lower_flank_row_px + 6), kPiston));
  }
  const SnapshotLayout::Panel& up = lay.panels[0];
  const SnapshotLayout::Panel& down = lay.panels[1];
  // Seated up: no gap between the ring's top and the upper flank; an open gap below.
  EXPECT_LE(std::abs(up.ring_top_row_px - up.upper_flank_row_px), 2);
  int white_below = 0;
  for (int y = up.ring_bottom_row_px + 3; y < up.lower_flank_row_px - 2; ++y)
    white_below += is_white(img.pixel(up.column_px, y));
  EXPECT_GT(white_below, 5);
  for (int y = up.upper_flank_row_px + 3; y < up.ring_bottom_row_px - 3; ++y)
    EXPECT_TRUE(near_colour(img.pixel(up.column_px, y), kSteel)) << "row " << y;
  // Seated down: the mirror.
  EXPECT_LE(std::abs(down.ring_bottom_row_px - down.lower_flank_row_px), 2);
  int white_above = 0;
  for (int y = down.upper_flank_row_px + 3; y < down.ring_top_row_px - 2; ++y)
    white_above += is_white(img.pixel(down.column_px, y));
  EXPECT_GT(white_above, 5);
  // The drawn gap is the magnified side clearance.
  const double px_per_m =
      (up.lower_flank_row_px - up.upper_flank_row_px) /
      (s.model.ring_case().groove.height_m + (lay.magnification - 1) * s.model.side_clearance());
  EXPECT_NEAR(up.lower_flank_row_px - up.ring_bottom_row_px,
              px_per_m * lay.magnification * s.model.side_clearance(), 3.0);
}

TEST(RingView3D, ColourBarSpansTheTwistRange) {
  mesh::RingModel m(test::second_ring());
  const SnapshotRing r = snapshot_ring(m, m.solve(10.0, 0.2));
  RingViewInfo info;
  const Image img = render_ring_3d(r, RingViewOptions{}, &info);
  double lo = 1e9, hi = -1e9;
  for (const mesh::SectionPosition& s : r.position.sections) {
    lo = std::min(lo, s.twist_rad);
    hi = std::max(hi, s.twist_rad);
  }
  EXPECT_NEAR(info.twist_min_rad, lo, 1e-12);
  EXPECT_NEAR(info.twist_max_rad, hi, 1e-12);
  EXPECT_GT(img.distinct_colours(), 100u);
}

TEST(AreaSurface, ColourBarRangeEqualsTheDataRange) {
  mesh::RingCase c = test::top_ring();
  const mesh::AreaMatrices a = mesh::compute_area_matrices(c, 2);
  for (Flank f : {Flank::Above, Flank::Below}) {
    AreaSurfaceInfo info;
    const Image img = render_area_surface(a, f, AreaSurfaceOptions{}, &info);
    const auto& A = f == Flank::Above ? a.area_above_m2 : a.area_below_m2;
    double lo = 1e9, hi = -1e9;
    for (const auto& row : A)
      for (double v : row) {
        lo = std::min(lo, v * 1e6);
        hi = std::max(hi, v * 1e6);
      }
    EXPECT_NEAR(info.colour_min_mm2, lo, 1e-9);
    EXPECT_NEAR(info.colour_max_mm2, hi, 1e-9);
    EXPECT_GT(img.distinct_colours(), 100u);
  }
}

TEST(CyclePlots, ChartsAreDrawn) {
  const ringgas::EngineCase e = test::one_ring_engine(test::flat_trace(101325.0));
  const ringgas::CycleResult r = ringgas::run_cycles(e);
  CyclePlotOptions o;
  o.width = 800;
  o.height = 600;
  for (const Image& img :
       {render_pressure_plot(r, o), render_position_plot(r, {"top"}, o), render_flow_plot(r, o)}) {
    EXPECT_EQ(img.width, 800);
    EXPECT_EQ(img.height, 600);
    EXPECT_GT(img.distinct_colours(), 10u);
  }
}

// Curves with their own x (a line and a marker series): both drawn in their palette colours
// (black, then vermillion: viz/palette.hpp); bad input is an error naming the chart and the curve.
TEST(LineChart, CurvesAndMarkersAreDrawnAndBadInputIsAnError) {
  LineChart c;
  c.title = "test";
  c.x_title = "x [-]";
  c.y_title = "y [-]";
  Curve line, mark;
  line.name = "line";
  for (int i = 0; i <= 100; ++i) {
    line.x.push_back(i);
    line.y.push_back(std::sin(0.1 * i));
  }
  mark.name = "marker";
  mark.x = {50.0};
  mark.y = {0.0};
  mark.markers = true;
  c.curves = {line, mark};
  const Image img = render_line_chart(c, {600, 400});
  EXPECT_EQ(img.width, 600);
  EXPECT_EQ(img.height, 400);
  auto count = [&](int r, int g, int b) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const unsigned char* p = img.pixel(x, y);
        n += std::abs(p[0] - r) < 30 && std::abs(p[1] - g) < 30 && std::abs(p[2] - b) < 30;
      }
    return n;
  };
  EXPECT_GT(count(0, 0, 0), 300);     // the line (and text)
  EXPECT_GT(count(kLinePalette[1][0], kLinePalette[1][1], kLinePalette[1][2]), 30);  // the marker and its legend entry
  LineChart bad = c;
  bad.curves[0].y.pop_back();
  EXPECT_THROW(render_line_chart(bad), std::invalid_argument);
  bad = c;
  bad.log_y = true;  // sin < 0 on a log axis
  EXPECT_THROW(render_line_chart(bad), std::invalid_argument);
  EXPECT_THROW(render_line_chart(LineChart{}), std::invalid_argument);
}

TEST(VtkExport, RingAndAreaFilesReadBack) {
  mesh::RingCase c = test::top_ring();
  c.model.sections = 31;
  mesh::RingModel m(c);
  const mesh::RingPosition p = m.solve(2.0, 0.4);
  const fs::path dir = fs::temp_directory_path() / "ringtwist_vtk_test";
  fs::create_directories(dir);
  write_ring_vtu(m, p, (dir / "ring.vtu").string());
  vtkNew<vtkXMLUnstructuredGridReader> rr;
  rr->SetFileName((dir / "ring.vtu").c_str());
  rr->Update();
  vtkUnstructuredGrid* g = rr->GetOutput();
  const int nodes = m.fe_model().node_count(),
            outline = static_cast<int>(m.section().polygon.size());
  EXPECT_EQ(g->GetNumberOfPoints(), nodes + 31 * outline);
  EXPECT_EQ(g->GetNumberOfCells(), static_cast<vtkIdType>(m.fe_model().beams().size() +
                                                          m.fe_model().rigid_links().size() + 31));
  ASSERT_NE(g->GetPointData()->GetArray("displacement_m"), nullptr);
  EXPECT_EQ(g->GetPointData()->GetArray("displacement_m")->GetNumberOfComponents(), 3);
  ASSERT_NE(g->GetPointData()->GetArray("twist_rad"), nullptr);
  ASSERT_NE(g->GetPointData()->GetArray("contact"), nullptr);
  ASSERT_NE(g->GetCellData()->GetArray("kind"), nullptr);
  // The centroid of section 0 carries its twist.
  EXPECT_NEAR(g->GetPointData()->GetArray("twist_rad")->GetTuple1(m.section_nodes(0)[0]),
              p.sections[0].twist_rad, 1e-15);

  const mesh::AreaMatrices a = [] {
    mesh::RingCase rc = test::top_ring();
    rc.axial_force_grid_N = {-50, 0, 50};
    rc.twisting_moment_grid_Nm = {-0.1, 0.1};
    return mesh::compute_area_matrices(rc, 1);
  }();
  write_area_matrices_vts(a, (dir / "areas.vts").string());
  vtkNew<vtkXMLStructuredGridReader> sr;
  sr->SetFileName((dir / "areas.vts").c_str());
  sr->Update();
  int dims[3];
  sr->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 3);
  EXPECT_EQ(dims[1], 2);
  ASSERT_NE(sr->GetOutput()->GetPointData()->GetArray("area_above_m2"), nullptr);
  EXPECT_NEAR(sr->GetOutput()->GetPointData()->GetArray("area_below_m2")->GetTuple1(2),
              a.area_below_m2[2][0], 1e-20);

  write_pvd({{58.0, "a.vtu"}, {97.0, "b.vtu"}}, (dir / "ring.pvd").string());
  std::ifstream in(dir / "ring.pvd");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("timestep=\"58\""), std::string::npos);
  EXPECT_NE(text.str().find("file=\"b.vtu\""), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ringtwist::viz
