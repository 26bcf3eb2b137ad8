#include "app/cycle_report.hpp"

#include <algorithm>

#include "studies/operating_point.hpp"

namespace ringtwist::app {

namespace {
struct Peak {
  double value = -1e300, angle = 0.0;
};
}  // namespace

std::string cycle_report_html(const ringgas::EngineCase& e, const std::string& case_file,
                              const ringgas::CycleResult& r, double seconds,
                              const std::vector<ReportPicture>& pictures) {
  RunReport rep;
  rep.title = "ringtwist cycle: " + e.name + ", " + g4(e.speed_rpm) + " rpm, " +
              g4(studies::vacuum_inHg(e.manifold_pressure_Pa)) + " inHg manifold vacuum";
  rep.command_line = command_line_text();
  rep.case_file = case_file;
  rep.case_text = file_text(case_file);
  ReportTable key{"Key numbers", {}};
  key.rows = {{"blow-by [mg/cycle]", g4(r.blowby_kg_per_cycle * 1e6)},
              {"blow-by [L/min, 0 degC, 1 atm]", g4(r.blowby_L_per_min)},
              {"back flow through the top ring [mg/cycle]", g4(r.backflow_kg_per_cycle * 1e6)},
              {"top-land crevice back flow [mg/cycle]",
               g4(r.top_land_crevice_backflow_kg_per_cycle * 1e6)}};
  Peak chamber;
  std::vector<Peak> volumes(r.volume_names.size());
  for (const ringgas::CycleRow& row : r.rows) {
    if (row.chamber_pressure_Pa > chamber.value) chamber = {row.chamber_pressure_Pa, row.crank_angle_deg};
    for (std::size_t k = 0; k < volumes.size(); ++k)
      if (row.volume_pressure_Pa[k] > volumes[k].value)
        volumes[k] = {row.volume_pressure_Pa[k], row.crank_angle_deg};
  }
  if (!r.rows.empty()) {
    key.rows.push_back({"peak chamber pressure [bar]",
                        g4(chamber.value / 1e5) + " at " + g4(chamber.angle) + " deg"});
    for (std::size_t k = 0; k < volumes.size(); ++k)
      key.rows.push_back({"peak pressure, " + r.volume_names[k] + " [bar]",
                          g4(volumes[k].value / 1e5) + " at " + g4(volumes[k].angle) + " deg"});
  }
  for (std::size_t k = 0; k < e.rings.size() && k < r.collapse_deg.size(); ++k)
    key.rows.push_back({e.rings[k].name + ": collapse (face path open) [crank deg]",
                        g4(r.collapse_deg[k])});
  for (std::size_t k = 0; k < e.rings.size() && k < r.friction_power_W.size(); ++k)
    key.rows.push_back({e.rings[k].name + ": friction power [W]", g4(r.friction_power_W[k])});
  rep.tables.push_back(key);
  const double last_change = r.cycle_change.empty() ? 0.0 : r.cycle_change.back();
  rep.tables.push_back(
      {"Convergence",
       {{"cycles", std::to_string(r.cycles)},
        {"converged", r.converged ? "yes" : "no"},
        {"last cycle's change over its tolerance", g4(last_change)},
        {"mass residual (relative)", g4(r.mass_residual_rel)},
        {"wall time [s]", g4(seconds)}}});
  if (!r.converged)
    rep.warnings.push_back("the cycles did not converge in " + std::to_string(r.cycles) +
                           " cycles (last change " + g4(last_change) +
                           " x the tolerance): the results are of the last cycle run");
  for (std::size_t k = 0; k < e.rings.size() && k < r.clamped_outputs.size(); ++k)
    if (r.clamped_outputs[k] > 0)
      rep.warnings.push_back(e.rings[k].name + ": " + std::to_string(r.clamped_outputs[k]) +
                             " output steps had (F, M) outside the area matrices (clamped to "
                             "their edge)");
  rep.pictures = pictures;
  return report_html(rep);
}

}  // namespace ringtwist::app
