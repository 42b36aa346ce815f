#include "base/check.hpp"

#include <gtest/gtest.h>

#include <string>

namespace whirl {
namespace {

TEST(Check, AHoldingInvariantDoesNothing) {
  int evaluated = 0;
  WHIRL_ASSERT(++evaluated == 1, "evaluated once");
  EXPECT_EQ(evaluated, 1);  // the condition is evaluated exactly once
}

TEST(CheckDeathTest, ABrokenInvariantAbortsNamingTheConditionAndTheMessage) {
  const std::string controller = "pd";
  EXPECT_DEATH(WHIRL_ASSERT(controller == "tvs", "no results for controller " + controller),
               "internal error at .*check_test.cpp:[0-9]+: no results for controller pd \\(controller == \"tvs\"\\)");
}

}  // namespace
}  // namespace whirl
