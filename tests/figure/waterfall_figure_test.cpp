#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "figure/builders.hpp"

namespace whirl {
namespace {

// Full spectra with a forward peak at ω = Ω and a weaker backward one at −Ω, on ±3; one struck speed.
WaterfallInput synthetic_waterfall() {
  WaterfallInput in{.controller = controller_look(1, "TVS")};
  for (int j = 0; j <= 10; ++j) {
    CascadeSlice s{.omega = 0.2 + 0.08 * j};
    if (j != 4)
      for (int i = -300; i <= 300; ++i) {
        const double f = 3.0 * i / 300;
        s.frequency.push_back(f);
        s.power_db.push_back(
            std::max({-100.0, -5 - 4000 * (f - s.omega) * (f - s.omega), -30 - 4000 * (f + s.omega) * (f + s.omega)}));
      }
    in.slices.push_back(s);
  }
  return in;
}

TEST(WaterfallFigure, ForwardPeakIsInTheTopLevelAndBackwardBelowZero) {
  const WaterfallInput in = synthetic_waterfall();
  const Figure f = waterfall_figure(in);
  ASSERT_EQ(f.axes.size(), 1u);
  const Axes& ax = f.axes[0];
  // Trimmed to the content (|ω| ≤ 1.0 plus margin), not the ±3 of the data.
  EXPECT_LT(*ax.y.max, 1.3);
  EXPECT_DOUBLE_EQ(*ax.y.min, -*ax.y.max);
  const RectSeries* loudest = nullptr;
  for (const auto& s : ax.series)
    if (const auto* r = std::get_if<RectSeries>(&s); r && r->label.rfind("≥", 0) == 0) loudest = r;
  ASSERT_NE(loudest, nullptr);
  // Every cell of the loudest level holds a forward synchronous peak: ω ≈ Ω of its column.
  for (const Rect& r : loudest->rects) {
    if (r.x1 <= r.x0) continue;  // the legend's colour keeper
    const double omega = 0.5 * (r.x0 + r.x1), mid = 0.5 * (r.y0 + r.y1);
    EXPECT_NEAR(mid, omega, 0.05);
  }
  // The −30 dB backward peak sits below zero, two levels down.
  bool backward = false;
  for (const auto& s : ax.series)
    if (const auto* r = std::get_if<RectSeries>(&s); r && r->label == "−35 … −25 dB")
      for (const Rect& c : r->rects) backward |= c.y1 < 0 && c.x1 > c.x0;
  EXPECT_TRUE(backward);
}

TEST(WaterfallFigure, StruckSpeedIsHatchedAndListedAndLevelsAreDistinctColours) {
  const Figure f = waterfall_figure(synthetic_waterfall());
  bool struck = false;
  std::set<std::tuple<double, double, double>> colours;
  for (const auto& s : f.axes[0].series)
    if (const auto* r = std::get_if<RectSeries>(&s)) {
      struck |= r->label == "struck stator (no spectrum)" && r->rects.size() == 1;
      if (!r->rects.empty() && r->label.find("dB") != std::string::npos)
        colours.insert({r->rects[0].colour.r, r->rects[0].colour.g, r->rects[0].colour.b});
    }
  EXPECT_TRUE(struck);
  EXPECT_EQ(colours.size(), 8u);
  EXPECT_TRUE(f.axes[0].legend.reversed);
  EXPECT_NE(f.title.find("TVS"), std::string::npos);
  EXPECT_TRUE(waterfall_figure(synthetic_waterfall(), Preset::journal_page).title.empty());
}

}  // namespace
}  // namespace whirl
