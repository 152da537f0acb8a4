#include "ethoarena/render/image.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

#include "ethoarena/common/error.hpp"

namespace ethoarena::render {

Image::Image(int w, int h)
    : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3U) {}

ImageDifference compare_images(const Image& a, const Image& b, int outlier_threshold) {
  if (a.width != b.width || a.height != b.height) {
    throw Error(ErrorCategory::kValidation, fmt::format("image sizes differ: {}x{} vs {}x{}",
                                                        a.width, a.height, b.width, b.height));
  }
  ImageDifference d;
  if (a.empty()) return d;
  std::uint64_t sum = 0;
  std::size_t outliers = 0;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      const int diff = std::abs(int{a.rgb[p * 3 + c]} - int{b.rgb[p * 3 + c]});
      sum += static_cast<std::uint64_t>(diff);
      worst = std::max(worst, diff);
    }
    d.max_abs_error = std::max(d.max_abs_error, worst);
    if (worst > outlier_threshold) ++outliers;
  }
  d.mean_abs_error = static_cast<double>(sum) / static_cast<double>(pixels * 3);
  d.outlier_fraction = static_cast<double>(outliers) / static_cast<double>(pixels);
  return d;
}

void rgba_bottom_up_to_image(const std::uint8_t* rgba, int width, int height, Image& out) {
  if (out.width != width || out.height != height) out = Image(width, height);
  const auto w = static_cast<std::size_t>(width);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = rgba + static_cast<std::size_t>(height - 1 - y) * w * 4U;
    std::uint8_t* dst = out.rgb.data() + static_cast<std::size_t>(y) * w * 3U;
    for (std::size_t x = 0; x < w; ++x) {
      dst[x * 3] = src[x * 4];
      dst[x * 3 + 1] = src[x * 4 + 1];
      dst[x * 3 + 2] = src[x * 4 + 2];
    }
  }
}

}  // namespace ethoarena::render
