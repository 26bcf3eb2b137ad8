#pragma once
// `--report`: one self-contained HTML page per run (DIR/report.html) that an engineer can read
// and pass on: the inputs (the case file as read, with its units), the key numbers, the
// warnings, every picture (embedded as base64 PNG data, so the page needs no other file and no
// network) and the versions of ringtwist and its libraries. VTK-free: pictures come in as PNG
// bytes (viz::encode_png).
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ringtwist::app {

struct ReportTable {
  std::string heading;
  std::vector<std::pair<std::string, std::string>> rows;  ///< quantity (with its unit), value
};

struct ReportPicture {
  std::string caption;
  std::string png;  ///< the PNG file's bytes
};

struct RunReport {
  std::string title;         ///< e.g. "ringtwist cycle: Ford 5.4 L V8, 2000 rpm"
  std::string command_line;  ///< how the run was started
  std::string case_file;     ///< path of the case, and its text (shown verbatim)
  std::string case_text;
  std::vector<ReportTable> tables;
  std::vector<std::string> warnings;
  std::vector<ReportPicture> pictures;
};

/// Standard base64 (RFC 4648, with padding) of bytes.
std::string base64(std::string_view bytes);
/// Text made safe inside HTML (& < > " ').
std::string html_escape(std::string_view text);
/// The page. Every picture must be PNG bytes (checked: std::invalid_argument otherwise).
std::string report_html(const RunReport& r);

/// ringtwist's version and the libraries it was built with (and the renderer's, which loads the
/// renderer module: call it only when the report has pictures).
std::vector<std::pair<std::string, std::string>> build_versions();

/// This process's command line as one string (from /proc/self/cmdline), for the report.
std::string command_line_text();
/// The text of a file, for the report (throws std::runtime_error naming it if unreadable).
std::string file_text(const std::string& path);

/// A number as "%.4g" (and "nan" never: a value that is not finite reads "not available").
std::string g4(double v);

}  // namespace ringtwist::app
