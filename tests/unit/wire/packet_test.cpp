#include "ethoarena/wire/packet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/wire/serial_framer.hpp"

namespace ethoarena::wire {
namespace {

VisionFrame sample_frame() {
  return {
      .seq = 42,
      .capture_time_us = 1'700'000'000'000'000ULL,
      .objects = {{.id = 1, .pose = {.x = 1.0, .y = 2.0, .heading = 0.5}, .confidence = 0.9F},
                  {.id = 7, .pose = {.x = -3.0, .y = 0.25, .heading = -1.0}, .confidence = 1.0F}}};
}

TEST(WirePacket, VisionRoundTrip) {
  const VisionFrame frame = sample_frame();
  const auto decoded = decode_vision(encode(frame));
  ASSERT_TRUE(decoded.ok()) << to_string(decoded.status);
  EXPECT_EQ(*decoded.value, frame);
}

TEST(WirePacket, HeaderLayoutIsFixed) {
  const auto bytes = encode(sample_frame());
  ASSERT_GE(bytes.size(), kHeaderSize);
  EXPECT_EQ(static_cast<char>(bytes[0]), 'E');
  EXPECT_EQ(static_cast<char>(bytes[1]), 'A');
  EXPECT_EQ(static_cast<char>(bytes[2]), 'V');
  EXPECT_EQ(static_cast<char>(bytes[3]), 'I');
  EXPECT_EQ(std::to_integer<int>(bytes[4]), kWireVersion);
  EXPECT_EQ(std::to_integer<int>(bytes[5]), static_cast<int>(PacketKind::kVision));
  const std::size_t length =
      std::to_integer<std::size_t>(bytes[8]) | (std::to_integer<std::size_t>(bytes[9]) << 8U);
  EXPECT_EQ(length + kHeaderSize, bytes.size());
}

TEST(WirePacket, RobotCommandRoundTripBothMotions) {
  RobotCommand command{.seq = 9,
                       .time_us = 123,
                       .motion = BaseVelocity{.vx = 0.1, .vy = -0.2, .omega = 0.3},
                       .head = {.pan = 0.1, .tilt = 0.2, .roll = 0.3},
                       .gripper = GripperCommand::kClose,
                       .tail = {.wag_rate_hz = 2.0, .length = 0.5},
                       .stop = false};
  auto decoded = decode_robot_command(encode(command));
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(*decoded.value, command);
  command.motion = Pose2{.x = 1.0, .y = 2.0, .heading = 3.0};
  command.stop = true;
  decoded = decode_robot_command(encode(command));
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(*decoded.value, command);
}

TEST(WirePacket, RobotStatusRoundTrip) {
  const RobotStatus status{.seq = 3,
                           .time_us = 99,
                           .online = true,
                           .battery = 0.75F,
                           .odometry = {.x = 0.5, .y = -0.5, .heading = 1.0},
                           .velocity = {.vx = 0.1, .vy = 0.0, .omega = 0.0},
                           .gripper = GripperState::kHolding,
                           .error_code = 2,
                           .error_text = "wheel slip",
                           .last_command_seq = 8};
  const auto decoded = decode_robot_status(encode(status));
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(*decoded.value, status);
}

TEST(WirePacket, TruncatedAtEveryLength) {
  const auto bytes = encode(sample_frame());
  for (std::size_t n = 4; n < bytes.size(); ++n) {
    EXPECT_EQ(decode_vision(std::span(bytes).first(n)).status, DecodeStatus::kTruncated) << n;
  }
  EXPECT_EQ(decode_vision({}).status, DecodeStatus::kTruncated);
}

TEST(WirePacket, WrongMagicWrongVersionWrongKind) {
  auto bytes = encode(sample_frame());
  auto wrong_magic = bytes;
  wrong_magic[0] = std::byte{'X'};
  EXPECT_EQ(decode_vision(wrong_magic).status, DecodeStatus::kWrongMagic);
  auto wrong_version = bytes;
  wrong_version[4] = std::byte{kWireVersion + 1};
  EXPECT_EQ(decode_vision(wrong_version).status, DecodeStatus::kWrongVersion);
  // A robot packet on the vision port is a wrong sender.
  EXPECT_EQ(decode_vision(encode(RobotCommand{})).status, DecodeStatus::kWrongMagic);
  EXPECT_EQ(decode_robot_command(encode(RobotStatus{})).status, DecodeStatus::kWrongKind);
}

TEST(WirePacket, OversizedAndTrailingBytes) {
  std::vector<std::byte> huge(kMaxPacketSize + 1, std::byte{0});
  const auto header = encode_header({.magic = kVisionMagic,
                                     .version = kWireVersion,
                                     .kind = PacketKind::kVision,
                                     .length = static_cast<std::uint32_t>(huge.size())});
  std::copy(header.begin(), header.end(), huge.begin());
  EXPECT_EQ(decode_vision(huge).status, DecodeStatus::kOversized);
  // A header that claims more than the maximum is oversized even when the datagram is short.
  const auto claims = encode_header({.magic = kVisionMagic,
                                     .version = kWireVersion,
                                     .kind = PacketKind::kVision,
                                     .length = 1U << 30U});
  EXPECT_EQ(decode_vision(claims).status, DecodeStatus::kOversized);
  auto trailing = encode(sample_frame());
  trailing.push_back(std::byte{0});
  EXPECT_EQ(decode_vision(trailing).status, DecodeStatus::kMalformed);
}

TEST(WirePacket, GarbagePayloadAndNonFiniteValuesAreMalformed) {
  const std::vector<std::byte> garbage{std::byte{0xFF}, std::byte{0xFF}, std::byte{0xFF}};
  auto packet = encode_header({.magic = kVisionMagic,
                               .version = kWireVersion,
                               .kind = PacketKind::kVision,
                               .length = static_cast<std::uint32_t>(garbage.size())});
  packet.insert(packet.end(), garbage.begin(), garbage.end());
  EXPECT_EQ(decode_vision(packet).status, DecodeStatus::kMalformed);

  VisionFrame bad = sample_frame();
  bad.objects[0].pose.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)encode(bad), Error);
  bad.objects[0].pose.x = 0.0;
  bad.objects[0].confidence = 2.0F;
  EXPECT_THROW((void)encode(bad), Error);
  VisionFrame many;
  many.objects.resize(kMaxObjects + 1);
  EXPECT_THROW((void)encode(many), Error);
}

