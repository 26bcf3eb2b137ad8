#pragma once
// Reading an engine case (TOML) into ringgas::EngineCase. Units are in the field names; files
// it names (ring cases, area matrices, pressure traces) are relative to the case file. Twist-mode
// rings take their area matrices from `areas_file` (checked against the ring case) or compute
// them from the ring case. Errors name the file, line and field. Format: docs/case_files.md.
#include <string>

#include "ringgas/engine_case.hpp"

namespace ringtwist::app {

struct EngineCaseReadOptions {
  int area_threads = 0;  ///< threads for area matrices computed on the fly
};

ringgas::EngineCase read_engine_case(const std::string& file, const EngineCaseReadOptions& o = {});

/// Ring case files of the rings, in pack order (for the FE post-pass).
std::vector<std::string> ring_case_files(const std::string& engine_case_file);

}  // namespace ringtwist::app
