#include "io/json_file.hpp"

#include <fstream>
#include <stdexcept>

namespace ringtwist::io {

nlohmann::json read_json_file(const std::string& file, const std::string& what) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open the " + what);
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": not valid JSON: " + e.what());
  }
}

}  // namespace ringtwist::io
