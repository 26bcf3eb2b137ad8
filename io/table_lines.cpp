#include "io/table_lines.hpp"

namespace ringtwist::io {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}
}  // namespace

bool next_table_line(std::istream& in, TableLine& line) {
  std::string raw;
  while (std::getline(in, raw)) {
    ++line.number;
    line.text = trim(raw.substr(0, raw.find('#')));
    if (line.text.empty()) continue;
    const auto comma = line.text.find(',');
    line.has_comma = comma != std::string::npos;
    line.first = trim(line.text.substr(0, comma));
    line.second = line.has_comma ? trim(line.text.substr(comma + 1)) : "";
    return true;
  }
  return false;
}

}  // namespace ringtwist::io
