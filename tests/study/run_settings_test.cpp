#include "study/run_settings.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace whirl {
namespace {

TEST(RunSettings, GridRangeHasExactEndsAndEvenSteps) {
  std::string error;
  const std::optional<GridRange> r = parse_grid_range("0.5:0.9:5", "--omega", 100, error);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->count, 5);
  const std::vector<double> v = r->values();
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v.front(), 0.5);
  EXPECT_EQ(v.back(), 0.9);  // exactly TO, not 0.5 + 4 · 0.1
  EXPECT_DOUBLE_EQ(v[2], 0.7);
}

TEST(RunSettings, GridRangeNamesTheOptionAndTheTextOfABadRange) {
  const auto error_of = [](const std::string& text) {
    std::string error;
    return parse_grid_range(text, "--param model.U", 10, error) ? std::string("no error") : error;
  };
  EXPECT_EQ(error_of("0:1"), "--param model.U must be FROM:TO:COUNT (got 0:1)");
  EXPECT_EQ(error_of("0:1:2:3"), "--param model.U must be FROM:TO:COUNT (got 0:1:2:3)");
  EXPECT_EQ(error_of("a:1:3"), "--param model.U must be FROM:TO:COUNT with numbers (got a:1:3)");
  EXPECT_EQ(error_of("0:1:3x"), "--param model.U must be FROM:TO:COUNT with numbers (got 0:1:3x)");
  EXPECT_EQ(error_of("1:0:3"), "--param model.U must be FROM:TO:COUNT with FROM < TO, finite (got 1:0:3)");
  EXPECT_EQ(error_of("0:inf:3"), "--param model.U must be FROM:TO:COUNT with FROM < TO, finite (got 0:inf:3)");
  EXPECT_EQ(error_of("0:1:1"), "--param model.U must be FROM:TO:COUNT with COUNT in [2, 10] (got 0:1:1)");
  EXPECT_EQ(error_of("0:1:11"), "--param model.U must be FROM:TO:COUNT with COUNT in [2, 10] (got 0:1:11)");
}

TEST(RunSettings, OmegaRangeStaysWithinTheSpeedsARunResolves) {
  std::string error;
  EXPECT_TRUE(parse_omega_range("0.001:1000:100000", error)) << error;
  EXPECT_FALSE(parse_omega_range("0:1:5", error));
  EXPECT_EQ(error, "--omega needs 0.001 ≤ FROM < TO ≤ 1000, the speed ratios a run can resolve (got 0:1:5)");
  EXPECT_FALSE(parse_omega_range("0.1:2000:5", error));
  EXPECT_FALSE(parse_omega_range("0.1:1:100001", error));
  EXPECT_EQ(error, "--omega must be FROM:TO:COUNT with COUNT in [2, 100000] (got 0.1:1:100001)");
}

TEST(RunSettings, DirectionsAreUpDownOrBothUpThenDown) {
  const std::vector<Direction> study{Direction::down};
  EXPECT_EQ(requested_directions("", study), study);
  EXPECT_EQ(requested_directions("up", study), (std::vector<Direction>{Direction::up}));
  EXPECT_EQ(requested_directions("both", study), (std::vector<Direction>{Direction::up, Direction::down}));
  EXPECT_EQ(requested_directions("sideways", study), std::nullopt);
  EXPECT_EQ(direction_named("down"), Direction::down);
  EXPECT_EQ(direction_named("Down"), std::nullopt);
}

}  // namespace
}  // namespace whirl
