#include "figure/camera.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace whirl {

Eigen::Matrix4d view_matrix(const Camera& c) {
  Eigen::Vector3d eye(c.eye.x, c.eye.y, c.eye.z), target(c.target.x, c.target.y, c.target.z),
      up(c.up.x, c.up.y, c.up.z);
  Eigen::Vector3d f = (target - eye).normalized();
  Eigen::Vector3d s = f.cross(up).normalized();
  Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d projection_matrix(const Camera& c, double aspect) {
  double f = 1.0 / std::tan(0.5 * c.fov_y_deg * std::numbers::pi / 180.0);
  double n = c.near_plane, fa = c.far_plane;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (fa + n) / (n - fa);
  m(2, 3) = 2 * fa * n / (n - fa);
  m(3, 2) = -1;
  return m;
}

std::optional<Projected> project(const Camera& camera, const Vec3& p, double width, double height) {
  Eigen::Vector4d clip =
      projection_matrix(camera, width / height) * view_matrix(camera) * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
  if (clip.w() <= 1e-12) return std::nullopt;
  Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return Projected{(ndc.x() + 1) * 0.5 * width, (1 - ndc.y()) * 0.5 * height, ndc.z()};
}

}  // namespace whirl
