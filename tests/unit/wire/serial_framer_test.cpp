#include "ethoarena/wire/serial_framer.hpp"

#include <gtest/gtest.h>

#include <string_view>

#include "ethoarena/common/error.hpp"

namespace ethoarena::wire {
namespace {

using namespace std::string_view_literals;

std::vector<std::byte> bytes(std::string_view s) {
  std::vector<std::byte> out;
  for (const char c : s)
    out.push_back(static_cast<std::byte>(c));
  return out;
}

TEST(SerialFramer, CrcCheckValue) {
  EXPECT_EQ(crc16_ccitt(bytes("123456789")), 0x29B1);
}

TEST(SerialFramer, RoundTripByteByByte) {
  const auto payload = bytes("hello robot");
  const auto frame = encode_frame(payload);
  EXPECT_EQ(frame.size(), payload.size() + kFrameOverhead);
  FrameDecoder decoder;
  std::optional<std::vector<std::byte>> got;
  for (const std::byte b : frame) {
    EXPECT_FALSE(got);
    decoder.feed(std::span(&b, 1));
    got = decoder.next();
  }
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, payload);
  EXPECT_EQ(decoder.stats().frames, 1U);
  EXPECT_EQ(decoder.buffered(), 0U);
}

TEST(SerialFramer, GarbageBetweenFramesIsSkipped) {
  FrameDecoder decoder;
  std::vector<std::byte> stream = bytes("noise\xA5 more \x5A\xA5"sv);
  const auto a = encode_frame(bytes("first"));
  stream.insert(stream.end(), a.begin(), a.end());
  const auto junk = bytes("\x00\xff\xA5\xA5junk"sv);
  stream.insert(stream.end(), junk.begin(), junk.end());
  const auto b = encode_frame(bytes("second"));
  stream.insert(stream.end(), b.begin(), b.end());
  decoder.feed(stream);
  ASSERT_EQ(decoder.next(), bytes("first"));
  ASSERT_EQ(decoder.next(), bytes("second"));
  EXPECT_FALSE(decoder.next());
  EXPECT_GT(decoder.stats().skipped_bytes, 10U);
  EXPECT_EQ(decoder.stats().frames, 2U);
}

TEST(SerialFramer, CrcErrorIsCountedAndTheNextFrameStillFound) {
  auto damaged = encode_frame(bytes("damaged frame"));
  damaged[6] ^= std::byte{0x01};
  const auto good = encode_frame(bytes("good"));
  FrameDecoder decoder;
  decoder.feed(damaged);
  decoder.feed(good);
  ASSERT_EQ(decoder.next(), bytes("good"));
  EXPECT_EQ(decoder.stats().crc_errors, 1U);
}

TEST(SerialFramer, FrameStartingInsideADamagedOneIsFound) {
  // A frame whose length byte was lost: its tail swallows the start of the next frame.
  auto broken = encode_frame(bytes("0123456789"));
  broken.erase(broken.begin() + 8, broken.end());  // cut mid-payload
  const auto good = encode_frame(bytes("ok"));
  FrameDecoder decoder;
  decoder.feed(broken);
  decoder.feed(good);
  decoder.feed(encode_frame(bytes("padding so the false frame completes")));
  EXPECT_EQ(decoder.next(), bytes("ok"));
}

TEST(SerialFramer, ImpossibleLengthIsSkipped) {
  std::vector<std::byte> stream{kSync0, kSync1, std::byte{0xFF}, std::byte{0xFF}};
  const auto good = encode_frame(bytes("x"));
  stream.insert(stream.end(), good.begin(), good.end());
  FrameDecoder decoder;
  decoder.feed(stream);
  EXPECT_EQ(decoder.next(), bytes("x"));
  EXPECT_EQ(decoder.stats().bad_lengths, 1U);
}

TEST(SerialFramer, EmptyPayloadAndLimits) {
  FrameDecoder decoder;
  decoder.feed(encode_frame({}));
  EXPECT_EQ(decoder.next(), std::vector<std::byte>{});
  EXPECT_THROW((void)encode_frame(std::vector<std::byte>(kMaxFramePayload + 1)), Error);
}

TEST(SerialFramer, ResetDropsPartialFrame) {
  const auto frame = encode_frame(bytes("abc"));
  FrameDecoder decoder;
  decoder.feed(std::span(frame).first(5));
  decoder.reset();
  decoder.feed(frame);
  EXPECT_EQ(decoder.next(), bytes("abc"));
}

}  // namespace
}  // namespace ethoarena::wire
