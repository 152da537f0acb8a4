#include <GL/osmesa.h>
#include <fmt/format.h>

#include <memory>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/render/gl_context.hpp"

namespace ethoarena::render {
namespace {

struct OsMesaDeleter {
  void operator()(osmesa_context* context) const noexcept { OSMesaDestroyContext(context); }
};

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
      throw Error(ErrorCategory::kValidation,
                  fmt::format("offscreen context size {}x{} out of range (1–8192)", width, height));
    }
    context_.reset(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
    if (!context_) throw Error(ErrorCategory::kRuntime, "OSMesaCreateContextExt failed");
    buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U);
    make_current();
  }

  [[nodiscard]] int width() const noexcept override { return width_; }
  [[nodiscard]] int height() const noexcept override { return height_; }

  void make_current() override {
    if (OSMesaMakeCurrent(context_.get(), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) !=
        GL_TRUE) {
      throw Error(ErrorCategory::kRuntime, "OSMesaMakeCurrent failed");
    }
  }

  [[nodiscard]] std::span<const std::uint8_t> finish_and_read() override {
    glFinish();
    return buffer_;
  }

  [[nodiscard]] std::string renderer() const override {
    const auto* name = glGetString(GL_RENDERER);
    return name != nullptr ? reinterpret_cast<const char*>(name) : "unknown";
  }

 private:
  int width_;
  int height_;
  std::unique_ptr<osmesa_context, OsMesaDeleter> context_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context(int width, int height) {
  return std::make_unique<OsMesaContext>(width, height);
}

}  // namespace ethoarena::render
