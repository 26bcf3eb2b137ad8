#pragma once
// The cycle charts as data (no rendering, no VTK): what viz/cycle_plots.hpp draws, for its
// pictures and their tests. Crank angle 0 = TDC of intake, 360 = firing TDC.
#include <string>
#include <vector>

#include "ringgas/cycle_solver.hpp"
#include "viz/line_chart.hpp"

namespace ringtwist::viz {

struct CyclePlotOptions {
  int width = 1200, height = 900;
  bool log_pressure = false;  ///< log pressure axes (default linear)
  std::string title;
};

/// The dead centres of a four-stroke cycle as chart marks: TDC 0, BDC 180, firing TDC 360,
/// BDC 540, TDC 720.
std::vector<XMark> dead_centre_marks();

/// Pressures [bar]: the chamber, the top land and behind the top ring (tens of bar), then the
/// other volumes (a few bar) in a panel of their own.
LineChart pressure_chart(const ringgas::CycleResult& r, const CyclePlotOptions& o);
/// Mass flow rates [g/s]: a panel for the chamber - top land path, one per ring.
LineChart flow_chart(const ringgas::CycleResult& r, const CyclePlotOptions& o);
/// The mass through each path since the cycle's start [mg], panels as flow_chart (trapezoids
/// over the output rows; speed_rpm turns crank angle into time). Throws std::invalid_argument
/// for a speed <= 0.
LineChart cumulative_flow_chart(const ringgas::CycleResult& r, double speed_rpm,
                                const CyclePlotOptions& o);
/// One panel, one curve per ring, value(ring, row).
LineChart ring_chart(const ringgas::CycleResult& r, const std::vector<std::string>& ring_names,
                     const std::string& title, const std::string& y_title, bool log_y,
                     const CyclePlotOptions& o, double (*value)(const ringgas::RingState&));

}  // namespace ringtwist::viz
