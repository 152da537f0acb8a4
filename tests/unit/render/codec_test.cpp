#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "ethoarena/common/error.hpp"
#include "ethoarena/render/jpeg.hpp"
#include "ethoarena/render/png.hpp"

namespace ethoarena::render {
namespace {

Image gradient(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto i = static_cast<std::size_t>((y * w + x) * 3);
      image.rgb[i] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      image.rgb[i + 1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
      image.rgb[i + 2] = 128;
    }
  }
  return image;
}

std::span<const std::uint8_t> bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(Png, RoundTripIsLossless) {
  const Image image = gradient(64, 48);
  const std::string png = encode_png(image);
  const Image back = decode_png(bytes(png));
  ASSERT_EQ(back.width, 64);
  ASSERT_EQ(back.height, 48);
  EXPECT_EQ(back.rgb, image.rgb);
}

// Frames carry their stamp as tEXt chunks (PNG spec 11.3.4.3): read back as written, and the
// image itself is unchanged by them.
TEST(Png, TextChunksAreWrittenAndReadBack) {
  const Image image = gradient(32, 24);
  const std::string png =
      encode_png(image, 1, {{"ethoarena:time_s", "12.300"}, {"ethoarena:episode", "2"}});
  const auto text = read_png_text(bytes(png));
  ASSERT_EQ(text.size(), 2U);
  EXPECT_EQ(text[0].key, "ethoarena:time_s");
  EXPECT_EQ(text[0].value, "12.300");
  EXPECT_EQ(text[1].key, "ethoarena:episode");
  EXPECT_EQ(text[1].value, "2");
  EXPECT_EQ(decode_png(bytes(png)).rgb, image.rgb);
  EXPECT_TRUE(read_png_text(bytes(encode_png(image))).empty());
  EXPECT_THROW((void)encode_png(image, 1, {{"", "x"}}), Error);
  EXPECT_THROW((void)read_png_text(bytes("not a png")), Error);
}

TEST(Png, WriteAndReadFile) {
  const auto file = std::filesystem::path(::testing::TempDir()) / "render_codec_test.png";
  const Image image = gradient(20, 10);
  write_png(file, image);
  EXPECT_EQ(read_png(file).rgb, image.rgb);
  std::filesystem::remove(file);
}

TEST(Png, CorruptDataIsAParseError) {
  std::string png = encode_png(gradient(16, 16));
  png.resize(png.size() / 2);
  try {
    (void)decode_png(bytes(png));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kParse);
  }
  EXPECT_THROW((void)decode_png(bytes("not a png at all")), Error);
}

TEST(Png, MissingFileNamesTheFile) {
  try {
    (void)read_png("/nonexistent/frame.png");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/frame.png"), std::string::npos);
  }
}

TEST(Jpeg, RoundTripIsClose) {
  const Image image = gradient(64, 48);
  JpegEncoder encoder(90);
  const auto jpeg = encoder.encode(image);
  ASSERT_GT(jpeg.size(), 100U);
  EXPECT_EQ(jpeg[0], 0xFF);
  EXPECT_EQ(jpeg[1], 0xD8);
  const Image back = decode_jpeg(jpeg);
  ASSERT_EQ(back.width, 64);
  ASSERT_EQ(back.height, 48);
  EXPECT_LT(compare_images(image, back, 24).mean_abs_error, 4.0);
}

TEST(Jpeg, EncoderReusesItsBufferAcrossFrames) {
  JpegEncoder encoder;
  const Image a = gradient(32, 32);
  const auto first = encoder.encode(a);
  const auto first_size = first.size();
  const auto second = encoder.encode(a);
  EXPECT_EQ(second.size(), first_size);
  EXPECT_EQ(first.data(), second.data());
}

TEST(Jpeg, BadInputIsRejected) {
  EXPECT_THROW(JpegEncoder(0), Error);
  EXPECT_THROW(JpegEncoder(101), Error);
  JpegEncoder encoder;
  EXPECT_THROW((void)encoder.encode(Image{}), Error);
  const std::string junk = "definitely not a jpeg";
  EXPECT_THROW((void)decode_jpeg(bytes(junk)), Error);
}

TEST(CompareImages, SizeMismatchIsAValidationError) {
  EXPECT_THROW((void)compare_images(gradient(4, 4), gradient(5, 4), 8), Error);
}

}  // namespace
}  // namespace ethoarena::render
