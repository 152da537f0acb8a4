#pragma once
/// @file
/// An offscreen OpenGL context with its own colour buffer. The renderer only needs this interface,
/// so OSMesa (removed from the newest Mesa) can be swapped for EGL surfaceless + pbuffer without
/// touching it.

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace ethoarena::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  [[nodiscard]] virtual int width() const noexcept = 0;
  [[nodiscard]] virtual int height() const noexcept = 0;
  /// Binds the context (and its buffer) to the calling thread. GL calls must follow on that thread.
  virtual void make_current() = 0;
  /// Waits for rendering to finish and returns the colour buffer: RGBA8, rows bottom-up (GL order).
  [[nodiscard]] virtual std::span<const std::uint8_t> finish_and_read() = 0;
  /// GL_RENDERER of the implementation (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  [[nodiscard]] virtual std::string renderer() const = 0;
};

/// An OSMesa context rendering into an owned RGBA buffer (24-bit depth, no stencil/accumulation).
/// It is made current on the calling thread. Throws ethoarena::Error (runtime) if OSMesa fails.
[[nodiscard]] std::unique_ptr<GlContext> make_osmesa_context(int width, int height);

}  // namespace ethoarena::render
