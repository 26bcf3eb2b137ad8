#include "app/map_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/map_report.hpp"
#include "app/progress_bar.hpp"
#include "common/file_output.hpp"
#include "io/csv_text.hpp"
#include "io/engine_case_file.hpp"
#include "io/grid_text.hpp"
#include "io/point_json.hpp"
#include "studies/engine_map.hpp"
#include "viz/map_plots.hpp"

namespace ringtwist::app {

namespace {
std::string map_csv(const studies::MapResult& m) {
  std::ostringstream s;
  s << "speed_rpm,manifold_vacuum_inHg,ok,converged,cycles,blowby_mg_per_cycle,blowby_L_per_min,"
       "backflow_mg_per_cycle,backflow_L_per_min,intake_air_mg_per_cycle,blowby_per_intake_air,"
       "backflow_per_intake_air,peak_chamber_pressure_Pa,peak_chamber_pressure_deg";
  for (const std::string& v : m.volume_names)
    s << ",peak_" << io::csv_column_name(v) << "_Pa,peak_" << io::csv_column_name(v) << "_deg";
  for (const std::string& r : m.ring_names) {
    const std::string c = io::csv_column_name(r);
    s << "," << c << "_collapsed," << c << "_collapse_deg," << c << "_lower_flank_fraction," << c
      << "_upper_flank_fraction," << c << "_between_flanks_fraction";
  }
  s << ",error\n";
  char b[48];
  auto put = [&](double v) {
    std::snprintf(b, sizeof b, ",%.9g", v);
    s << b;
  };
  for (const studies::PointResult& p : m.points) {
    std::snprintf(b, sizeof b, "%.9g,%.9g", p.point.speed_rpm, p.point.manifold_vacuum_inHg);
    s << b << "," << (p.ok ? 1 : 0) << "," << (p.converged ? 1 : 0) << "," << p.cycles;
    // L/min of a mass per cycle: normal litres (0 degC, 1 atm) at speed / 2 cycles per minute.
    const double to_L_min =
        p.blowby_kg_per_cycle != 0.0 ? p.blowby_L_per_min / p.blowby_kg_per_cycle : 0.0;
    put(p.blowby_kg_per_cycle * 1e6);
    put(p.blowby_L_per_min);
    put(p.backflow_kg_per_cycle * 1e6);
    put(p.backflow_kg_per_cycle * to_L_min);
    put(p.intake_air_kg_per_cycle * 1e6);
    put(p.blowby_per_intake_air);
    put(p.backflow_per_intake_air);
    put(p.peak_chamber_pressure_Pa);
    put(p.peak_chamber_pressure_deg);
    for (std::size_t v = 0; v < m.volume_names.size(); ++v) {
      put(p.ok ? p.peak_volume_pressure_Pa[v] : 0.0);
      put(p.ok ? p.peak_volume_pressure_deg[v] : 0.0);
    }
    for (std::size_t k = 0; k < m.ring_names.size(); ++k) {
      const studies::RingPointResult r = p.ok ? p.rings[k] : studies::RingPointResult{};
      s << "," << (r.collapse_deg > 0 ? 1 : 0);
      put(r.collapse_deg);
      put(r.lower_fraction);
      put(r.upper_fraction);
      put(r.between_fraction);
    }
    s << "," << io::csv_field(p.error) << "\n";
  }
  return s.str();
}

}  // namespace

void add_map_command(CLI::App& app, MapOptionsCli& o, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "map",
      "Engine map over speed x manifold vacuum (seed Ch. 4): every point's periodic cycle; "
      "writes DIR/map.csv and DIR/map.json (blow-by and back flow in mg/cycle and L/min, also "
      "over the intake air; peak pressures; ring collapse; time on each flank). Runs on threads "
      "and, under mpirun, on MPI ranks. Exit 3: some point did not converge; 4: some point "
      "failed (the map is written either way).");
  cmd->add_option("case", o.case_file, "Engine case file (TOML), chamber source \"model\"")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--speeds", o.speeds, "Speeds [rpm]: FIRST:LAST:STEP or a list A,B,...")
      ->capture_default_str();
  cmd->add_option("--vacuum", o.vacuums,
                  "Manifold vacuum [inHg]: FIRST:LAST:STEP or a list A,B,...")
      ->capture_default_str();
  cmd->add_option("--out", o.out_dir, "Output directory")->capture_default_str();
  cmd->add_option("--threads", o.threads, "Worker threads per process (0: all cores)");
  cmd->add_flag("--png", o.png,
                "Also draw the maps: blowby.png, backflow.png, blowby_per_air.png, "
                "backflow_per_air.png, top_ring_collapse.png");
  cmd->add_flag("--report", o.report,
                "Also write DIR/report.html: the case, the grid, extremes, convergence, failed "
                "points and the maps in one self-contained page");
  cmd->add_flag("--no-warm-start", o.no_warm_start,
                "Start every point from the cold state (default: from its lower-vacuum neighbour)");
  add_size_option(cmd, o.size);
  cmd->callback([&o, &exit_code] { exit_code = run_map_command(o); });
}

