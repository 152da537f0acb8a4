#pragma once
/// @file
/// The ethoarena packet: a fixed 12-byte header followed by one protobuf payload.
///
///   offset 0  magic    4 bytes  "EAVI" (vision system), "EARB" (robot link), "EAUS" (ultrasonic
///                               positioning) or "EAPD" (the home-care Pioneer robot link)
///   offset 4  version  1 byte   kWireVersion
///   offset 5  kind     1 byte   PacketKind
///   offset 6  flags    2 bytes  0 (reserved, ignored)
///   offset 8  length   4 bytes  payload length, little endian
///   offset 12 payload  `length` bytes of the protobuf message of that kind
///
/// The magic tells a wrong sender (another program on the port) from a damaged packet; the version
/// lets a receiver refuse a newer wire format instead of misreading it. Decoding never throws: it
/// returns a DecodeStatus so that a receiver can count what it drops and keep running.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "ethoarena/wire/messages.hpp"

namespace ethoarena::wire {

inline constexpr std::uint8_t kWireVersion = 1;
inline constexpr std::size_t kHeaderSize = 12;
/// Largest packet (header + payload) a receiver accepts; a UDP datagram or serial frame beyond is
/// dropped.
inline constexpr std::size_t kMaxPacketSize = 4096;
/// Most objects one vision packet may carry.
inline constexpr std::size_t kMaxObjects = 64;

enum class PacketKind : std::uint8_t {
  kVision = 1,
  kRobotCommand = 2,
  kRobotStatus = 3,
  kUltrasonic = 4,
  kPioneerCommand = 5,
  kPioneerStatus = 6,
};
/// Most readings one ultrasonic frame may carry (beacons of one apartment).
inline constexpr std::size_t kMaxUltrasonicReadings = 64;
/// Longest spoken text of the alert device [bytes].
inline constexpr std::size_t kMaxSpeech = 256;

enum class DecodeStatus : std::uint8_t {
  kOk,
  kTruncated,     ///< shorter than the header, or than header + declared length
  kOversized,     ///< longer than kMaxPacketSize, or too many objects
  kWrongMagic,    ///< not an ethoarena packet of this link (a wrong sender)
  kWrongVersion,  ///< an ethoarena packet of another wire version
  kWrongKind,     ///< a valid packet of another kind (e.g. a command where status was expected)
  kMalformed,     ///< bad payload: does not parse, trailing bytes, NaN/Inf or out-of-range values
};

[[nodiscard]] const char* to_string(DecodeStatus status) noexcept;

/// A decoded value or the reason there is none.
template <typename T>
struct Decoded {
  DecodeStatus status = DecodeStatus::kMalformed;
  std::optional<T> value;
  [[nodiscard]] bool ok() const noexcept { return status == DecodeStatus::kOk; }
};

/// The four magic bytes of each link.
inline constexpr std::uint32_t kVisionMagic = 0x49564145;      // "EAVI" read little endian
inline constexpr std::uint32_t kRobotMagic = 0x42524145;       // "EARB" read little endian
inline constexpr std::uint32_t kUltrasonicMagic = 0x53554145;  // "EAUS" read little endian
inline constexpr std::uint32_t kPioneerMagic = 0x44504145;     // "EAPD" read little endian

struct PacketHeader {
  std::uint32_t magic = 0;
  std::uint8_t version = 0;
  PacketKind kind = PacketKind::kVision;
  std::uint32_t length = 0;
};

/// Checks the header only (magic, version, kind, length against the buffer). The payload span is
/// valid when the status is kOk.
struct HeaderCheck {
  DecodeStatus status = DecodeStatus::kMalformed;
  PacketHeader header;
  std::span<const std::byte> payload;
};
[[nodiscard]] HeaderCheck check_header(std::span<const std::byte> packet, std::uint32_t magic,
                                       PacketKind kind) noexcept;

/// Serialises header + payload. Throws ethoarena::Error (validation) for values that decode would
/// refuse (NaN, too many objects), so a sender never emits what its peer drops.
[[nodiscard]] std::vector<std::byte> encode(const VisionFrame& frame);
[[nodiscard]] std::vector<std::byte> encode(const RobotCommand& command);
[[nodiscard]] std::vector<std::byte> encode(const RobotStatus& status);
[[nodiscard]] std::vector<std::byte> encode(const UltrasonicFrame& frame);
[[nodiscard]] std::vector<std::byte> encode(const PioneerCommand& command);
[[nodiscard]] std::vector<std::byte> encode(const PioneerStatus& status);

[[nodiscard]] Decoded<VisionFrame> decode_vision(std::span<const std::byte> packet) noexcept;
[[nodiscard]] Decoded<RobotCommand> decode_robot_command(
    std::span<const std::byte> packet) noexcept;
[[nodiscard]] Decoded<RobotStatus> decode_robot_status(std::span<const std::byte> packet) noexcept;
/// An ultrasonic frame: at most kMaxUltrasonicReadings readings, beacon indices below 65536.
[[nodiscard]] Decoded<UltrasonicFrame> decode_ultrasonic(
    std::span<const std::byte> packet) noexcept;
/// Pioneer packets: finite numbers, step_s in [0, 1], LED 0..4, speech at most kMaxSpeech bytes.
[[nodiscard]] Decoded<PioneerCommand> decode_pioneer_command(
    std::span<const std::byte> packet) noexcept;
[[nodiscard]] Decoded<PioneerStatus> decode_pioneer_status(
    std::span<const std::byte> packet) noexcept;

/// Builds a header by hand (for tests and for senders of other versions).
[[nodiscard]] std::vector<std::byte> encode_header(const PacketHeader& header);

}  // namespace ethoarena::wire
