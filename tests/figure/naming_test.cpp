#include "figure/naming.hpp"

#include <gtest/gtest.h>

namespace whirl {
namespace {

TEST(FigureNaming, OmegaInShortestExactForm) {
  EXPECT_EQ(format_omega(0.55), "0.55");
  EXPECT_EQ(format_omega(0.475), "0.475");
  EXPECT_EQ(format_omega(1.0), "1");
  EXPECT_EQ(format_omega(1.5), "1.5");
  EXPECT_EQ(format_omega(0.1 + 0.2), "0.3");
  EXPECT_EQ(format_omega(0.2 + 0.35 * 1), "0.55");
  EXPECT_EQ(format_omega(0.0), "0");
}

TEST(FigureNaming, FilesFollowTheDesign) {
  EXPECT_EQ(figure_filename("pd", FigureKind::orbit, 0.55, "svg"), "pd-orbit-0.55.svg");
  EXPECT_EQ(figure_filename("tvs", FigureKind::cascade, std::nullopt, "png"), "tvs-cascade.png");
  EXPECT_EQ(figure_filename("pd-mean", FigureKind::bifurcation_x, std::nullopt, "png"), "pd-mean-bifurcation-x.png");
  EXPECT_EQ(figure_filename("pd", FigureKind::full_spectrum, 0.475, "png"), "pd-full-spectrum-0.475.png");
  EXPECT_EQ(compare_filename(FigureKind::bifurcation_x, "svg"), "compare-bifurcation-x.svg");
  EXPECT_EQ(compare_filename("regimes", "png"), "compare-regimes.png");
}

TEST(FigureNaming, EveryKindHasItsDesignName) {
  EXPECT_EQ(kind_name(FigureKind::bifurcation_y), "bifurcation-y");
  EXPECT_EQ(kind_name(FigureKind::spectrum), "spectrum");
  EXPECT_EQ(kind_name(FigureKind::poincare), "poincare");
  EXPECT_EQ(kind_name(FigureKind::contact), "contact");
  EXPECT_EQ(kind_name(FigureKind::mathieu), "mathieu");
  EXPECT_EQ(kind_name(FigureKind::multipliers), "multipliers");
}

}  // namespace
}  // namespace whirl
