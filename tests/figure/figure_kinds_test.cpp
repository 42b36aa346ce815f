// figure/figure_kinds.hpp's table: the enum, the names and the study's kinds all come from it, and every 2D kind has
// a sample figure for the layout and format checks (tests/render/sample_figures.hpp).
#include "figure/figure_kinds.hpp"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "../render/sample_figures.hpp"
#include "figure/naming.hpp"

namespace whirl {
namespace {

TEST(FigureKinds, TheTableGivesTheEnumTheNamesAndTheRequestableKinds) {
  for (std::size_t i = 0; i < figure_kind_count; ++i) {
    const FigureKindInfo& row = figure_kind_table[i];
    EXPECT_EQ(static_cast<std::size_t>(row.kind), i) << row.name;
    EXPECT_EQ(kind_name(row.kind), row.name);
    EXPECT_EQ(figure_kind_named(row.name), row.kind);
  }
  // A study asks for the requestable rows, in the table's order; the others come with the kind they name.
  std::vector<FigureKind> requestable;
  for (const FigureKindInfo& row : figure_kind_table)
    if (row.requestable()) requestable.push_back(row.kind);
  EXPECT_EQ(std::vector<FigureKind>(requestable_figure_kinds.begin(), requestable_figure_kinds.end()), requestable);
  EXPECT_FALSE(figure_kind_info(FigureKind::orbit_3d).requestable());
  EXPECT_EQ(figure_kind_info(FigureKind::radius).requested_by, FigureKind::orbit);
  EXPECT_EQ(figure_kind_info(FigureKind::cascade).drawing, FigureDrawing::scene);
  EXPECT_TRUE(figure_kind_info(FigureKind::bifurcation_x).filed_in(FigureSection::compare));
  EXPECT_TRUE(figure_kind_info(FigureKind::bifurcation_x).filed_in(FigureSection::controller));
  EXPECT_FALSE(figure_kind_info(FigureKind::runup).filed_in(FigureSection::controller));
  EXPECT_EQ(section_name(FigureSection::compare), "compare");
}

TEST(FigureKinds, Every2DKindHasASampleFigure) {
  std::set<std::string> samples;
  for (const auto& [name, fig] : test::every_2d_figure(Preset::screen)) samples.insert(name);
  for (const FigureKindInfo& row : figure_kind_table)
    if (row.drawing == FigureDrawing::plot) {
      EXPECT_TRUE(samples.count(std::string(row.name)))
          << "figure kind " << row.name << " has no sample in tests/render/sample_figures.hpp";
    }
  // And no sample of a kind the table does not have (a comparison figure is named compare-<kind>).
  for (const std::string& name : samples) {
    const std::string kind = name.starts_with("compare-") ? name.substr(8) : name;
    EXPECT_TRUE(figure_kind_named(kind).has_value()) << name;
  }
}

}  // namespace
}  // namespace whirl
