// Figures of the attractor census (docs/numerics.md): the basin-fraction chart against Ω — stacked bands, one
// per attractor branch, the struck-stator outcome at the bottom in its class colour, onsets marked — and the
// basin slice, the (x, y) plane of starts at a fixed velocity (one panel per velocity) coloured by the attractor
// each start reaches, with the clearance circle. Plain inputs: the report builds them from its census results.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/response_class.hpp"
#include "figure/figure.hpp"

namespace whirl {

struct BasinLayer {   // one attractor branch (or absorbing outcome) across the census speeds
  std::string label;  // legend text: "period-1 (r ≈ 0.21)", "struck the stator"
  ResponseClass response;
  int shade = 0;                 // 0, 1, 2 …: branches of one class told apart by lightness
  std::vector<double> fraction;  // per census speed (0 where the branch does not exist)
};

struct BasinChartInput {
  ControllerLook controller;
  std::vector<double> omegas;         // census speeds, ascending
  std::vector<BasinLayer> layers;     // bottom to top
  std::optional<double> onset;        // ours (upward sweep), drawn dotted
  std::optional<double> paper_onset;  // the paper's, drawn dashed
  std::string title;
};
Figure basin_chart_figure(const BasinChartInput& in, Preset preset);

// A layer's fill: its class colour, lighter for each further branch of the same class.
Colour basin_colour(const ResponseClass& response, int shade);

struct BasinSlicePanel {
  double velocity_x = 0.0, velocity_y = 0.0;  // every start's velocity
  std::vector<int> attractor;                 // row-major (y outer): index into the input's layers, −1 for none
};

struct BasinSliceInput {
  ControllerLook controller;
  double Omega = 0.0;
  std::vector<double> x, y;             // grid centres, ascending
  std::vector<BasinSlicePanel> panels;  // side by side, (a), (b), …
  std::vector<BasinLayer> layers;       // label, class and shade of each attractor (fraction unused)
  double clearance = 0.5;
  std::string title;
};
Figure basin_slice_figure(const BasinSliceInput& in, Preset preset);

}  // namespace whirl
