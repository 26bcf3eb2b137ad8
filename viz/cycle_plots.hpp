#pragma once
// Cycle plots (seed Fig. 84-87), VTK charts rendered off-screen: pressures of every volume vs
// crank angle (log or linear), ring positions / scaled area ratios vs crank angle, mass flow
// rates of every path.
#include <string>
#include <vector>

#include "ringgas/cycle_solver.hpp"
#include "viz/image.hpp"

namespace ringtwist::viz {

struct CyclePlotOptions {
  int width = 1200, height = 900;
  bool log_pressure = true;
  std::string title;
};

/// `ring_names` and `clearances_m` (side clearance of each ring) label the position plot.
Image render_pressure_plot(const ringgas::CycleResult& r, const CyclePlotOptions& o);
Image render_position_plot(const ringgas::CycleResult& r,
                           const std::vector<std::string>& ring_names, const CyclePlotOptions& o);
Image render_flow_plot(const ringgas::CycleResult& r, const CyclePlotOptions& o);
/// With lubrication (seed Fig. 24-27): each ring's minimum oil-film thickness [um] (log axis:
/// the dead centres' sub-micron films beside mid-stroke's microns)...
Image render_film_plot(const ringgas::CycleResult& r, const std::vector<std::string>& ring_names,
                       const CyclePlotOptions& o);
/// ... and each ring's liner friction force [N] (up +).
Image render_friction_plot(const ringgas::CycleResult& r,
                           const std::vector<std::string>& ring_names, const CyclePlotOptions& o);

}  // namespace ringtwist::viz
