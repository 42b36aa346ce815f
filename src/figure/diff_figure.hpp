// The overlay `whirl diff --out DIR` draws: the bifurcation diagrams of two reports of one controller on
// one speed axis, the old one grey beneath, the new one in its class colours on top, both onsets marked.
// Where the two agree the grey vanishes under the colour; where they differ it shows.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/response_class.hpp"
#include "figure/figure.hpp"

namespace whirl {

struct OverlayLayer {                         // one side's section points, as a bifurcation diagram's
  std::vector<double> omega, value;           // one entry per section point (value: x at the section);
                                              // NaN: a speed without points (struck the stator)
  std::vector<ResponseClass> response_class;  // one per point
  std::optional<double> onset;
};

struct BifurcationOverlayInput {
  std::string label;                               // the controller as the study labels it ("PD")
  std::string old_name = "old", new_name = "new";  // legend texts
  OverlayLayer old_layer, new_layer;
  std::string title;  // empty: the default title (none for journal presets); "-": none
};

Figure bifurcation_overlay_figure(const BifurcationOverlayInput& in, Preset preset = Preset::screen);

}  // namespace whirl
