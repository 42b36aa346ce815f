#include "figure/spectrum_grid.hpp"

#include <algorithm>
#include <cmath>

namespace whirl {

SpectrumLevels spectrum_levels(const std::vector<CascadeSlice>& slices, double dynamic_range_db) {
  double top = -INFINITY;
  for (const CascadeSlice& s : slices)
    for (std::size_t i = 0; i < std::min(s.frequency.size(), s.power_db.size()); ++i)
      if (std::isfinite(s.power_db[i])) top = std::max(top, s.power_db[i]);
  if (!std::isfinite(top)) top = 0;
  return {top, top - dynamic_range_db};
}

double trimmed_max_frequency(const std::vector<CascadeSlice>& slices, const SpectrumLevels& levels,
                             double dynamic_range_db) {
  const double content_level = levels.floor + 0.35 * dynamic_range_db;
  double content = 0, data = 0;
  for (const CascadeSlice& s : slices) {
    content = std::max(content, s.omega);
    for (std::size_t i = 0; i < std::min(s.frequency.size(), s.power_db.size()); ++i) {
      if (!std::isfinite(s.power_db[i])) continue;
      data = std::max(data, std::fabs(s.frequency[i]));
      if (s.power_db[i] >= content_level) content = std::max(content, std::fabs(s.frequency[i]));
    }
  }
  const double shown = std::min(1.12 * content, data > 0 ? data : 1.12 * content);
  return shown > 0 ? shown : 1;
}

std::size_t FrequencyCells::index(double f) const {
  return std::min(count - 1, static_cast<std::size_t>((f - lo) / width));
}

std::vector<double> max_pooled(const CascadeSlice& slice, const FrequencyCells& cells, double from, double to) {
  std::vector<double> pooled(cells.count, -INFINITY);
  for (std::size_t i = 0; i < std::min(slice.frequency.size(), slice.power_db.size()); ++i) {
    const double f = slice.frequency[i];
    if (f < from || f > to || !std::isfinite(slice.power_db[i])) continue;
    const std::size_t b = cells.index(f);
    pooled[b] = std::max(pooled[b], slice.power_db[i]);
  }
  return pooled;
}

}  // namespace whirl
