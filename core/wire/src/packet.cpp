#include "ethoarena/wire/packet.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "ethoarena/common/error.hpp"
#include "pioneer.pb.h"
#include "robot.pb.h"
#include "ultrasonic.pb.h"
#include "vision.pb.h"

namespace ethoarena::wire {
namespace {

namespace pb = ethoarena::wire::v1;

void put_u32(std::byte* out, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i)
    out[i] = static_cast<std::byte>((v >> (8U * static_cast<unsigned>(i))) & 0xFFU);
}

std::uint32_t get_u32(std::span<const std::byte> in) noexcept {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = (v << 8U) | std::to_integer<std::uint32_t>(in[static_cast<std::size_t>(i)]);
  return v;
}

bool finite(double v) noexcept {
  return std::isfinite(v);
}
bool finite(const pb::Pose2& p) noexcept {
  return finite(p.x()) && finite(p.y()) && finite(p.heading());
}
bool finite(const Pose2& p) noexcept {
  return finite(p.x) && finite(p.y) && finite(p.heading);
}
bool finite(const BaseVelocity& v) noexcept {
  return finite(v.vx) && finite(v.vy) && finite(v.omega);
}
bool finite(const HeadPose& h) noexcept {
  return finite(h.pan) && finite(h.tilt) && finite(h.roll);
}
bool finite(const Tail& t) noexcept {
  return finite(t.wag_rate_hz) && finite(t.length);
}

void refuse(const char* what) {
  throw Error(ErrorCategory::kValidation, std::string("wire encode: ") + what);
}

template <typename Message>
std::vector<std::byte> with_header(const Message& message, std::uint32_t magic, PacketKind kind) {
  const std::size_t size = message.ByteSizeLong();
  if (size + kHeaderSize > kMaxPacketSize) refuse("packet exceeds kMaxPacketSize");
  std::vector<std::byte> out = encode_header({.magic = magic,
                                              .version = kWireVersion,
                                              .kind = kind,
                                              .length = static_cast<std::uint32_t>(size)});
  out.resize(kHeaderSize + size);
  if (!message.SerializeToArray(out.data() + kHeaderSize, static_cast<int>(size)))
    refuse("protobuf serialisation failed");
  return out;
}

template <typename Message>
DecodeStatus parse(std::span<const std::byte> packet, std::uint32_t magic, PacketKind kind,
                   Message& message) noexcept {
  const HeaderCheck check = check_header(packet, magic, kind);
  if (check.status != DecodeStatus::kOk) return check.status;
  try {
    if (!message.ParseFromArray(check.payload.data(), static_cast<int>(check.payload.size()))) {
      return DecodeStatus::kMalformed;
    }
  } catch (
      ...) {  // allocation failure inside protobuf: treat as a bad packet, never crash the receiver
    return DecodeStatus::kMalformed;
  }
  return DecodeStatus::kOk;
}

/// The one decoding skeleton of every link: header and protobuf (parse), then `convert(message,
/// value)` checks the message's values and fills the C++ value, answering kOk or why not. A throw
/// inside (an allocation failure) is a malformed packet: a receiver never crashes on one.
template <typename Value, typename Message, typename Convert>
Decoded<Value> decode_as(std::span<const std::byte> packet, std::uint32_t magic, PacketKind kind,
                         Convert convert) noexcept {
  Decoded<Value> result;
  Message message;
  result.status = parse(packet, magic, kind, message);
  if (result.status != DecodeStatus::kOk) return result;
  try {
    Value value{};
    result.status = convert(message, value);
    if (result.status == DecodeStatus::kOk) result.value = std::move(value);
  } catch (...) {
    result.status = DecodeStatus::kMalformed;
  }
  return result;
}

Pose2 from_pb(const pb::Pose2& p) {
  return {.x = p.x(), .y = p.y(), .heading = p.heading()};
}
void to_pb(const Pose2& p, pb::Pose2& out) {
  out.set_x(p.x);
  out.set_y(p.y);
  out.set_heading(p.heading);
}
BaseVelocity from_pb(const pb::BaseVelocity& v) {
  return {.vx = v.vx(), .vy = v.vy(), .omega = v.omega()};
}
void to_pb(const BaseVelocity& v, pb::BaseVelocity& out) {
  out.set_vx(v.vx);
  out.set_vy(v.vy);
  out.set_omega(v.omega);
}

}  // namespace

