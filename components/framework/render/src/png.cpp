#include "ethoarena/render/png.hpp"

#include <fmt/format.h>
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstring>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::render {
namespace {

struct Sink {
  std::string* out;
  bool failed = false;
};

void append_bytes(png_structp png, png_bytep data, png_size_t length) noexcept {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    sink->out->append(reinterpret_cast<const char*>(data), length);
  } catch (...) {
    sink->failed = true;
  }
}

void no_flush(png_structp /*png*/) noexcept {}

// libpng reports errors by longjmp; this function holds no objects with destructors, so jumping
// back into it is well defined. Returns false on failure.
bool encode_raw(const std::uint8_t* rgb, int width, int height, int level, ::png_text* text,
                int text_count, Sink* sink) noexcept {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, append_bytes, no_flush);
  png_set_compression_level(png, level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  if (text_count > 0) png_set_text(png, info, text, text_count);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(width) * 3U;
  for (int y = 0; y < height; ++y) {
    png_write_row(png, rgb + static_cast<std::size_t>(y) * stride);
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return !sink->failed;
}

}  // namespace

std::string encode_png(const Image& image, int level, const std::vector<PngText>& text) {
  if (image.empty()) throw Error(ErrorCategory::kValidation, "cannot PNG-encode an empty image");
  if (level < 0 || level > 9) {
    throw Error(ErrorCategory::kValidation, fmt::format("PNG level {} not in 0–9", level));
  }
  std::string out;
  out.reserve(image.rgb.size() / 4);
  Sink sink{&out};
  std::vector<::png_text> chunks;
  for (const auto& t : text) {
    if (t.key.empty() || t.key.size() > 79)
      throw Error(ErrorCategory::kValidation,
                  fmt::format("PNG text key '{}' must have 1 to 79 characters", t.key));
    ::png_text c{};
    c.compression = PNG_TEXT_COMPRESSION_NONE;
    c.key = const_cast<char*>(t.key.c_str());  // libpng copies what it keeps
    c.text = const_cast<char*>(t.value.c_str());
    c.text_length = t.value.size();
    chunks.push_back(c);
  }
  if (!encode_raw(image.rgb.data(), image.width, image.height, level, chunks.data(),
                  static_cast<int>(chunks.size()), &sink)) {
    throw Error(ErrorCategory::kRuntime, "PNG encoding failed");
  }
  return out;
}

void write_png(const std::filesystem::path& file, const Image& image, int level,
               const std::vector<PngText>& text) {
  write_file_atomically(file, encode_png(image, level, text));
}

std::vector<PngText> read_png_text(std::span<const std::uint8_t> png) {
  // The chunk layout (PNG spec, section 5): signature, then length, type, data, CRC.
  static constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (png.size() < 8 || !std::equal(kSignature, kSignature + 8, png.begin()))
    throw Error(ErrorCategory::kParse, "not a PNG (no PNG signature)");
  std::vector<PngText> out;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t length = static_cast<std::uint32_t>(png[at]) << 24 |
                                 static_cast<std::uint32_t>(png[at + 1]) << 16 |
                                 static_cast<std::uint32_t>(png[at + 2]) << 8 | png[at + 3];
    if (length > png.size() - at - 12) throw Error(ErrorCategory::kParse, "truncated PNG chunk");
    const std::string type(reinterpret_cast<const char*>(png.data() + at + 4), 4);
    const auto* data = reinterpret_cast<const char*>(png.data() + at + 8);
    if (type == "tEXt") {
      const std::string chunk(data, length);
      const auto nul = chunk.find('\0');
      if (nul != std::string::npos) out.push_back({chunk.substr(0, nul), chunk.substr(nul + 1)});
    }
    if (type == "IEND") break;
    at += 12 + length;
  }
  return out;
}

Image decode_png(std::span<const std::uint8_t> png) {
  // The simplified libpng API reports errors through its struct instead of longjmp.
  png_image header;
  std::memset(&header, 0, sizeof header);
  header.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&header, png.data(), png.size()) == 0) {
    const std::string message = header.message;
    png_image_free(&header);
    throw Error(ErrorCategory::kParse, fmt::format("not a PNG: {}", message));
  }
  header.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(header.width), static_cast<int>(header.height));
  if (png_image_finish_read(&header, nullptr, image.rgb.data(), 0, nullptr) == 0) {
    const std::string message = header.message;
    png_image_free(&header);
    throw Error(ErrorCategory::kParse, fmt::format("corrupt PNG: {}", message));
  }
  return image;
}

Image read_png(const std::filesystem::path& file) {
  const std::string bytes = read_file(file);
  try {
    return decode_png({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
  } catch (const Error& e) {
    throw Error(e.category(), SourceLocation{file.string()}, e.detail());
  }
}

}  // namespace ethoarena::render
