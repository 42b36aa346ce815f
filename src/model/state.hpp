// The rotor's state s = (x, y, x', y') in units of the air gap g0, ' = d/dτ.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace whirl {

using State = Eigen::Vector4d;
using Vec2 = Eigen::Vector2d;

// sqrt rather than hypot: states are O(1), and hypot's overflow care costs more than the whole force law.
inline double radius(const State& s) { return std::sqrt(s[0] * s[0] + s[1] * s[1]); }

}  // namespace whirl