const char* to_string(DecodeStatus status) noexcept {
  switch (status) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kTruncated:
      return "truncated";
    case DecodeStatus::kOversized:
      return "oversized";
    case DecodeStatus::kWrongMagic:
      return "wrong magic";
    case DecodeStatus::kWrongVersion:
      return "wrong version";
    case DecodeStatus::kWrongKind:
      return "wrong kind";
    case DecodeStatus::kMalformed:
      return "malformed";
  }
  return "?";
}

const char* to_string(GripperState state) noexcept {
  switch (state) {
    case GripperState::kUnknown:
      return "unknown";
    case GripperState::kOpen:
      return "open";
    case GripperState::kMoving:
      return "moving";
    case GripperState::kClosedEmpty:
      return "closed-empty";
    case GripperState::kHolding:
      return "holding";
  }
  return "?";
}

std::vector<std::byte> encode_header(const PacketHeader& header) {
  std::vector<std::byte> out(kHeaderSize, std::byte{0});
  put_u32(out.data(), header.magic);
  out[4] = static_cast<std::byte>(header.version);
  out[5] = static_cast<std::byte>(header.kind);
  put_u32(out.data() + 8, header.length);
  return out;
}

HeaderCheck check_header(std::span<const std::byte> packet, std::uint32_t magic,
                         PacketKind kind) noexcept {
  HeaderCheck check;
  if (packet.size() > kMaxPacketSize) {
    check.status = DecodeStatus::kOversized;
    return check;
  }
  // A wrong sender is recognisable from its first bytes even when the packet is short.
  const std::size_t magic_bytes = std::min<std::size_t>(packet.size(), 4);
  std::byte expected[4];
  put_u32(expected, magic);
  if (magic_bytes > 0 && std::memcmp(packet.data(), expected, magic_bytes) != 0) {
    check.status = DecodeStatus::kWrongMagic;
    return check;
  }
  if (packet.size() < kHeaderSize) {
    check.status = DecodeStatus::kTruncated;
    return check;
  }
  check.header.magic = get_u32(packet);
  check.header.version = std::to_integer<std::uint8_t>(packet[4]);
  check.header.kind = static_cast<PacketKind>(std::to_integer<std::uint8_t>(packet[5]));
  check.header.length = get_u32(packet.subspan(8, 4));
  if (check.header.version != kWireVersion) {
    check.status = DecodeStatus::kWrongVersion;
    return check;
  }
  if (check.header.length > kMaxPacketSize - kHeaderSize) {
    check.status = DecodeStatus::kOversized;
    return check;
  }
  if (packet.size() < kHeaderSize + check.header.length) {
    check.status = DecodeStatus::kTruncated;
    return check;
  }
  if (packet.size() > kHeaderSize + check.header.length) {
    check.status = DecodeStatus::kMalformed;
    return check;
  }
  if (check.header.kind != kind) {
    check.status = DecodeStatus::kWrongKind;
    return check;
  }
  check.payload = packet.subspan(kHeaderSize, check.header.length);
  check.status = DecodeStatus::kOk;
  return check;
}

