// Which planes a Poincaré map is drawn in: read once from the study ([figures] poincare_plane) and handed to
// the figure builder as this enum.
#pragma once

namespace whirl {

enum class PoincarePlane { x_y, x_xdot, both };  // x_xdot: x against x′ = dx/dτ; both: the two side by side

}  // namespace whirl
