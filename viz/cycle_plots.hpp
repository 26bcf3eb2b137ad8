#pragma once
// Cycle plots (seed Fig. 84-87) over the crank angle of the last cycle, the dead centres marked
// (0 and 720: TDC of intake, 360: firing TDC, 180 and 540: BDC): pressures (the chamber and top
// land, then the inter-ring lands), ring positions / scaled area ratios, mass flow rates (a
// panel for the chamber - top land exchange and one per ring) and the cumulative mass through
// every path, and with lubrication the oil film and friction.
#include <string>
#include <vector>

#include "ringgas/cycle_solver.hpp"
#include "viz/image.hpp"
#include "viz/cycle_charts.hpp"
#include "viz/line_chart.hpp"

namespace ringtwist::viz {


Image render_pressure_plot(const ringgas::CycleResult& r, const CyclePlotOptions& o,
                           LineChartInfo* info = nullptr);
Image render_position_plot(const ringgas::CycleResult& r,
                           const std::vector<std::string>& ring_names, const CyclePlotOptions& o);
Image render_flow_plot(const ringgas::CycleResult& r, const CyclePlotOptions& o,
                       LineChartInfo* info = nullptr);
/// The mass through every path since the cycle's start [mg] (positive toward the crankcase),
/// panels as the flow plot; speed_rpm turns crank angle into time. Throws
/// std::invalid_argument for a speed <= 0.
Image render_cumulative_flow_plot(const ringgas::CycleResult& r, double speed_rpm,
                                  const CyclePlotOptions& o, LineChartInfo* info = nullptr);
/// With lubrication (seed Fig. 24-27): each ring's minimum oil-film thickness [um] (log axis:
/// the dead centres' sub-micron films beside mid-stroke's microns)...
Image render_film_plot(const ringgas::CycleResult& r, const std::vector<std::string>& ring_names,
                       const CyclePlotOptions& o);
/// ... and each ring's liner friction force [N] (up +).
Image render_friction_plot(const ringgas::CycleResult& r,
                           const std::vector<std::string>& ring_names, const CyclePlotOptions& o);

}  // namespace ringtwist::viz