std::vector<std::byte> encode(const VisionFrame& frame) {
  if (frame.objects.size() > kMaxObjects) refuse("too many objects in a vision packet");
  pb::VisionPacket message;
  message.set_seq(frame.seq);
  message.set_capture_time_us(frame.capture_time_us);
  for (const TaggedObject& object : frame.objects) {
    if (!finite(object.pose) || !(object.confidence >= 0.0F && object.confidence <= 1.0F)) {
      refuse("vision object with non-finite pose or confidence outside [0, 1]");
    }
    pb::TaggedObject* out = message.add_objects();
    out->set_id(object.id);
    out->set_x(object.pose.x);
    out->set_y(object.pose.y);
    out->set_heading(object.pose.heading);
    out->set_confidence(object.confidence);
  }
  return with_header(message, kVisionMagic, PacketKind::kVision);
}

Decoded<VisionFrame> decode_vision(std::span<const std::byte> packet) noexcept {
  return decode_as<VisionFrame, pb::VisionPacket>(
      packet, kVisionMagic, PacketKind::kVision,
      [](const pb::VisionPacket& message, VisionFrame& frame) {
        if (static_cast<std::size_t>(message.objects_size()) > kMaxObjects)
          return DecodeStatus::kOversized;
        frame.seq = message.seq();
        frame.capture_time_us = message.capture_time_us();
        frame.objects.reserve(static_cast<std::size_t>(message.objects_size()));
        for (const pb::TaggedObject& object : message.objects()) {
          const TaggedObject value{
              .id = object.id(),
              .pose = {.x = object.x(), .y = object.y(), .heading = object.heading()},
              .confidence = object.confidence()};
          if (!finite(value.pose) || !(value.confidence >= 0.0F && value.confidence <= 1.0F))
            return DecodeStatus::kMalformed;
          frame.objects.push_back(value);
        }
        return DecodeStatus::kOk;
      });
}

std::vector<std::byte> encode(const RobotCommand& command) {
  pb::RobotCommand message;
  message.set_seq(command.seq);
  message.set_time_us(command.time_us);
  if (const auto* velocity = std::get_if<BaseVelocity>(&command.motion)) {
    if (!finite(*velocity)) refuse("non-finite base velocity");
    to_pb(*velocity, *message.mutable_velocity());
  } else {
    const Pose2& target = std::get<Pose2>(command.motion);
    if (!finite(target)) refuse("non-finite target pose");
    to_pb(target, *message.mutable_target());
  }
  if (!finite(command.head) || !finite(command.tail)) refuse("non-finite head or tail");
  message.mutable_head()->set_pan(command.head.pan);
  message.mutable_head()->set_tilt(command.head.tilt);
  message.mutable_head()->set_roll(command.head.roll);
  message.set_gripper(static_cast<pb::GripperCommand>(command.gripper));
  message.mutable_tail()->set_wag_rate_hz(command.tail.wag_rate_hz);
  message.mutable_tail()->set_length(command.tail.length);
  message.set_stop(command.stop);
  return with_header(message, kRobotMagic, PacketKind::kRobotCommand);
}

Decoded<RobotCommand> decode_robot_command(std::span<const std::byte> packet) noexcept {
  return decode_as<RobotCommand, pb::RobotCommand>(
      packet, kRobotMagic, PacketKind::kRobotCommand,
      [](const pb::RobotCommand& message, RobotCommand& command) {
        command.seq = message.seq();
        command.time_us = message.time_us();
        if (message.has_target()) {
          command.motion = from_pb(message.target());
        } else {
          command.motion = from_pb(message.velocity());
        }
        command.head = {.pan = message.head().pan(),
                        .tilt = message.head().tilt(),
                        .roll = message.head().roll()};
        command.tail = {.wag_rate_hz = message.tail().wag_rate_hz(),
                        .length = message.tail().length()};
        const int gripper = message.gripper();
        command.stop = message.stop();
        const bool motion_ok = std::visit([](const auto& m) { return finite(m); }, command.motion);
        if (!motion_ok || !finite(command.head) || !finite(command.tail) || gripper < 0 ||
            gripper > 2)
          return DecodeStatus::kMalformed;
        command.gripper = static_cast<GripperCommand>(gripper);
        return DecodeStatus::kOk;
      });
}

