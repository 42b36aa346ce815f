// Two-parameter map figures (docs/maps.md) as plain data: the regime map over Ω × a study parameter,
// coloured by response class with struck-stator bands distinct, the onset curve(s) drawn over it, the
// Mathieu-unstable region of the same plane and the contact-free natural frequency for reference.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/direction.hpp"
#include "analysis/response_class.hpp"
#include "figure/figure.hpp"

namespace whirl {

struct MapOnsetCurve {
  Direction direction = Direction::up;
  std::vector<double> value, onset;  // one per row; onset NaN where the row stays synchronous
};

struct RegimeMapInput {
  ControllerLook controller;
  std::string param_label;                    // axis label (markup): "P_2", "p", "U"
  std::string param_key;                      // CSV column: the study key
  std::vector<double> values;                 // rows, ascending
  std::vector<double> omega;                  // columns, ascending
  std::vector<ResponseClass> response_class;  // rows × omega, row-major: one direction's classes
  std::optional<Direction> direction;         // which direction the cells show, named when the map has both
  std::vector<MapOnsetCurve> onsets;          // drawn over the cells
  std::vector<bool> mathieu_unstable;         // optional rows × omega: shaded hatch-grey over the cells
  std::vector<double> natural_frequency;      // optional, one per row: √(gain − 1 − α/2), a dotted line
  std::optional<double> study_value;          // the study's own value, a horizontal tag
  std::string title;
};
Figure regime_map_figure(const RegimeMapInput& in, Preset preset = Preset::screen);

}  // namespace whirl
