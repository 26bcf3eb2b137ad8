#include "app/map_report.hpp"

#include <functional>

namespace ringtwist::app {

namespace {
std::string at(const studies::PointResult& p) {
  return g4(p.point.speed_rpm) + " rpm, " + g4(p.point.manifold_vacuum_inHg) + " inHg";
}
// The converged-or-not points that ran, lowest and highest of value(p).
void extremes(const studies::MapResult& m, const std::string& name,
              const std::function<double(const studies::PointResult&)>& value, ReportTable& t) {
  const studies::PointResult *lo = nullptr, *hi = nullptr;
  for (const studies::PointResult& p : m.points) {
    if (!p.ok) continue;
    if (lo == nullptr || value(p) < value(*lo)) lo = &p;
    if (hi == nullptr || value(p) > value(*hi)) hi = &p;
  }
  if (lo == nullptr) return;
  t.rows.push_back({name + ", lowest", g4(value(*lo)) + " at " + at(*lo)});
  t.rows.push_back({name + ", highest", g4(value(*hi)) + " at " + at(*hi)});
}
std::string grid_text(const std::vector<double>& g) {
  return g4(g.front()) + " ... " + g4(g.back()) + " (" + std::to_string(g.size()) + " values)";
}
}  // namespace

std::string map_report_html(const ringgas::EngineCase& e, const std::string& case_file,
                            const studies::MapGrid& grid, const studies::MapResult& m,
                            double seconds, const std::vector<ReportPicture>& pictures) {
  RunReport r;
  r.title = "ringtwist map: " + e.name;
  r.command_line = command_line_text();
  r.case_file = case_file;
  r.case_text = file_text(case_file);
  ReportTable key{"Key numbers", {}};
  key.rows = {{"engine speed [rpm]", grid_text(grid.speeds_rpm)},
              {"manifold vacuum [inHg]", grid_text(grid.vacuums_inHg)}};
  extremes(m, "blow-by [L/min]", [](const studies::PointResult& p) { return p.blowby_L_per_min; }, key);
  extremes(m, "blow-by [mg/cycle]",
           [](const studies::PointResult& p) { return p.blowby_kg_per_cycle * 1e6; }, key);
  extremes(m, "back flow through the top ring [mg/cycle]",
           [](const studies::PointResult& p) { return p.backflow_kg_per_cycle * 1e6; }, key);
  extremes(m, "peak chamber pressure [bar]",
           [](const studies::PointResult& p) { return p.peak_chamber_pressure_Pa / 1e5; }, key);
  r.tables.push_back(key);
  r.tables.push_back({"Convergence",
                      {{"points", std::to_string(m.points.size())},
                       {"failed", std::to_string(m.failed)},
                       {"not converged (hit the cycle cap)", std::to_string(m.not_converged)},
                       {"wall time [s]", g4(seconds)}}});
  for (const studies::PointResult& p : m.points) {
    if (!p.ok) r.warnings.push_back("point " + at(p) + " failed: " + p.error);
    else if (!p.converged) r.warnings.push_back("point " + at(p) + " did not converge");
  }
  r.pictures = pictures;
  return report_html(r);
}

}  // namespace ringtwist::app