std::vector<std::byte> encode(const RobotStatus& status) {
  if (!finite(status.odometry) || !finite(status.velocity) || !std::isfinite(status.battery)) {
    refuse("non-finite robot status");
  }
  pb::RobotStatus message;
  message.set_seq(status.seq);
  message.set_time_us(status.time_us);
  message.set_online(status.online);
  message.set_battery(status.battery);
  to_pb(status.odometry, *message.mutable_odometry());
  to_pb(status.velocity, *message.mutable_velocity());
  message.set_gripper(static_cast<pb::GripperState>(status.gripper));
  message.set_error_code(status.error_code);
  message.set_error_text(status.error_text);
  message.set_last_command_seq(status.last_command_seq);
  return with_header(message, kRobotMagic, PacketKind::kRobotStatus);
}

Decoded<RobotStatus> decode_robot_status(std::span<const std::byte> packet) noexcept {
  return decode_as<RobotStatus, pb::RobotStatus>(
      packet, kRobotMagic, PacketKind::kRobotStatus,
      [](const pb::RobotStatus& message, RobotStatus& status) {
        const int gripper = message.gripper();
        if (!finite(message.odometry()) || !std::isfinite(message.battery()) || gripper < 0 ||
            gripper > 4 || !finite(from_pb(message.velocity())))
          return DecodeStatus::kMalformed;
        status = RobotStatus{.seq = message.seq(),
                             .time_us = message.time_us(),
                             .online = message.online(),
                             .battery = message.battery(),
                             .odometry = from_pb(message.odometry()),
                             .velocity = from_pb(message.velocity()),
                             .gripper = static_cast<GripperState>(gripper),
                             .error_code = message.error_code(),
                             .error_text = message.error_text(),
                             .last_command_seq = message.last_command_seq()};
        return DecodeStatus::kOk;
      });
}

std::vector<std::byte> encode(const UltrasonicFrame& frame) {
  if (frame.readings.size() > kMaxUltrasonicReadings) refuse("too many ultrasonic readings");
  pb::UltrasonicFrame message;
  message.set_seq(frame.seq);
  message.set_time_us(frame.time_us);
  message.set_tag(frame.tag);
  for (const UltrasonicReading& r : frame.readings) {
    if (r.beacon > 0xFFFFU) refuse("beacon index above 65535");
    pb::UltrasonicReading* out = message.add_readings();
    out->set_beacon(r.beacon);
    out->set_tof_us(r.tof_us);
  }
  return with_header(message, kUltrasonicMagic, PacketKind::kUltrasonic);
}

Decoded<UltrasonicFrame> decode_ultrasonic(std::span<const std::byte> packet) noexcept {
  return decode_as<UltrasonicFrame, pb::UltrasonicFrame>(
      packet, kUltrasonicMagic, PacketKind::kUltrasonic,
      [](const pb::UltrasonicFrame& message, UltrasonicFrame& frame) {
        if (static_cast<std::size_t>(message.readings_size()) > kMaxUltrasonicReadings)
          return DecodeStatus::kOversized;
        frame.seq = message.seq();
        frame.time_us = message.time_us();
        frame.tag = message.tag();
        frame.readings.reserve(static_cast<std::size_t>(message.readings_size()));
        for (const pb::UltrasonicReading& r : message.readings()) {
          if (r.beacon() > 0xFFFFU) return DecodeStatus::kMalformed;
          frame.readings.push_back({.beacon = r.beacon(), .tof_us = r.tof_us()});
        }
        return DecodeStatus::kOk;
      });
}

