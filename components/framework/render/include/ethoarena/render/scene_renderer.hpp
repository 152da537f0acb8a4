#pragma once
/// @file
/// Draws a Scene as low-poly geometry (a few hundred triangles) through fixed-function OpenGL into
/// a GlContext. Shading is computed on the CPU from face normals (no GL lighting), so a face that
/// points straight up shows exactly its base colour: tests rely on that to find the dog by colour.

#include <cstddef>
#include <vector>

#include "ethoarena/render/camera.hpp"
#include "ethoarena/render/gl_context.hpp"
#include "ethoarena/render/image.hpp"
#include "ethoarena/render/scene.hpp"

namespace ethoarena::render {

/// Triangles with one colour per vertex, rebuilt for each frame.
struct Mesh {
  std::vector<float> positions;  ///< x, y, z per vertex
  std::vector<float> colours;    ///< r, g, b per vertex
  [[nodiscard]] std::size_t triangles() const noexcept { return positions.size() / 9; }
  void clear() noexcept {
    positions.clear();
    colours.clear();
  }
};

/// Appends the triangles of a scene to `mesh` (exposed for tests and triangle counts).
void build_scene_mesh(const Scene& scene, Mesh& mesh);

class SceneRenderer {
 public:
  /// Renders into `context`, which must outlive the renderer and be used from the renderer's
  /// thread.
  explicit SceneRenderer(GlContext& context);

  /// Renders one frame and returns it (the reference stays valid until the next call).
  const Image& render(const Scene& scene, const Camera& camera);
  /// Renders with Camera::overview of the scene.
  const Image& render(const Scene& scene);

  [[nodiscard]] std::size_t last_triangle_count() const noexcept { return mesh_.triangles(); }
  [[nodiscard]] int width() const noexcept { return context_.width(); }
  [[nodiscard]] int height() const noexcept { return context_.height(); }

 private:
  GlContext& context_;
  Mesh mesh_;
  Image image_;
};

}  // namespace ethoarena::render
