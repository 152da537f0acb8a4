#include "ethoarena/render/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace ethoarena::render {

Camera Camera::overview(const Scene& scene, int width, int height) {
  Camera c;
  const double aspect = height > 0 ? static_cast<double>(width) / height : 4.0 / 3.0;
  // Distance so that the room's wider extent (scaled by the aspect) fits the vertical field of
  // view, looking down at ~50°.
  const double extent = std::max(scene.depth * 1.15, scene.width * 1.05 / aspect);
  const double distance = extent / (2.0 * std::tan(c.fov_y_deg * std::numbers::pi / 360.0)) + 1.0;
  const double pitch = 52.0 * std::numbers::pi / 180.0;
  c.target = {scene.width / 2.0, scene.depth * 0.48, 0.3};
  c.eye = c.target + distance * Eigen::Vector3d{0.0, -std::cos(pitch), std::sin(pitch)};
  c.far_plane = distance * 4.0;
  return c;
}

Eigen::Matrix4d Camera::view_matrix() const {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = s.transpose();
  v.block<1, 3>(1, 0) = u.transpose();
  v.block<1, 3>(2, 0) = -f.transpose();
  v(0, 3) = -s.dot(eye);
  v(1, 3) = -u.dot(eye);
  v(2, 3) = f.dot(eye);
  return v;
}

Eigen::Matrix4d Camera::projection_matrix(double aspect) const {
  const double f = 1.0 / std::tan(fov_y_deg * std::numbers::pi / 360.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  p(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  p(3, 2) = -1.0;
  return p;
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& point, int width,
                                               int height) const {
  const Eigen::Vector4d clip =
      projection_matrix(static_cast<double>(width) / height) * view_matrix() * point.homogeneous();
  if (clip.w() <= 0.0) return std::nullopt;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  if (ndc.z() < -1.0 || ndc.z() > 1.0) return std::nullopt;
  return Eigen::Vector2d{(ndc.x() + 1.0) / 2.0 * width, (1.0 - ndc.y()) / 2.0 * height};
}

}  // namespace ethoarena::render
