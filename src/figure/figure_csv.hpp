// The numbers a figure plots, as tables, so the report can write them next to the image as CSV.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "figure/figure.hpp"
#include "model/units.hpp"

namespace whirl {

// One table per data series (lines, scatter, bands, rectangles, circles, marker lines); annotations are
// not data. Columns are named from the axes' keys (Axis::key, else "x"/"y").
struct SeriesTable {
  std::string panel;   // panel title or "panel-<i>"
  std::string series;  // series label or "<kind>-<j>"
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

std::vector<SeriesTable> figure_tables(const Figure& fig);

// The data series in one tidy CSV a user can load: a leading `#` block (the title, the caller's comment
// lines — parameters —, marker lines such as onsets), then one header row `[panel,]series,<columns>` with
// units in the column names (x_over_g0, frequency_over_omega_n, …) and one row per point. Plot geometry
// (clearance circles, filled cells) is not data and is left out. Values with 17 significant digits.
std::string figure_csv(const Figure& fig, const std::vector<std::string>& comments = {},
                       const std::optional<PhysicalUnits>& units = std::nullopt);

}  // namespace whirl
