// The numbers a figure plots, as tables, so the report can write them next to the image as CSV.
#pragma once

#include <string>
#include <vector>

#include "figure/figure.hpp"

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

// All series in one long-format CSV: panel,series,<x key>,<y key>,<x key>_end,<y key>_end (the _end columns
// hold band tops, rectangle corners and circle radii; empty otherwise). Values with 17 significant digits.
std::string figure_csv(const Figure& fig);

}  // namespace whirl
