// Spectra against Ω on one frequency grid, for the cascade (3D) and the waterfall (2D) alike: the power levels,
// where the frequency axis ends when no limit is set, and how a spectrum is max-pooled into cells.
#pragma once

#include <cstddef>
#include <vector>

#include "figure/scene3d.hpp"  // CascadeSlice

namespace whirl {

struct SpectrumLevels {
  double top = 0;    // the loudest finite power of all slices (0 when there is none)
  double floor = 0;  // top − the dynamic range: the lowest level shown
};
SpectrumLevels spectrum_levels(const std::vector<CascadeSlice>& slices, double dynamic_range_db);

// The largest |ω/ω_n| shown when the study sets none: 12 % past the last frequency whose power rises 35 % of the
// dynamic range above the floor, and past the largest Ω (the synchronous line), but never past the data; 1 when
// there is nothing to show.
double trimmed_max_frequency(const std::vector<CascadeSlice>& slices, const SpectrumLevels& levels,
                             double dynamic_range_db);

// Equal frequency cells: cell b covers [lo + b·width, lo + (b + 1)·width); `count` of them.
struct FrequencyCells {
  double lo = 0, width = 1;
  std::size_t count = 1;
  // The cell of f ≥ lo (the last one for f at or past its end).
  std::size_t index(double f) const;
};

// A spectrum max-pooled into the cells, so that narrow peaks survive the resampling: each cell holds the largest
// finite power of the slice's samples with from ≤ f ≤ to that fall in it, −∞ where none does. from ≥ cells.lo.
std::vector<double> max_pooled(const CascadeSlice& slice, const FrequencyCells& cells, double from, double to);

}  // namespace whirl
