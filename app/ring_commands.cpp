#include "app/ring_commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <nlohmann/json.hpp>

#include "app/areas_report.hpp"
#include "app/progress_bar.hpp"
#include "common/file_output.hpp"
#include "io/area_matrix_io.hpp"
#include "io/light_gap_csv.hpp"
#include "io/ring_case_file.hpp"
#include "io/ring_position_io.hpp"
#include "mesh/area_matrix.hpp"
#include "mesh/light_gap.hpp"
#include "mesh/ring_model.hpp"
#include "viz/area_surface.hpp"
#include "viz/groove_snapshot.hpp"
#include "viz/ring_view_3d.hpp"
#include "viz/value_text.hpp"
#include "viz/vtk_export.hpp"

namespace ringtwist::app {

namespace {}  // namespace

void add_ring_commands(CLI::App& app, AreasOptions& a, PositionOptions& p, int& exit_code) {
  CLI::App* areas = app.add_subcommand(
      "areas",
      std::string(
          "Compute the gas-flow area matrices (area above / below the ring over axial force x "
          "twisting moment) of a ring case; writes DIR/areas.json and DIR/areas.csv. ") +
          io::kSignNote);
  areas->add_option("case", a.case_file, "Ring case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  areas->add_option("--out", a.out_dir, "Output directory")->capture_default_str();
  areas->add_option("--threads", a.threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 256));
  areas->add_flag("--png", a.png,
                  "Also draw the matrices as surfaces: DIR/areas_above.png, DIR/areas_below.png");
  areas->add_flag("--vtk", a.vtk,
                  "Also write the matrices as a VTK structured grid: DIR/areas.vts");
  areas->add_flag("--report", a.report,
                  "Also write DIR/report.html: the case, key numbers, warnings and the surfaces "
                  "in one self-contained page");
  add_size_option(areas, a.size);
  areas->callback([&a, &exit_code] { exit_code = run_areas(a); });

  CLI::App* pos = app.add_subcommand(
      "position",
      std::string("Solve the ring in its groove for one load pair and print its position per "
                  "section. ") +
          io::kSignNote);
  pos->add_option("case", p.case_file, "Ring case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  pos->add_option("--force", p.force_N, "Total axial force on the ring [N]")->required();
  pos->add_option("--moment", p.moment_Nm, "Total twisting moment on the ring [N m]")->required();
  pos->add_option("--json", p.json_path, "Also write the position as JSON to this file");
  pos->add_option("--png", p.png_dir,
                  "Draw the ring in its groove (DIR/groove.png) and the whole ring coloured by "
                  "twist (DIR/ring_3d.png)");
  pos->add_option("--vtk", p.vtk_path,
                  "Write the FE ring (nodes, beams, section outlines; displacement, twist, "
                  "contact) as a .vtu file");
  pos->add_option("--light-gap-csv", p.light_gap_csv,
                  "Write the radial light gap between face and bore per section as CSV "
                  "(theta_deg, bore_deviation_um, light_gap_um, liner_contact)");
  add_size_option(pos, p.size);
  pos->callback([&p, &exit_code] { exit_code = run_position(p); });
}

int run_areas(const AreasOptions& o) {
  const mesh::RingCase c = io::read_ring_case(o.case_file);
  ProgressBar bar("areas");
  const auto t0 = std::chrono::steady_clock::now();
  const mesh::AreaMatrices a = mesh::compute_area_matrices(
      c, o.threads, [&bar](int done, int total) { bar.update(done, total); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::filesystem::path dir(o.out_dir);
  OutputSet out;
  out.add(dir / "areas.json", io::area_matrices_json(a, c));
  out.add(dir / "areas.csv", io::area_matrices_csv(a));
  if (o.png || o.report) {
    viz::AreaSurfaceOptions so;
    so.width = o.size.width;
    so.height = o.size.height;
    so.title = c.name + ": gas-flow area above the ring";
    const std::string above = viz::encode_png(viz::render_area_surface(a, viz::Flank::Above, so));
    so.title = c.name + ": gas-flow area below the ring";
    const std::string below = viz::encode_png(viz::render_area_surface(a, viz::Flank::Below, so));
    if (o.png) {
      out.add(dir / "areas_above.png", above);
      out.add(dir / "areas_below.png", below);
    }
    if (o.report)
      out.add(dir / "report.html", areas_report_html(c, o.case_file, a, seconds, above, below));
  }
  if (o.vtk) out.add(dir / "areas.vts", viz::area_matrices_vts_text(a));
  const bool distorted = !c.bore_distortion.empty();
  if (distorted)
    out.add(dir / "light_gap.csv",
            io::light_gap_csv(a.static_twist_theta_rad, a.bore_deviation_m, a.light_gap_m));
  out.commit();
  std::printf("%s: %zu x %zu load cases in %.2f s (%ld contact iterations)\n", c.name.c_str(),
              a.axial_force_N.size(), a.twisting_moment_Nm.size(), seconds, a.contact_iterations);
  // Twists no finer than the model resolves them (a 10 nm corner movement over the section's
  // width, as in the groove snapshot): a symmetric ring's seated 4e-8 rad is the soft support's
  // lever, not a twist.
  const double twist_resolution_mrad = 1e-8 / c.section.radial_width_m * 1e3;
  std::printf(
      "side clearance %.4g mm, throat circumference %.6g mm, mean static twist %s mrad "
      "(seated on the lower flank; free ring %s mrad)\n",
      a.side_clearance_m * 1e3, a.throat_circumference_m * 1e3,
      viz::resolved_text(a.static_twist_mean_rad * 1e3, twist_resolution_mrad, 4).c_str(),
      viz::resolved_text(a.static_twist_free_mean_rad * 1e3, twist_resolution_mrad, 4).c_str());
  if (a.max_penetration_m > mesh::kPenetrationWarningFraction * a.side_clearance_m)
    std::fprintf(stderr,
                 "ringtwist: warning: %s: at the grid's largest loads corners sink %.3g um into "
                 "the flanks, %.2g %% of the side clearance; the open areas there err by about "
                 "that fraction\n",
                 o.case_file.c_str(), a.max_penetration_m * 1e6,
                 100.0 * a.max_penetration_m / a.side_clearance_m);
  if (distorted) {
    double face_max = 0.0;
    for (const auto& row : a.area_face_m2)
      for (double v : row) face_max = std::max(face_max, v);
    std::printf(
        "distorted bore (%s ring modelled): seated, the largest light gap is %.4g um, the face "
        "fails to conform (gap > %.2g um) over %.4g deg of the circumference; face path up to "
        "%.4g mm^2 over the grid; wrote %s\n",
        a.whole_ring ? "whole" : "half", a.max_light_gap_m * 1e6,
        mesh::kLightGapResolution_m * 1e6, a.nonconforming_arc_rad * 180 / std::numbers::pi,
        face_max * 1e6, (dir / "light_gap.csv").c_str());
  }
  std::printf("wrote %s and %s\n", (dir / "areas.json").c_str(), (dir / "areas.csv").c_str());
  return 0;
}

int run_position(const PositionOptions& o) {
  const mesh::RingCase c = io::read_ring_case(o.case_file);
  mesh::RingModel model(c);
  const mesh::RingPosition p = model.solve(o.force_N, o.moment_Nm);
  std::printf("%s: F = %.6g N, M = %.6g N m\n", c.name.c_str(), p.axial_force_N,
              p.twisting_moment_Nm);
  std::printf(
      "area above %.6e m^2, area below %.6e m^2, %d contact iterations, %d corner contacts%s\n",
      p.area_above_m2, p.area_below_m2, p.contact_iterations, p.flank_contacts,
      p.floating ? " (floating: the ring stays at its inserted position)" : "");
  std::printf(
      "contact forces (whole ring): upper flank %.6g N, lower flank %.6g N, liner %.6g N, soft "
      "support %.3g N\n",
      p.upper_flank_force_N, p.lower_flank_force_N, p.liner_force_N, p.soft_support_force_N);
  const mesh::LightGapSummary gap = mesh::summarise_light_gap(model, p);
  if (!c.bore_distortion.empty() || gap.open_arc_rad > 0.0)
    std::printf(
        "light gap (%s ring modelled): largest %.4g um at theta = %.4g deg; the face leaves the "
        "bore over %.4g deg and fails to conform (gap > %.2g um) over %.4g deg; face path "
        "%.6e m^2\n",
        model.whole_ring() ? "whole" : "half", gap.max_light_gap_m * 1e6,
        gap.theta_of_max_rad * 180 / std::numbers::pi, gap.open_arc_rad * 180 / std::numbers::pi,
        mesh::kLightGapResolution_m * 1e6, gap.nonconforming_arc_rad * 180 / std::numbers::pi,
        p.area_face_m2);
  for (const std::string& w : p.warnings)
    std::fprintf(stderr, "ringtwist: warning: %s: %s\n", o.case_file.c_str(), w.c_str());
  std::printf("%10s %12s %14s %14s %16s %16s %18s %18s\n", "theta_rad", "twist_rad",
              "centroid_dr_m", "centroid_dz_m", "gap_outer_top_m", "gap_inner_top_m",
              "gap_outer_bottom_m", "gap_inner_bottom_m");
  for (const mesh::SectionPosition& s : p.sections)
    std::printf("%10.5f %12.5e %14.5e %14.5e %16.5e %16.5e %18.5e %18.5e\n", s.theta_rad,
                s.twist_rad, s.centroid_dr_m, s.centroid_dz_m, s.gap_outer_top_m, s.gap_inner_top_m,
                s.gap_outer_bottom_m, s.gap_inner_bottom_m);
  OutputSet out;
  if (!o.json_path.empty()) out.add(o.json_path, io::position_json(p, &gap).dump(1) + "\n");
  if (!o.light_gap_csv.empty()) out.add(o.light_gap_csv, io::light_gap_csv(p));
  if (!o.png_dir.empty()) {
    const viz::SnapshotRing ring = viz::snapshot_ring(model, p);
    viz::SnapshotOptions so;
    so.width = o.size.width;
    so.height = o.size.height;
    const std::filesystem::path d(o.png_dir);
    out.add(d / "groove.png", viz::encode_png(viz::render_groove_snapshot({ring}, so)));
    viz::RingViewOptions ro;
    ro.width = o.size.width;
    ro.height = o.size.height;
    out.add(d / "ring_3d.png", viz::encode_png(viz::render_ring_3d(ring, ro)));
  }
  if (!o.vtk_path.empty()) out.add(o.vtk_path, viz::ring_vtu_text(model, p));
  out.commit();
  return 0;
}

}  // namespace ringtwist::app
