// Axis ticks by the "nice number" rule (1, 2, 5 × 10^k), with labels that never overlap along the axis.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "figure/figure.hpp"

namespace whirl {

// The nice number (1, 2, 5 or 10 × 10^k) nearest to x (round) or not below x (ceiling). x > 0.
double nice_number(double x, bool round);

// At most max_ticks nice ticks inside [lo, hi] (at least two when the range allows).
std::vector<Tick> nice_ticks(double lo, double hi, int max_ticks);

// Log axis: decades labelled 10^k (markup); thinned to every 2nd, 5th, … decade when there are many;
// falls back to nice linear ticks when [lo, hi] spans less than one decade. lo, hi > 0.
std::vector<Tick> log_ticks(double lo, double hi, int max_ticks);

// A tick value as text with the given decimals, a true minus sign (U+2212) and no "-0".
std::string format_tick(double value, int decimals);

// Conservative width in points of a markup string (0.62 em per character, 0.7× for sub/superscripts).
double estimate_text_width(std::string_view markup, double font_size);

// Extent of a label along the axis direction, in points (width for x, height for y).
using LabelExtent = std::function<double(const std::string& label)>;

// The densest nice ticks whose labels, placed along an axis of axis_length_pt, keep min_gap_pt between
// neighbours. Positions map [lo, hi] linearly (log: in log10) onto [0, axis_length_pt].
std::vector<Tick> fit_ticks(double lo, double hi, AxisScale scale, double axis_length_pt, const LabelExtent& extent,
                            double min_gap_pt);

// True when two neighbouring labels centred at their tick positions come closer than min_gap_pt.
bool tick_labels_overlap(const std::vector<Tick>& ticks, double lo, double hi, AxisScale scale, double axis_length_pt,
                         const LabelExtent& extent, double min_gap_pt);

}  // namespace whirl
