#include "figure/markup.hpp"

#include <gtest/gtest.h>

namespace whirl {
namespace {

TEST(Markup, SubscriptTakesOneCodePoint) {
  auto runs = parse_markup("ω/ω_n");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].text, "ω/ω");
  EXPECT_EQ(runs[0].level, 0);
  EXPECT_EQ(runs[1].text, "n");
  EXPECT_EQ(runs[1].level, -1);
}

TEST(Markup, BracesGroupAndSuperscriptsRise) {
  auto runs = parse_markup("10^{−3} s");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[1].text, "−3");
  EXPECT_EQ(runs[1].level, 1);
  EXPECT_EQ(runs[2].text, " s");
  EXPECT_EQ(parse_markup("x_{max}")[1].text, "max");
  EXPECT_EQ(parse_markup("P_2")[1].text, "2");
  EXPECT_EQ(parse_markup("x_ε")[1].text, "ε");  // a two-byte code point stays whole
}

TEST(Markup, BackslashEscapesAndPlainTextDropsMarkup) {
  EXPECT_EQ(markup_plain("a\\_b"), "a_b");
  EXPECT_EQ(markup_plain("max |μ_F|"), "max |μF|");
  EXPECT_EQ(markup_plain("x′"), "x′");
  EXPECT_EQ(utf8_length("Ω/5"), 3u);
}

}  // namespace
}  // namespace whirl
