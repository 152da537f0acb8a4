#pragma once
/// @file
/// What ethoarena-ultrasonic-adapter does with each datagram on its port before trilateration:
/// decode it (core/wire, idl/wire/ultrasonic.proto), count every one it drops and why, and turn a
/// good frame of the expected tag into a RangeFrame. A frame whose sequence number is not after the
/// last accepted one (a duplicate, a reordered or replayed datagram) is refused; so is one of
/// another tag. Senders not on the adapter's allow list never reach the intake (the adapter counts
/// them here with count_refused_source). Never throws on network input.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "ethoarena/homecare/ultrasonic.hpp"
#include "ethoarena/wire/messages.hpp"
#include "ethoarena/wire/packet.hpp"

namespace ethoarena::homecare {

struct UltrasonicIntakeStats {
  std::uint64_t received = 0;   ///< datagrams offered (refused sources included)
  std::uint64_t accepted = 0;   ///< frames handed on
  std::uint64_t malformed = 0;  ///< every decode failure (the kinds below add up to it)
  std::uint64_t truncated = 0;
  std::uint64_t oversized = 0;
  std::uint64_t wrong_magic = 0;
  std::uint64_t wrong_version = 0;
  std::uint64_t wrong_kind = 0;
  std::uint64_t bad_payload = 0;     ///< the payload does not parse or has impossible values
  std::uint64_t refused_source = 0;  ///< not on the allow list
  std::uint64_t out_of_order = 0;    ///< sequence number not after the last accepted one
  std::uint64_t unknown_tag = 0;     ///< a frame of another tag
  friend bool operator==(const UltrasonicIntakeStats&, const UltrasonicIntakeStats&) = default;
};

class UltrasonicIntake {
 public:
  explicit UltrasonicIntake(std::uint32_t tag = 1) : tag_(tag) {}

  /// One datagram: the frame when it is good (its time still in the sender's µs), else nothing
  /// (counted).
  [[nodiscard]] std::optional<wire::UltrasonicFrame> accept(
      std::span<const std::byte> datagram) noexcept;
  /// A datagram the transport refused for its sender (allow list) or its size (longer than the
  /// buffer: counted as oversized).
  void count_refused_source() noexcept;
  void count_oversized() noexcept;

  [[nodiscard]] const UltrasonicIntakeStats& stats() const noexcept { return stats_; }

 private:
  void count(wire::DecodeStatus status) noexcept;
  std::uint32_t tag_;
  UltrasonicIntakeStats stats_;
  std::optional<std::uint64_t> last_seq_;
};

/// The wire frame as the trilaterator's input at simulation time `time` [s] (the caller maps the
/// frame's µs clock onto its own: in lock-step the step's exact time).
[[nodiscard]] RangeFrame to_range_frame(const wire::UltrasonicFrame& frame, double time);
/// A simulated frame as a wire frame (time in µs, rounded).
[[nodiscard]] wire::UltrasonicFrame to_wire(const RangeFrame& frame);

}  // namespace ethoarena::homecare