int run_map_command(const MapOptionsCli& o) {
  studies::MapGrid grid;
  grid.speeds_rpm = io::parse_grid(o.speeds, "--speeds");
  grid.vacuums_inHg = io::parse_grid(o.vacuums, "--vacuum");
  studies::validate(grid);  // before the area matrices are computed
  const studies::Communicator comm;
  const auto t0 = std::chrono::steady_clock::now();
  studies::AreaLibrary library(o.threads);
  const ringgas::EngineCase e = io::load_engine_case(o.case_file, library);
  studies::MapOptions mo;
  mo.threads = o.threads;
  mo.warm_start = !o.no_warm_start;
  ProgressBar bar("map");
  if (comm.rank() == 0) mo.progress = [&bar](int done, int total) { bar.update(done, total); };
  const studies::MapResult m = studies::run_map(e, grid, mo, comm);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (comm.rank() != 0) return 0;

  const std::filesystem::path dir(o.out_dir);
  OutputSet out;
  std::vector<ReportPicture> pictures;
  if (o.png || o.report) {
    viz::MapPlotOptions po{o.size.width, o.size.height};
    auto picture = [&](const char* file, const char* title, const char* unit,
                       double (*value)(const studies::PointResult&)) {
      std::string png = viz::encode_png(viz::render_map(
          {grid.speeds_rpm, grid.vacuums_inHg, studies::map_values(m, value),
           e.name + ": " + title, unit},
          po));
      if (o.png) out.add(dir / file, png);
      pictures.push_back({std::string(title) + " [" + unit + "]", std::move(png)});
    };
    picture("blowby.png", "blow-by", "L/min",
            [](const studies::PointResult& p) { return p.blowby_L_per_min; });
    picture("backflow.png", "back flow through the top ring", "mg/cycle",
            [](const studies::PointResult& p) { return p.backflow_kg_per_cycle * 1e6; });
    picture("blowby_per_air.png", "blow-by over intake air", "per mille",
            [](const studies::PointResult& p) { return p.blowby_per_intake_air * 1e3; });
    picture("backflow_per_air.png", "back flow over intake air", "per mille",
            [](const studies::PointResult& p) { return p.backflow_per_intake_air * 1e3; });
    picture("top_ring_collapse.png", "top ring collapse", "crank deg",
            [](const studies::PointResult& p) { return p.rings.front().collapse_deg; });
  }
  nlohmann::json j;
  j["case"] = e.name;
  j["speeds_rpm"] = grid.speeds_rpm;
  j["manifold_vacuum_inHg"] = grid.vacuums_inHg;
  j["warm_start"] = mo.warm_start;
  j["failed_points"] = m.failed;
  j["not_converged_points"] = m.not_converged;
  j["points"] = nlohmann::json::array();
  for (const studies::PointResult& p : m.points)
    j["points"].push_back(io::point_json(p, m.ring_names, m.volume_names));
  j["conventions"] =
      "SI units unless a field says otherwise; points speed-major (all vacuums of the first "
      "speed first); blow-by = net mass into the crankcase, back flow = mass returning through "
      "the top ring toward the chamber (Ejakov 1998, Fig. 21), per engine cycle; L/min in normal "
      "litres (0 degC, 1 atm)";
  j["wall_time_s"] = seconds;
  if (o.report)
    out.add(dir / "report.html", map_report_html(e, o.case_file, grid, m, seconds, pictures));
  out.add(dir / "map.csv", map_csv(m));
  out.add(dir / "map.json", j.dump(1) + "\n");
  out.commit();
  int worst = 0;
  double worst_blowby = 0;
  for (std::size_t k = 0; k < m.points.size(); ++k)
    if (m.points[k].ok && m.points[k].blowby_L_per_min > worst_blowby) {
      worst_blowby = m.points[k].blowby_L_per_min;
      worst = static_cast<int>(k);
    }
  std::printf("%s: %zu points (%d failed, %d not converged), %.2f s on %d rank(s)\n",
              e.name.c_str(), m.points.size(), m.failed, m.not_converged, seconds, comm.size());
  std::printf("highest blow-by %.4g L/min at %.0f rpm, %.4g inHg\n", worst_blowby,
              m.points[static_cast<std::size_t>(worst)].point.speed_rpm,
              m.points[static_cast<std::size_t>(worst)].point.manifold_vacuum_inHg);
  std::printf("wrote %s\n", dir.c_str());
  if (m.failed > 0) return kExitPointFailed;
  return m.not_converged > 0 ? kExitNotConverged : 0;
}

}  // namespace ringtwist::app
