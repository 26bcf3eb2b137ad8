#pragma once
// Reading a JSON result file back, with errors that name the file.
#include <nlohmann/json.hpp>
#include <string>

namespace ringtwist::io {

/// The parsed file. Throws std::runtime_error "FILE: cannot open the <what>" or
/// "FILE: not valid JSON: ..." (what: e.g. "area-matrix file").
nlohmann::json read_json_file(const std::string& file, const std::string& what);

}  // namespace ringtwist::io
