#include "report/verdict.hpp"

#include <gtest/gtest.h>

#include <string>

namespace whirl {
namespace {

TEST(Verdict, WordsAreThoseOfSummaryJson) {
  EXPECT_EQ(std::string(to_string(Verdict::reproduced)), "reproduced");
  EXPECT_EQ(std::string(to_string(Verdict::partly_reproduced)), "partly reproduced");
  EXPECT_EQ(std::string(to_string(Verdict::not_found)), "not found");
  EXPECT_EQ(std::string(to_string(Verdict::shown)), "shown");
}

// templates/report.css styles the four badge classes (.badge-reproduced, .badge-partial, …).
TEST(Verdict, EachHasTheBadgeClassOfThePage) {
  EXPECT_EQ(std::string(css_class(Verdict::reproduced)), "reproduced");
  EXPECT_EQ(std::string(css_class(Verdict::partly_reproduced)), "partial");
  EXPECT_EQ(std::string(css_class(Verdict::not_found)), "not-found");
  EXPECT_EQ(std::string(css_class(Verdict::shown)), "beyond");
}

}  // namespace
}  // namespace whirl
