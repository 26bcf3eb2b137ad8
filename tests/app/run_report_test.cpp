// The run report's page (app/run_report.hpp): base64 as RFC 4648 gives it, text escaped, every
// picture embedded, nothing referenced outside the page, a non-PNG picture refused.
#include <gtest/gtest.h>

#include <string>

#include "app/run_report.hpp"

namespace ringtwist::app {
namespace {

TEST(RunReport, Base64MatchesRfc4648) {  // RFC 4648, section 10
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(RunReport, ThePageEmbedsEveryPictureAndEscapesText) {
  RunReport r;
  r.title = "ringtwist cycle: <test> & \"quotes\"";
  r.case_file = "case.toml";
  r.case_text = "name = \"a < b\"\n";
  r.tables.push_back({"Key numbers", {{"blow-by [mg/cycle]", "1.037"}}});
  r.warnings.push_back("the cycles did not converge");
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + "rest";
  r.pictures = {{"one", png}, {"two", png}};
  const std::string h = report_html(r);
  EXPECT_NE(h.find("<title>ringtwist cycle: &lt;test&gt; &amp; &quot;quotes&quot;</title>"),
            std::string::npos);
  EXPECT_NE(h.find("name = &quot;a &lt; b&quot;"), std::string::npos);
  EXPECT_NE(h.find("the cycles did not converge"), std::string::npos);
  EXPECT_NE(h.find("<td class=\"v\">1.037</td>"), std::string::npos);
  const std::string uri = "src=\"data:image/png;base64," + base64(png) + "\"";
  std::size_t n = 0;
  for (std::size_t at = h.find(uri); at != std::string::npos; at = h.find(uri, at + 1)) ++n;
  EXPECT_EQ(n, 2u);
  EXPECT_EQ(h.find("http://"), std::string::npos);
  EXPECT_EQ(h.find("https://"), std::string::npos);
  EXPECT_EQ(h.find("<script"), std::string::npos);
  r.pictures.push_back({"not a picture", "GIF89a"});
  EXPECT_THROW(report_html(r), std::invalid_argument);
}

}  // namespace
}  // namespace ringtwist::app
