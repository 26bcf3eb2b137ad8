#pragma once
// The run report of `ringtwist map --report` (app/run_report.hpp).
#include <string>
#include <vector>

#include "app/run_report.hpp"
#include "ringgas/engine_case.hpp"
#include "studies/engine_map.hpp"

namespace ringtwist::app {

/// The page: the case file, the grid, the extremes of blow-by and back flow with their points,
/// the highest peak pressure, convergence, every failed point's message, and the maps.
std::string map_report_html(const ringgas::EngineCase& e, const std::string& case_file,
                            const studies::MapGrid& grid, const studies::MapResult& m,
                            double seconds, const std::vector<ReportPicture>& pictures);

}  // namespace ringtwist::app
