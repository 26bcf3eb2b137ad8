#include "app/cycle_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cycle_report.hpp"
#include "common/file_output.hpp"
#include "io/cycle_output.hpp"
#include "io/cycle_start_json.hpp"
#include "io/engine_case_file.hpp"
#include "io/point_json.hpp"
#include "io/ring_position_io.hpp"
#include "ringgas/cycle_solver.hpp"
#include "studies/fe_post_pass.hpp"
#include "studies/operating_point.hpp"
#include "viz/cycle_plots.hpp"
#include "viz/groove_snapshot.hpp"
#include "viz/vtk_export.hpp"

namespace ringtwist::app {

void add_cycle_command(CLI::App& app, CycleOptionsCli& o, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "cycle",
      std::string(
          "Run the coupled gas / ring cycle of an engine case until cyclic convergence; writes "
          "DIR/cycle.csv and DIR/summary.json. ") +
          io::kSignNote);
  cmd->add_option("case", o.case_file, "Engine case file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o.out_dir, "Output directory")->capture_default_str();
  cmd->add_option("--positions", o.positions_deg,
                  "Crank angles [deg] for the FE ring-position post-pass")
      ->delimiter(',');
  cmd->add_option("--threads", o.threads,
                  "Threads for area matrices computed on the fly (0: all cores)");
  cmd->add_flag(
      "--png", o.png,
      "Also draw pressures.png, positions.png, flows.png, flows_cumulative.png, friction.png "
      "(with lubrication: film.png; with --positions, the rings in their grooves at each angle: "
      "groove_<deg>deg.png)");
  cmd->add_flag("--report", o.report,
                "Also write DIR/report.html: the case, key numbers (blow-by, back flow, peaks, "
                "convergence), warnings and every picture in one self-contained page");
  cmd->add_flag("--vtk", o.vtk,
                "With --positions: the FE rings as ring<k>_<deg>deg.vtu and ring<k>.pvd series");
  cmd->add_option("--warm-start", o.warm_start_file,
                  "Start from the periodic state in this file (written by --save-start for the "
                  "same pack): one cycle suffices at the same operating point")
      ->check(CLI::ExistingFile);
  cmd->add_option("--save-start", o.save_start_file,
                  "Write the converged cycle's start state to this file (JSON)");
  add_size_option(cmd, o.size);
  cmd->callback([&o, &exit_code] { exit_code = run_cycle(o); });
}

int run_cycle(const CycleOptionsCli& o) {
  for (double a : o.positions_deg)
    if (!std::isfinite(a))
      throw std::runtime_error("--positions: crank angles must be finite numbers");
  studies::AreaLibrary library(o.threads);
  const ringgas::EngineCase e = io::load_engine_case(o.case_file, library);
  std::optional<ringgas::CycleStart> warm;
  if (!o.warm_start_file.empty()) warm = io::read_cycle_start_json(o.warm_start_file, e);
  const auto t0 = std::chrono::steady_clock::now();
  ringgas::CycleResult r;
  try {
    r = ringgas::run_cycles(e, warm ? &*warm : nullptr);
  } catch (const std::invalid_argument& ex) {
    if (!warm) throw;
    throw std::runtime_error(o.warm_start_file + ": " + ex.what() +
                             " (the start was saved for another pack)");
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.vtk && o.positions_deg.empty())
    throw std::runtime_error("--vtk needs --positions (the crank angles to export)");
  const std::filesystem::path dir(o.out_dir);
  // FE post-pass: every ring at every requested crank angle; pictures and VTK files are made
  // in memory or in temporary files first, so that a failure leaves no partial result.
  OutputSet out;
  const bool draw = o.png || o.report;
  std::vector<std::pair<std::string, ReportPicture>> pictures;  // file name, caption and bytes
  if (!o.positions_deg.empty()) {
    nlohmann::json pj;
    pj["crank_angle_deg"] = o.positions_deg;
    pj["rings"] = nlohmann::json::array();
    studies::FePostPass post(e);
    std::vector<nlohmann::json> lists(e.rings.size(), nlohmann::json::array());
    std::vector<std::vector<viz::SeriesEntry>> series(e.rings.size());
    for (double a : o.positions_deg) {
      std::vector<viz::SnapshotRing> snaps;
      char tag[32];
      std::snprintf(tag, sizeof tag, "%05.1fdeg", a);
      const std::vector<mesh::RingPosition> at_angle = post.solve(r, a);
      for (std::size_t k = 0; k < e.rings.size(); ++k) {
        const mesh::RingPosition& pos = at_angle[k];
        nlohmann::json p = io::position_json(pos);
        p["crank_angle_deg"] = a;
        lists[k].push_back(p);
        snaps.push_back(viz::snapshot_ring(post.model(k), pos, e.rings[k].name));
        if (o.vtk) {
          const std::string file = "ring" + std::to_string(k) + "_" + tag + ".vtu";
          if (std::any_of(series[k].begin(), series[k].end(),
                          [&](const viz::SeriesEntry& s) { return s.file == file; }))
            throw std::runtime_error("--positions: crank angle " + std::string(tag) +
                                     " given twice");
          out.add(dir / file, viz::ring_vtu_text(post.model(k), pos));
          series[k].push_back({a, file});
        }
      }
      if (draw) {
        viz::SnapshotOptions so;
        so.width = o.size.width;
        so.height = o.size.height;
        char title[64];
        std::snprintf(title, sizeof title, "crank angle %.1f deg", a);
        so.title = title;
        pictures.push_back({std::string("groove_") + tag + ".png",
                            {"the rings in their grooves at " + std::string(title),
                             viz::encode_png(viz::render_groove_snapshot(snaps, so))}});
      }
    }
    for (std::size_t k = 0; k < e.rings.size(); ++k)
      pj["rings"].push_back({{"name", e.rings[k].name}, {"positions", lists[k]}});
    out.add(dir / "positions.json", pj.dump(1) + "\n");
    if (o.vtk)
      for (std::size_t k = 0; k < e.rings.size(); ++k)
        out.add(dir / ("ring" + std::to_string(k) + ".pvd"), viz::pvd_text(series[k]));
  }
  if (draw) {
    viz::CyclePlotOptions po;
    po.width = o.size.width;
    po.height = o.size.height;
    char point[64];
    std::snprintf(point, sizeof point, ", %.0f rpm, %.3g inHg", e.speed_rpm,
                  studies::vacuum_inHg(e.manifold_pressure_Pa));
    po.title = e.name + point;
    std::vector<std::string> names;
    for (const ringgas::RingInPack& ring : e.rings) names.push_back(ring.name);
    auto add = [&](const char* file, const char* caption, const viz::Image& img) {
      pictures.push_back({file, {caption, viz::encode_png(img)}});
    };
    add("pressures.png", "pressures of the chamber and every volume", viz::render_pressure_plot(r, po));
    add("positions.png", "ring positions", viz::render_position_plot(r, names, po));
    add("flows.png", "mass flow rates of every path", viz::render_flow_plot(r, po));
    add("flows_cumulative.png", "mass through every path since the cycle's start",
        viz::render_cumulative_flow_plot(r, e.speed_rpm, po));
    add("friction.png", "liner friction on the rings", viz::render_friction_plot(r, names, po));
    if (e.lubrication.enabled)
      add("film.png", "minimum oil film of each ring", viz::render_film_plot(r, names, po));
  }
  if (o.png)
    for (const auto& [file, picture] : pictures) out.add(dir / file, picture.png);
  if (o.report) {
    std::vector<ReportPicture> in_report;
    for (bool grooves : {false, true})  // the charts first, then the rings in their grooves
      for (const auto& [file, picture] : pictures)
        if ((file.rfind("groove_", 0) == 0) == grooves) in_report.push_back(picture);
    out.add(dir / "report.html", cycle_report_html(e, o.case_file, r, seconds, in_report));
  }
  out.add(dir / "cycle.csv", io::cycle_csv(e, r));
  if (!o.save_start_file.empty())
    out.add(o.save_start_file, io::cycle_start_json(e, r.periodic_start).dump(1) + "\n");
  out.add(dir / "summary.json", io::cycle_summary_json(e, r, seconds).dump(1) + "\n");
  out.commit();
  std::printf("%s at %.0f rpm, %.3g inHg: %d cycles (%s), %.2f s\n", e.name.c_str(), e.speed_rpm,
              studies::vacuum_inHg(e.manifold_pressure_Pa), r.cycles,
              r.converged ? "converged" : "NOT converged", seconds);
  std::printf(
      "blow-by %.4g mg/cycle = %.4g L/min (0 degC, 1 atm); back flow %.4g mg/cycle; mass residual "
      "%.2e\n",
      r.blowby_kg_per_cycle * 1e6, r.blowby_L_per_min, r.backflow_kg_per_cycle * 1e6,
      r.mass_residual_rel);
  std::printf("wrote %s\n", dir.c_str());
  return r.converged ? 0 : 3;
}

}  // namespace ringtwist::app