TEST(WirePacket, NanInsideAValidProtobufIsMalformed) {
  // Build the payload by hand: field 2 (x), wire type 1 (64-bit), NaN; wrapped in objects (field
  // 3).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::byte> object{std::byte{0x11}};
  const auto* raw = reinterpret_cast<const std::byte*>(&nan);
  object.insert(object.end(), raw, raw + sizeof nan);
  std::vector<std::byte> payload{std::byte{0x1A}, static_cast<std::byte>(object.size())};
  payload.insert(payload.end(), object.begin(), object.end());
  auto packet = encode_header({.magic = kVisionMagic,
                               .version = kWireVersion,
                               .kind = PacketKind::kVision,
                               .length = static_cast<std::uint32_t>(payload.size())});
  packet.insert(packet.end(), payload.begin(), payload.end());
  EXPECT_EQ(decode_vision(packet).status, DecodeStatus::kMalformed);
}

}  // namespace
}  // namespace ethoarena::wire

namespace ethoarena::wire {
namespace {

std::vector<std::byte> seed(const char* name) {
  const std::string text = read_file(std::string(ETHOARENA_TEST_DATA_DIR) + "/wire/fuzz/" + name);
  std::vector<std::byte> out(text.size());
  std::memcpy(out.data(), text.data(), text.size());
  return out;
}

// The seeds are written by tests/data/wire/make_seeds.py, an independent encoder of the same
// format.
TEST(WirePacket, SeedCorpusDecodesAsItsNameSays) {
  const auto frame = decode_vision(seed("vision_decode/two_objects"));
  ASSERT_TRUE(frame.ok()) << to_string(frame.status);
  EXPECT_EQ(frame.value->seq, 42U);
  ASSERT_EQ(frame.value->objects.size(), 2U);
  EXPECT_EQ(frame.value->objects[1].id, 10U);
  EXPECT_DOUBLE_EQ(frame.value->objects[1].pose.x, -1.5);
  EXPECT_EQ(decode_vision(seed("vision_decode/wrong_version")).status, DecodeStatus::kWrongVersion);
  EXPECT_EQ(decode_vision(seed("vision_decode/truncated")).status, DecodeStatus::kTruncated);
  EXPECT_TRUE(decode_vision(seed("vision_decode/empty_frame")).ok());

  FrameDecoder decoder;
  decoder.feed(seed("robot_link/crc_error"));
  const auto payload = decoder.next();
  ASSERT_TRUE(payload);
  EXPECT_EQ(decoder.stats().crc_errors, 1U);
  const auto status = decode_robot_status(*payload);
  ASSERT_TRUE(status.ok()) << to_string(status.status);
  EXPECT_EQ(status.value->gripper, GripperState::kHolding);
  EXPECT_EQ(status.value->error_text, "wheel slip");
  decoder.feed(seed("robot_link/command"));
  const auto command = decode_robot_command(*decoder.next());
  ASSERT_TRUE(command.ok());
  EXPECT_EQ(command.value->gripper, GripperCommand::kClose);
  EXPECT_DOUBLE_EQ(std::get<BaseVelocity>(command.value->motion).omega, 0.5);
}

}  // namespace
}  // namespace ethoarena::wire
