// Mathieu (contact-free, linearised) stability chart over Ω × P2: unstable tongues shaded.
#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"
#include "figure/builders.hpp"

namespace whirl {

Figure mathieu_figure(const MathieuInput& in, Preset preset) {
  Figure fig = make_figure(preset);
  fig.title =
      resolve_title(in.title, in.controller.label + ": Mathieu stability chart (contact-free, linearised)", preset);
  Axes ax;
  ax.x = make_axis("Ω = ω/ω_n", "omega");
  ax.y = make_axis("P_2", "P2");
  ax.legend.position = LegendPosition::above;
  std::size_t nx = in.omega.size(), ny = in.p2.size();
  auto xe = cell_edges(in.omega), ye = cell_edges(in.p2);
  RectSeries tongues{.label = "unstable (max |μ_F| > 1)", .rects = {}};
  const Colour shade = rgb_hex(0xB8B8B8);
  for (std::size_t j = 0; j < ny; ++j) {
    // Merge runs of unstable cells along Ω into one rectangle: fewer shapes, no seams.
    std::size_t i = 0;
    while (i < nx) {
      auto unstable = [&](std::size_t k) {
        std::size_t idx = j * nx + k;
        if (idx < in.unstable.size()) return static_cast<bool>(in.unstable[idx]);
        return idx < in.max_multiplier.size() && in.max_multiplier[idx] > 1.0;
      };
      if (!unstable(i)) {
        ++i;
        continue;
      }
      std::size_t start = i;
      while (i < nx && unstable(i)) ++i;
      tongues.rects.push_back({xe[start], xe[i], ye[j], ye[j + 1], shade});
    }
  }
  ax.series.push_back(std::move(tongues));
  if (in.study_p2)
    ax.series.push_back(MarkerLine{.label = "",
                                   .vertical = false,
                                   .value = *in.study_p2,
                                   .colour = in.controller.colour,
                                   .width_scale = 1.3,
                                   .style = LineStyle::solid,
                                   .tag = "study P_2 = " + decimal_text(*in.study_p2)});
  if (!xe.empty()) ax.x.min = xe.front(), ax.x.max = xe.back();
  if (!ye.empty()) ax.y.min = std::max(0.0, ye.front()), ax.y.max = ye.back();
  fig.axes.push_back(std::move(ax));
  return fig;
}

}  // namespace whirl
