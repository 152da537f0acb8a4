#include "ethoarena/render/jpeg.hpp"

#include <fmt/format.h>
#include <turbojpeg.h>

#include "ethoarena/common/error.hpp"

namespace ethoarena::render {

struct JpegEncoder::Handle {
  tjhandle tj = nullptr;
  explicit Handle(tjhandle h) : tj(h) {}
  ~Handle() {
    if (tj != nullptr) tjDestroy(tj);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
};

JpegEncoder::JpegEncoder(int quality) : quality_(quality) {
  if (quality < 1 || quality > 100) {
    throw Error(ErrorCategory::kValidation, fmt::format("JPEG quality {} not in 1–100", quality));
  }
  tjhandle h = tjInitCompress();
  if (h == nullptr) throw Error(ErrorCategory::kRuntime, "tjInitCompress failed");
  handle_ = std::make_unique<Handle>(h);
}

JpegEncoder::~JpegEncoder() = default;
JpegEncoder::JpegEncoder(JpegEncoder&&) noexcept = default;
JpegEncoder& JpegEncoder::operator=(JpegEncoder&&) noexcept = default;

std::span<const std::uint8_t> JpegEncoder::encode(const Image& image) {
  if (image.empty()) throw Error(ErrorCategory::kValidation, "cannot JPEG-encode an empty image");
  // Worst-case size up front, so libjpeg-turbo writes into our buffer and never reallocates it.
  const unsigned long capacity = tjBufSize(image.width, image.height, TJSAMP_420);
  if (buffer_.size() < capacity) buffer_.resize(capacity);
  unsigned char* out = buffer_.data();
  unsigned long size = capacity;
  if (tjCompress2(handle_->tj, image.rgb.data(), image.width, 0, image.height, TJPF_RGB, &out,
                  &size, TJSAMP_420, quality_, TJFLAG_NOREALLOC | TJFLAG_FASTDCT) != 0) {
    throw Error(ErrorCategory::kRuntime,
                fmt::format("JPEG encoding failed: {}", tjGetErrorStr2(handle_->tj)));
  }
  return {buffer_.data(), static_cast<std::size_t>(size)};
}

Image decode_jpeg(std::span<const std::uint8_t> jpeg) {
  struct Decompressor {
    tjhandle tj = tjInitDecompress();
    ~Decompressor() {
      if (tj != nullptr) tjDestroy(tj);
    }
  } d;
  if (d.tj == nullptr) throw Error(ErrorCategory::kRuntime, "tjInitDecompress failed");
  int width = 0;
  int height = 0;
  int subsampling = 0;
  int colourspace = 0;
  if (tjDecompressHeader3(d.tj, jpeg.data(), static_cast<unsigned long>(jpeg.size()), &width,
                          &height, &subsampling, &colourspace) != 0) {
    throw Error(ErrorCategory::kParse, fmt::format("not a JPEG: {}", tjGetErrorStr2(d.tj)));
  }
  Image image(width, height);
  if (tjDecompress2(d.tj, jpeg.data(), static_cast<unsigned long>(jpeg.size()), image.rgb.data(),
                    width, 0, height, TJPF_RGB, TJFLAG_FASTDCT) != 0) {
    throw Error(ErrorCategory::kParse, fmt::format("corrupt JPEG: {}", tjGetErrorStr2(d.tj)));
  }
  return image;
}

}  // namespace ethoarena::render
