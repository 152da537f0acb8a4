#pragma once
/// @file
/// Byte-stream framing for the robot's serial line (Bluetooth as RS-232), where bytes can be lost,
/// duplicated or start mid-frame:
///
///   0xA5 0x5A | length (2 bytes, little endian) | payload (length bytes) | CRC-16 (2 bytes, little
///   endian)
///
/// The CRC is CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF) over the length and the payload. The
/// decoder is incremental (feed it whatever read() returned) and resynchronises after garbage:
/// bytes before a sync pattern are skipped, and after a CRC error or an impossible length it
/// restarts the search one byte after the false sync, so a real frame that began inside the damaged
/// one is still found.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace ethoarena::wire {

inline constexpr std::byte kSync0{0xA5};
inline constexpr std::byte kSync1{0x5A};
inline constexpr std::size_t kFrameOverhead = 6;
/// Largest payload a frame may carry.
inline constexpr std::size_t kMaxFramePayload = 4096;

/// CRC-16/CCITT-FALSE; crc16_ccitt("123456789") == 0x29B1.
[[nodiscard]] std::uint16_t crc16_ccitt(std::span<const std::byte> data,
                                        std::uint16_t crc = 0xFFFF) noexcept;

/// Wraps a payload in a frame. Throws ethoarena::Error (validation) if it exceeds kMaxFramePayload.
[[nodiscard]] std::vector<std::byte> encode_frame(std::span<const std::byte> payload);

struct FramerStats {
  std::uint64_t frames = 0;         ///< good frames returned
  std::uint64_t crc_errors = 0;     ///< complete frames whose CRC did not match
  std::uint64_t bad_lengths = 0;    ///< sync followed by a length above kMaxFramePayload
  std::uint64_t skipped_bytes = 0;  ///< bytes discarded while searching for a sync
  friend bool operator==(const FramerStats&, const FramerStats&) = default;
};

class FrameDecoder {
 public:
  explicit FrameDecoder(std::size_t max_payload = kMaxFramePayload) : max_payload_(max_payload) {}

  /// Appends received bytes.
  void feed(std::span<const std::byte> bytes);
  /// The next complete, CRC-checked payload, or nullopt when more bytes are needed.
  [[nodiscard]] std::optional<std::vector<std::byte>> next();
  /// Drops buffered bytes (after a reconnect: the old stream's tail is meaningless).
  void reset() noexcept;

  [[nodiscard]] const FramerStats& stats() const noexcept { return stats_; }
  [[nodiscard]] std::size_t buffered() const noexcept { return buffer_.size() - start_; }

 private:
  void skip(std::size_t n) noexcept;

  std::size_t max_payload_;
  std::vector<std::byte> buffer_;
  std::size_t start_ = 0;
  FramerStats stats_;
};

}  // namespace ethoarena::wire
