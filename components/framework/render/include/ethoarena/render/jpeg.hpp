#pragma once
/// @file
/// JPEG encoding and decoding of frames with libjpeg-turbo. One encoder per thread (it keeps its
/// libjpeg-turbo handle and output buffer between frames).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "ethoarena/render/image.hpp"

namespace ethoarena::render {

class JpegEncoder {
 public:
  /// `quality` 1–100 (75 gives ≈ 20–35 KB at 640×480 for the arena). Throws ethoarena::Error.
  explicit JpegEncoder(int quality = 75);
  ~JpegEncoder();
  JpegEncoder(const JpegEncoder&) = delete;
  JpegEncoder& operator=(const JpegEncoder&) = delete;
  JpegEncoder(JpegEncoder&&) noexcept;
  JpegEncoder& operator=(JpegEncoder&&) noexcept;

  /// Encodes with 4:2:0 chroma subsampling. The returned bytes stay valid until the next call.
  [[nodiscard]] std::span<const std::uint8_t> encode(const Image& image);
  [[nodiscard]] int quality() const noexcept { return quality_; }

 private:
  struct Handle;
  std::unique_ptr<Handle> handle_;
  int quality_;
  std::vector<std::uint8_t> buffer_;
};

/// Decodes a JPEG into RGB. Throws ethoarena::Error (parse) on corrupt data.
[[nodiscard]] Image decode_jpeg(std::span<const std::uint8_t> jpeg);

}  // namespace ethoarena::render
