#include "integrate/illinois.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace whirl {
namespace {

// cos has its root at π/2 in [0, 2]; the returned end is across (cos ≤ 0) and within the tolerance, and
// the Illinois halving keeps the number of evaluations far below bisection's 41 for 1e-12.
TEST(IllinoisRoot, FindsTheRootFromTheAcrossSideInFewEvaluations) {
  int evaluations = 0;
  const auto value = [&](double t) {
    ++evaluations;
    return std::cos(t);
  };
  const double root = illinois_root(0.0, 2.0, 1.0, std::cos(2.0), 1e-12, 100, value, [](double v) { return v <= 0.0; });
  EXPECT_NEAR(root, std::numbers::pi / 2, 1e-12);
  EXPECT_LE(std::cos(root), 0.0);
  EXPECT_LT(evaluations, 15);
}

// A function that is flat on one side (x³ near 0) still closes the bracket from both sides.
TEST(IllinoisRoot, ClosesTheBracketOnAFlatFunction) {
  const double root = illinois_root(
      -1.0, 0.5, -1.0, 0.125, 1e-10, 200, [](double t) { return t * t * t; }, [](double v) { return v > 0.0; });
  EXPECT_NEAR(root, 0.0, 1e-3);  // x³ is below 1e-9 within 1e-3 of the root
  EXPECT_GE(root, 0.0);
}

}  // namespace
}  // namespace whirl
