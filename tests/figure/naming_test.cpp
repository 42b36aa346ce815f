#include "figure/naming.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <string>
#include <vector>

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

TEST(FigureNaming, IdsFollowTheDesign) {
  EXPECT_EQ(figure_stem("pd", FigureKind::orbit, 0.55), "pd-orbit-0.55");
  EXPECT_EQ(figure_stem("tvs", FigureKind::cascade), "tvs-cascade");
  EXPECT_EQ(figure_stem("pd-mean", FigureKind::bifurcation_x), "pd-mean-bifurcation-x");
  EXPECT_EQ(figure_stem("pd", FigureKind::full_spectrum, 0.475), "pd-full-spectrum-0.475");
  EXPECT_EQ(compare_stem(FigureKind::bifurcation_x), "compare-bifurcation-x");
  EXPECT_EQ(compare_stem(FigureKind::regimes), "compare-regimes");
  EXPECT_EQ(map_stem("tvs", "P2"), "tvs-map-P2");
}

TEST(FigureNaming, EveryKindHasItsDesignName) {
  EXPECT_EQ(kind_name(FigureKind::bifurcation_y), "bifurcation-y");
  EXPECT_EQ(kind_name(FigureKind::spectrum), "spectrum");
  EXPECT_EQ(kind_name(FigureKind::poincare), "poincare");
  EXPECT_EQ(kind_name(FigureKind::contact), "contact");
  EXPECT_EQ(kind_name(FigureKind::mathieu), "mathieu");
  EXPECT_EQ(kind_name(FigureKind::multipliers), "multipliers");
  EXPECT_EQ(kind_name(FigureKind::radius), "radius");
  EXPECT_EQ(kind_name(FigureKind::basins), "basins");
  EXPECT_EQ(kind_name(FigureKind::basin_slice), "basin-slice");
  EXPECT_EQ(kind_name(FigureKind::runup), "runup");
  EXPECT_EQ(kind_name(FigureKind::drop_orbit), "drop-orbit");
  EXPECT_EQ(kind_name(FigureKind::drop_time), "drop-time");
}

TEST(FigureNaming, IdIsControllerKindAndSpeed) {
  EXPECT_EQ(figure_stem("tvs", FigureKind::orbit_3d, 0.55), "tvs-orbit-3d-0.55");
  EXPECT_EQ(figure_stem("pd", FigureKind::bifurcation_x), "pd-bifurcation-x");
  for (FigureKind k : all_figure_kinds())
    EXPECT_EQ(figure_stem("pd", k, 0.3), "pd-" + std::string(kind_name(k)) + "-0.3") << kind_name(k);
}

TEST(FigureNaming, KindsAreDistinctAndNoneEndsInANumber) {
  // figure_name_collision compares stems without Ω; that is exact only if no kind ends in a number.
  std::set<std::string_view> seen;
  for (FigureKind k : all_figure_kinds()) {
    const std::string_view name = kind_name(k);
    EXPECT_TRUE(seen.insert(name).second) << name;
    const std::string_view last = name.substr(name.rfind('-') == std::string_view::npos ? 0 : name.rfind('-') + 1);
    EXPECT_FALSE(std::all_of(last.begin(), last.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c));
    })) << name;
  }
  EXPECT_EQ(all_figure_kinds().size(), figure_kind_count);  // every row of figure/figure_kinds.hpp
}

TEST(FigureNaming, EveryKindIsFoundByItsName) {
  for (FigureKind k : all_figure_kinds()) EXPECT_EQ(figure_kind_named(kind_name(k)), k) << kind_name(k);
  EXPECT_EQ(figure_kind_named("full_spectrum"), std::nullopt);  // the file name's dash, not the enum's underscore
  EXPECT_EQ(figure_kind_named("teapot"), std::nullopt);
}

TEST(FigureNaming, PdAndPdFullCollideOnTheFullSpectrum) {
  const auto clash = figure_name_collision({"pd", "pd-full"});
  ASSERT_TRUE(clash);
  EXPECT_EQ(clash->first, "pd");
  EXPECT_EQ(clash->second, "pd-full");
  EXPECT_EQ(clash->stem, "pd-full-spectrum");
  // Both really produce that id, so the same files.
  EXPECT_EQ(figure_stem("pd", FigureKind::full_spectrum, 0.3), figure_stem("pd-full", FigureKind::spectrum, 0.3));
}

TEST(FigureNaming, ComparisonPrefixCountsAsAName) {
  const auto clash = figure_name_collision({"pd", "compare-full"});
  ASSERT_TRUE(clash);
  EXPECT_EQ(clash->first, "compare");
  EXPECT_EQ(clash->stem, "compare-full-spectrum");
}

TEST(FigureNaming, OrdinaryControllerNamesAreUnambiguous) {
  EXPECT_FALSE(figure_name_collision({"pd", "tvs", "pd-mean"}));
  EXPECT_FALSE(figure_name_collision({"pd-full"}));         // alone it collides with nothing
  EXPECT_FALSE(figure_name_collision({"pd", "pd-orbit"}));  // "orbit-3d" minus "orbit-" is no kind
  // Brute force over short names: whenever the check passes, every stem of every name is distinct.
  const std::vector<std::string> names = {"a", "a-full", "a-bifurcation", "a-orbit", "a-sweep", "b", "a-b", "full"};
  for (const auto& n1 : names)
    for (const auto& n2 : names) {
      if (n1 == n2) continue;
      std::set<std::string> stems;
      bool distinct = true;
      for (const auto& n : {n1, n2})
        for (FigureKind k : all_figure_kinds()) distinct &= stems.insert(figure_stem(n, k, 0.5)).second;
      EXPECT_EQ(!figure_name_collision({n1, n2}), distinct) << n1 << " + " << n2;
    }
}

}  // namespace
}  // namespace whirl
