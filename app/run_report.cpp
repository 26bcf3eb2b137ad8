#include "app/run_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/build_versions.hpp"
#include "viz/renderer_info.hpp"

namespace ringtwist::app {

std::string base64(std::string_view in) {
  static const char* kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string html_escape(std::string_view t) {
  std::string out;
  out.reserve(t.size());
  for (char c : t) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  return out;
}

std::string g4(double v) {
  if (!std::isfinite(v)) return "not available";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::vector<std::pair<std::string, std::string>> build_versions() {
  std::vector<std::pair<std::string, std::string>> v;
  v.emplace_back("ringtwist", std::string(RINGTWIST_VERSION) + " (commit " + RINGTWIST_GIT_COMMIT + ")");
#if defined(__clang__)
  v.emplace_back("compiler", std::string("clang ") + __clang_version__);
#elif defined(__GNUC__)
  v.emplace_back("compiler", std::string("GCC ") + __VERSION__);
#endif
  // "Name version|Name version|..." from the build (app/CMakeLists.txt)
  std::stringstream s(RINGTWIST_LIBRARY_VERSIONS);
  std::string item;
  while (std::getline(s, item, '|')) {
    const std::size_t b = item.find_first_not_of(' ');
    if (b == std::string::npos) continue;
    item = item.substr(b);
    const std::size_t sp = item.rfind(' ');
    if (sp == std::string::npos) continue;
    v.emplace_back(item.substr(0, sp), item.substr(sp + 1));
  }
  try {
    v.emplace_back("renderer", viz::renderer_version_text());
  } catch (const std::exception& e) {  // a report without pictures needs no renderer
    v.emplace_back("renderer", std::string("not loaded: ") + e.what());
  }
  return v;
}

std::string command_line_text() {
  std::ifstream f("/proc/self/cmdline", std::ios::binary);
  std::string s, arg;
  while (std::getline(f, arg, '\0')) {
    if (!s.empty()) s += ' ';
    s += arg.find_first_of(" \t'\"") == std::string::npos ? arg : "'" + arg + "'";
  }
  return s;
}

std::string file_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("report: cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string report_html(const RunReport& r) {
  static const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       // No script, no remote resource: the page stands alone.
       "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
       "style-src 'unsafe-inline'\">\n<title>"
    << html_escape(r.title)
    << "</title>\n<style>\n"
       "body{font-family:sans-serif;margin:2em auto;max-width:1250px;color:#111;padding:0 1em}\n"
       "h1{font-size:1.5em}h2{font-size:1.2em;border-bottom:1px solid #ccc;padding-bottom:.2em}\n"
       "table{border-collapse:collapse;margin:.5em 0 1em}td,th{border:1px solid #ccc;"
       "padding:.25em .6em;text-align:left;vertical-align:top}td.v{font-variant-numeric:"
       "tabular-nums}\npre{background:#f6f6f6;padding:.8em;overflow-x:auto;font-size:.85em}\n"
       "figure{margin:1em 0}img{max-width:100%;height:auto;border:1px solid #ddd}\n"
       "figcaption{font-size:.9em;color:#333}.warn{color:#8a3b00}\n</style>\n</head>\n<body>\n";
  h << "<h1>" << html_escape(r.title) << "</h1>\n";
  if (!r.command_line.empty())
    h << "<p>Command: <code>" << html_escape(r.command_line) << "</code></p>\n";
  h << "<h2>Warnings</h2>\n";
  if (r.warnings.empty()) {
    h << "<p>None.</p>\n";
  } else {
    h << "<ul class=\"warn\">\n";
    for (const std::string& w : r.warnings) h << "<li>" << html_escape(w) << "</li>\n";
    h << "</ul>\n";
  }
  for (const ReportTable& t : r.tables) {
    h << "<h2>" << html_escape(t.heading) << "</h2>\n<table>\n";
    for (const auto& [k, v] : t.rows)
      h << "<tr><th>" << html_escape(k) << "</th><td class=\"v\">" << html_escape(v)
        << "</td></tr>\n";
    h << "</table>\n";
  }
  if (!r.pictures.empty()) h << "<h2>Pictures</h2>\n";
  for (const ReportPicture& p : r.pictures) {
    if (p.png.compare(0, kPngSignature.size(), kPngSignature) != 0)
      throw std::invalid_argument("report: picture \"" + p.caption + "\" is not a PNG image");
    h << "<figure><img alt=\"" << html_escape(p.caption) << "\" src=\"data:image/png;base64,"
      << base64(p.png) << "\"><figcaption>" << html_escape(p.caption)
      << "</figcaption></figure>\n";
  }
  if (!r.case_text.empty())
    h << "<h2>Inputs: " << html_escape(r.case_file) << "</h2>\n<pre>" << html_escape(r.case_text)
      << "</pre>\n";
  h << "<h2>Versions</h2>\n<table>\n";
  for (const auto& [k, v] : build_versions())
    h << "<tr><th>" << html_escape(k) << "</th><td>" << html_escape(v) << "</td></tr>\n";
  h << "</table>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace ringtwist::app
