// The camera matrices shared by the GL renderer and the Cairo overlay, so 3D tick positions projected
// here land where the GL geometry is drawn.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "figure/scene3d.hpp"

namespace whirl {

Eigen::Matrix4d view_matrix(const Camera& camera);                       // gluLookAt
Eigen::Matrix4d projection_matrix(const Camera& camera, double aspect);  // gluPerspective

struct Projected {
  double x, y;   // in the image, origin top-left, units of width/height given
  double depth;  // NDC z in [-1, 1]
};
// Where a box point lands in an image of width × height (any unit); nullopt behind the camera.
std::optional<Projected> project(const Camera& camera, const Vec3& p, double width, double height);

}  // namespace whirl
