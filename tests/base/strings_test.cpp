#include "base/strings.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace whirl {
namespace {

using Fields = std::vector<std::string>;

TEST(Strings, SplitKeepsEmptyFieldsIncludingATrailingOne) {
  EXPECT_EQ(split("a,,b,", ','), (Fields{"a", "", "b", ""}));
  EXPECT_EQ(split("omega", ','), (Fields{"omega"}));
  EXPECT_EQ(split(",", ','), (Fields{"", ""}));
  EXPECT_TRUE(split("", ',').empty());
  EXPECT_EQ(split("controller.pd.p", '.'), (Fields{"controller", "pd", "p"}));
}

TEST(Strings, JoinPutsTheSeparatorBetweenNeighboursOnly) {
  EXPECT_EQ(join({"pd", "tvs"}, ", "), "pd, tvs");
  EXPECT_EQ(join({"a", "", "b"}, ", "), "a, , b");
  EXPECT_EQ(join({"", "b"}, "|"), "|b");  // an empty first item still gets its separator
  EXPECT_EQ(join({"only"}, ", "), "only");
  EXPECT_EQ(join({}, ", "), "");
  // join undoes split.
  EXPECT_EQ(join(split("a,,b,", ','), ","), "a,,b,");
}

TEST(Strings, TrimRemovesSpacesTabsAndLineEndsAtBothEnds) {
  EXPECT_EQ(trim("  a b \t\r\n"), "a b");
  EXPECT_EQ(trim("\n\tx"), "x");
  EXPECT_EQ(trim(" \t\r\n "), "");
  EXPECT_EQ(trim(""), "");
  EXPECT_EQ(trim("inner  space"), "inner  space");
}

}  // namespace
}  // namespace whirl
