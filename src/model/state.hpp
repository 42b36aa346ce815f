// The rotor's state s = (x, y, x', y') in units of the air gap g0, ' = d/dτ.
#pragma once

#include <Eigen/Core>

namespace whirl {

using State = Eigen::Vector4d;
using Vec2 = Eigen::Vector2d;

inline double radius(const State& s) { return std::hypot(s[0], s[1]); }

}  // namespace whirl