namespace {

bool valid(const AlertDevice& d) noexcept {
  return finite(d.left_ear_deg) && finite(d.right_ear_deg) && d.led <= 4 &&
         d.speech.size() <= kMaxSpeech;
}
void to_pb(const AlertDevice& d, pb::AlertDevice& out) {
  out.set_left_ear_deg(d.left_ear_deg);
  out.set_right_ear_deg(d.right_ear_deg);
  out.set_led(d.led);
  out.set_led_on(d.led_on);
  out.set_speech(d.speech);
}
AlertDevice from_pb(const pb::AlertDevice& d) {
  return {.left_ear_deg = d.left_ear_deg(),
          .right_ear_deg = d.right_ear_deg(),
          .led = d.led(),
          .led_on = d.led_on(),
          .speech = d.speech()};
}

}  // namespace

std::vector<std::byte> encode(const PioneerCommand& command) {
  if (!finite(command.v) || !finite(command.w) || !(command.step_s >= 0 && command.step_s <= 1) ||
      !valid(command.device))
    refuse("pioneer command with a non-finite speed, a step outside [0, 1] s or a bad device");
  pb::PioneerCommand message;
  message.set_seq(command.seq);
  message.set_time_us(command.time_us);
  message.set_v(command.v);
  message.set_w(command.w);
  message.set_step_s(command.step_s);
  to_pb(command.device, *message.mutable_device());
  message.set_stop(command.stop);
  return with_header(message, kPioneerMagic, PacketKind::kPioneerCommand);
}

Decoded<PioneerCommand> decode_pioneer_command(std::span<const std::byte> packet) noexcept {
  return decode_as<PioneerCommand, pb::PioneerCommand>(
      packet, kPioneerMagic, PacketKind::kPioneerCommand,
      [](const pb::PioneerCommand& message, PioneerCommand& c) {
        c = PioneerCommand{.seq = message.seq(),
                           .time_us = message.time_us(),
                           .v = message.v(),
                           .w = message.w(),
                           .step_s = message.step_s(),
                           .device = from_pb(message.device()),
                           .stop = message.stop()};
        const bool ok =
            finite(c.v) && finite(c.w) && c.step_s >= 0 && c.step_s <= 1 && valid(c.device);
        return ok ? DecodeStatus::kOk : DecodeStatus::kMalformed;
      });
}

std::vector<std::byte> encode(const PioneerStatus& status) {
  if (!finite(status.x) || !finite(status.y) || !finite(status.theta) || !finite(status.v) ||
      !finite(status.w) || !valid(status.device))
    refuse("non-finite pioneer status or a bad device");
  pb::PioneerStatus message;
  message.set_seq(status.seq);
  message.set_time_us(status.time_us);
  message.set_x(status.x);
  message.set_y(status.y);
  message.set_theta(status.theta);
  message.set_v(status.v);
  message.set_w(status.w);
  message.set_bumped(status.bumped);
  message.set_stopped_by_silence(status.stopped_by_silence);
  message.set_last_command_seq(status.last_command_seq);
  to_pb(status.device, *message.mutable_device());
  return with_header(message, kPioneerMagic, PacketKind::kPioneerStatus);
}

Decoded<PioneerStatus> decode_pioneer_status(std::span<const std::byte> packet) noexcept {
  return decode_as<PioneerStatus, pb::PioneerStatus>(
      packet, kPioneerMagic, PacketKind::kPioneerStatus,
      [](const pb::PioneerStatus& message, PioneerStatus& s) {
        s = PioneerStatus{.seq = message.seq(),
                          .time_us = message.time_us(),
                          .x = message.x(),
                          .y = message.y(),
                          .theta = message.theta(),
                          .v = message.v(),
                          .w = message.w(),
                          .bumped = message.bumped(),
                          .stopped_by_silence = message.stopped_by_silence(),
                          .last_command_seq = message.last_command_seq(),
                          .device = from_pb(message.device())};
        const bool ok = finite(s.x) && finite(s.y) && finite(s.theta) && finite(s.v) &&
                        finite(s.w) && valid(s.device);
        return ok ? DecodeStatus::kOk : DecodeStatus::kMalformed;
      });
}

}  // namespace ethoarena::wire
