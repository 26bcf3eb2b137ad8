#pragma once
// The run report of `ringtwist areas --report` (app/run_report.hpp).
#include <string>

#include "app/run_report.hpp"
#include "mesh/area_matrix.hpp"
#include "mesh/ring_case.hpp"

namespace ringtwist::app {

/// The page: the case, the grid and the matrices' key numbers, the warnings and the pictures
/// (PNG bytes of the surfaces above and below).
std::string areas_report_html(const mesh::RingCase& c, const std::string& case_file,
                              const mesh::AreaMatrices& a, double seconds,
                              const std::string& png_above, const std::string& png_below);

}  // namespace ringtwist::app
