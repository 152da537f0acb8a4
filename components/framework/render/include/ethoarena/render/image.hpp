#pragma once
/// @file
/// An 8-bit RGB image in memory, top row first: what the renderer produces and the codecs consume.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ethoarena::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width × height × 3 bytes, row 0 is the top of the picture

  Image() = default;
  Image(int w, int h);

  [[nodiscard]] bool empty() const noexcept { return width <= 0 || height <= 0; }
  /// The pixel at column x, row y (0,0 = top-left). Unchecked.
  [[nodiscard]] std::array<std::uint8_t, 3> at(int x, int y) const noexcept {
    const auto i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(x)) *
                   3U;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// Per-pixel comparison of two images of equal size (for golden images).
struct ImageDifference {
  double mean_abs_error = 0.0;  ///< mean over all channels of |a − b|, 0–255
  double outlier_fraction =
      0.0;                ///< fraction of pixels whose largest channel difference > threshold
  int max_abs_error = 0;  ///< largest channel difference
};

/// Throws ethoarena::Error (validation) when sizes differ.
[[nodiscard]] ImageDifference compare_images(const Image& a, const Image& b, int outlier_threshold);

/// Converts an RGBA buffer whose rows run bottom-up (OpenGL/OSMesa order) into a top-down RGB
/// image.
void rgba_bottom_up_to_image(const std::uint8_t* rgba, int width, int height, Image& out);

}  // namespace ethoarena::render
