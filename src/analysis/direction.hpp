// The direction a continuation sweep walks the speeds: a fact of the sweep that the figures and the report
// carry as it is (header-only, so the figure layer names it without linking the analysis).
#pragma once

namespace whirl {

enum class Direction { up, down };

constexpr const char* to_string(Direction d) { return d == Direction::up ? "up" : "down"; }

}  // namespace whirl
