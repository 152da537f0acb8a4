#pragma once
/// @file
/// A pinhole camera with OpenGL conventions, so a test can say where a world point lands in a
/// frame.
///
/// Projection (documented contract): clip = P · V · [p, 1] with V = look-at(eye, target, up) and
/// P = the gluPerspective matrix (vertical field of view fov_y, aspect = width / height, near,
/// far). Normalised device coordinates ndc = clip.xyz / clip.w map to pixels with the origin at the
/// top-left corner of the image and rows running down:
///   column = (ndc.x + 1) / 2 · width,   row = (1 − ndc.y) / 2 · height.
/// Pixel (c, r) covers [c, c + 1) × [r, r + 1); its centre is at (c + 0.5, r + 0.5).

#include <Eigen/Core>
#include <optional>

#include "ethoarena/render/scene.hpp"

namespace ethoarena::render {

struct Camera {
  Eigen::Vector3d eye{3.0, -2.5, 6.0};
  Eigen::Vector3d target{3.0, 2.3, 0.0};
  Eigen::Vector3d up{0.0, 0.0, 1.0};
  double fov_y_deg = 50.0;
  double near_plane = 0.1;
  double far_plane = 50.0;

  /// A raised view from beyond the south wall that shows the whole floor of the scene's room.
  [[nodiscard]] static Camera overview(const Scene& scene, int width, int height);

  [[nodiscard]] Eigen::Matrix4d view_matrix() const;
  [[nodiscard]] Eigen::Matrix4d projection_matrix(double aspect) const;

  /// The pixel position (column, row) of a world point, or nothing if it is behind the camera or
  /// outside the near/far range. Points outside the image give coordinates outside [0, size).
  [[nodiscard]] std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& point, int width,
                                                       int height) const;
};

}  // namespace ethoarena::render
