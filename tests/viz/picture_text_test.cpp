// The VTK-free rules of the pictures' texts: numbers no finer than the model resolves, axis
// ticks inside their range, the label checks themselves.
#include <gtest/gtest.h>

#include <cmath>

#include "viz/axis_ticks.hpp"
#include "viz/text_boxes.hpp"
#include "viz/value_text.hpp"

namespace ringtwist::viz {
namespace {

TEST(ResolvedText, NearZeroIsZeroAndNoDigitFinerThanTheResolution) {
  const double res = 0.003;  // mrad: a corner moving 10 nm on a 3.5 mm section
  EXPECT_EQ(resolved_text(-2.72e-6, res), "0");
  EXPECT_EQ(resolved_text(-0.00014, res), "0");
  EXPECT_EQ(resolved_text(0.0015, res), "0.002");  // half the resolution rounds away from 0
  EXPECT_EQ(resolved_text(-5.6612, res), "-5.66");
  EXPECT_EQ(resolved_text(-0.0417, res), "-0.042");
  EXPECT_EQ(resolved_text(12.345, res), "12.3");
  EXPECT_EQ(resolved_text(1234.5, res), "1230");
  EXPECT_EQ(resolved_text(1234.5, 10.0, 6), "1230");
  EXPECT_EQ(resolved_text(1234.5, 1.0, 6), "1235");
  EXPECT_EQ(resolved_text(0.0, res), "0");
  EXPECT_THROW(resolved_text(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(resolved_text(1.0, std::nan("")), std::invalid_argument);
}

TEST(AxisTicks, RoundNumbersInsideTheRangeAtMostAsManyAsAsked) {
  struct Case {
    double lo, hi;
    int max;
    bool log;
  };
  for (const Case& c : {Case{0, 720, 9, false}, Case{0.93, 38.2, 6, false},
                        Case{-6.61, 9.86, 8, false}, Case{1.0001, 1.0009, 5, false},
                        Case{1e-3, 12.0, 6, true}, Case{2.0, 7.0, 5, true},
                        Case{-2.2e-9, 3.1e-9, 6, false}}) {
    const std::vector<Tick> t = axis_ticks(c.lo, c.hi, c.max, c.log);
    ASSERT_GE(t.size(), 2u) << c.lo << " " << c.hi;
    EXPECT_LE(static_cast<int>(t.size()), c.max) << c.lo << " " << c.hi;
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_GE(t[i].value, c.lo - 1e-12 * std::abs(c.lo)) << t[i].text;
      EXPECT_LE(t[i].value, c.hi + 1e-12 * std::abs(c.hi)) << t[i].text;
      EXPECT_NE(t[i].text, "-0");
      if (i > 0) {
        EXPECT_NE(t[i].text, t[i - 1].text);  // distinct labels
      }
    }
  }
  const std::vector<Tick> crank = axis_ticks(0, 720, 9, false);
  EXPECT_EQ(crank.front().text, "0");
  EXPECT_EQ(crank.back().text, "700");  // steps of 100 (9 ticks of 90 are not a round step)
  double lo = 5.0, hi = 5.0;
  axis_range(lo, hi, false);
  EXPECT_LT(lo, 5.0);
  EXPECT_GT(hi, 5.0);
}

TEST(LabelProblems, OutsideItsViewportAndOverlapsAreNamed) {
  const PixelBox panel{0, 0, 100, 50};
  EXPECT_TRUE(label_problems({{"a", {1, 1, 20, 10}, panel}, {"b", {30, 1, 50, 10}, panel}}).empty());
  const auto clipped = label_problems({{"twist = 1.1 mrad", {80, 1, 120, 10}, panel}});
  ASSERT_EQ(clipped.size(), 1u);
  EXPECT_NE(clipped[0].find("twist = 1.1 mrad"), std::string::npos);
  const auto overlap = label_problems({{"a", {1, 1, 20, 10}, panel}, {"b", {15, 5, 30, 12}, panel}});
  ASSERT_EQ(overlap.size(), 1u);
  EXPECT_NE(overlap[0].find("overlap"), std::string::npos);
  // Touching edges do not overlap (x1 exclusive).
  EXPECT_TRUE(label_problems({{"a", {1, 1, 20, 10}, panel}, {"b", {20, 1, 30, 10}, panel}}).empty());
}

}  // namespace
}  // namespace ringtwist::viz
