#pragma once
/// @file
/// PNG encoding (libpng, fast settings for saved frames and golden images) and decoding.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "ethoarena/render/image.hpp"

namespace ethoarena::render {

/// Encodes RGB8 with zlib level `level` (default 1) and the SUB filter: ≈ 5 ms for 640×480.
[[nodiscard]] std::string encode_png(const Image& image, int level = 1);

/// Writes a PNG file atomically. Throws ethoarena::Error (io) naming the file.
void write_png(const std::filesystem::path& file, const Image& image, int level = 1);

/// Decodes any PNG into RGB8 (alpha is dropped, grey expanded). Throws ethoarena::Error (parse).
[[nodiscard]] Image decode_png(std::span<const std::uint8_t> png);

/// Reads and decodes a PNG file. Throws ethoarena::Error (io or parse) naming the file.
[[nodiscard]] Image read_png(const std::filesystem::path& file);

}  // namespace ethoarena::render
