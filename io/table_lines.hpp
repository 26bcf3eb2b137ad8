#pragma once
// The lines of a two-column input table (a pressure trace, a measured bore radius): '#' starts
// a comment, blank lines are skipped, and each line is split at its first comma into two fields
// with the blanks around them trimmed. The readers give the fields their meaning and errors.
#include <istream>
#include <string>

namespace ringtwist::io {

struct TableLine {
  int number = 0;         ///< 1-based line number in the file
  std::string text;       ///< the line without its comment, trimmed
  std::string first;      ///< before the first comma (the whole text if there is none)
  std::string second;     ///< after it ("" if there is none)
  bool has_comma = false;
};

/// Reads on to the next line that is not blank or a comment; false at the end of the input.
/// `line.number` carries the count across calls (start it at 0).
bool next_table_line(std::istream& in, TableLine& line);

}  // namespace ringtwist::io
