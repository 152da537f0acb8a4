#pragma once
/// @file
/// PNG encoding (libpng, fast settings for saved frames and golden images) and decoding.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "ethoarena/render/image.hpp"

namespace ethoarena::render {

/// A PNG tEXt chunk: metadata any viewer shows (`identify -verbose`, exiftool), e.g. the simulated
/// time a frame shows. Keys are 1–79 Latin-1 characters; values Latin-1 text.
struct PngText {
  std::string key;
  std::string value;
};

/// Encodes RGB8 with zlib level `level` (default 1) and the SUB filter: ≈ 5 ms for 640×480.
/// `text` becomes tEXt chunks before the image data.
[[nodiscard]] std::string encode_png(const Image& image, int level = 1,
                                     const std::vector<PngText>& text = {});

/// Writes a PNG file atomically. Throws ethoarena::Error (io) naming the file.
void write_png(const std::filesystem::path& file, const Image& image, int level = 1,
               const std::vector<PngText>& text = {});

/// The tEXt chunks of a PNG, in file order (e.g. to read back a frame's time stamp). Throws
/// ethoarena::Error (parse) for bytes that are not a PNG.
[[nodiscard]] std::vector<PngText> read_png_text(std::span<const std::uint8_t> png);

/// Decodes any PNG into RGB8 (alpha is dropped, grey expanded). Throws ethoarena::Error (parse).
[[nodiscard]] Image decode_png(std::span<const std::uint8_t> png);

/// Reads and decodes a PNG file. Throws ethoarena::Error (io or parse) naming the file.
[[nodiscard]] Image read_png(const std::filesystem::path& file);

}  // namespace ethoarena::render
