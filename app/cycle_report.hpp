#pragma once
// The run report of `ringtwist cycle --report` (app/run_report.hpp).
#include <string>
#include <vector>

#include "app/run_report.hpp"
#include "ringgas/cycle_solver.hpp"
#include "ringgas/engine_case.hpp"

namespace ringtwist::app {

/// The page: the case file, blow-by, back flow, peaks, convergence, ring collapse, warnings and
/// the pictures (caption, PNG bytes).
std::string cycle_report_html(const ringgas::EngineCase& e, const std::string& case_file,
                              const ringgas::CycleResult& r, double seconds,
                              const std::vector<ReportPicture>& pictures);

}  // namespace ringtwist::app
