#include "ethoarena/wire/serial_framer.hpp"

#include <algorithm>

#include "ethoarena/common/error.hpp"

namespace ethoarena::wire {

std::uint16_t crc16_ccitt(std::span<const std::byte> data, std::uint16_t crc) noexcept {
  for (const std::byte b : data) {
    crc ^= static_cast<std::uint16_t>(std::to_integer<std::uint16_t>(b) << 8U);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000U) != 0 ? static_cast<std::uint16_t>((crc << 1U) ^ 0x1021U)
                                 : static_cast<std::uint16_t>(crc << 1U);
    }
  }
  return crc;
}

std::vector<std::byte> encode_frame(std::span<const std::byte> payload) {
  if (payload.size() > kMaxFramePayload) {
    throw Error(ErrorCategory::kValidation, "serial frame payload of " +
                                                std::to_string(payload.size()) + " bytes exceeds " +
                                                std::to_string(kMaxFramePayload));
  }
  std::vector<std::byte> frame;
  frame.reserve(payload.size() + kFrameOverhead);
  const auto length = static_cast<std::uint16_t>(payload.size());
  frame.push_back(kSync0);
  frame.push_back(kSync1);
  frame.push_back(static_cast<std::byte>(length & 0xFFU));
  frame.push_back(static_cast<std::byte>(length >> 8U));
  frame.insert(frame.end(), payload.begin(), payload.end());
  const std::uint16_t crc = crc16_ccitt(std::span(frame).subspan(2));
  frame.push_back(static_cast<std::byte>(crc & 0xFFU));
  frame.push_back(static_cast<std::byte>(crc >> 8U));
  return frame;
}

void FrameDecoder::feed(std::span<const std::byte> bytes) {
  // Compact lazily so that feeding byte by byte stays linear.
  if (start_ > 0 && start_ >= buffer_.size() / 2) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void FrameDecoder::skip(std::size_t n) noexcept {
  start_ += n;
}

void FrameDecoder::reset() noexcept {
  buffer_.clear();
  start_ = 0;
}

std::optional<std::vector<std::byte>> FrameDecoder::next() {
  while (true) {
    const std::span<const std::byte> data = std::span(buffer_).subspan(start_);
    // Search for the sync pair; a lone trailing 0xA5 may be the start of the next one.
    std::size_t pos = 0;
    while (pos + 1 < data.size() && !(data[pos] == kSync0 && data[pos + 1] == kSync1))
      ++pos;
    if (pos + 1 >= data.size()) {
      const std::size_t keep = (!data.empty() && data.back() == kSync0) ? 1 : 0;
      stats_.skipped_bytes += data.size() - keep;
      skip(data.size() - keep);
      return std::nullopt;
    }
    stats_.skipped_bytes += pos;
    skip(pos);
    const std::span<const std::byte> frame = std::span(buffer_).subspan(start_);
    if (frame.size() < 4) return std::nullopt;
    const std::size_t length =
        std::to_integer<std::size_t>(frame[2]) | (std::to_integer<std::size_t>(frame[3]) << 8U);
    if (length > max_payload_) {
      ++stats_.bad_lengths;
      ++stats_.skipped_bytes;
      skip(1);
      continue;
    }
    if (frame.size() < length + kFrameOverhead) return std::nullopt;
    const std::uint16_t expected = crc16_ccitt(frame.subspan(2, length + 2));
    const std::uint16_t got =
        static_cast<std::uint16_t>(std::to_integer<std::uint16_t>(frame[length + 4]) |
                                   (std::to_integer<std::uint16_t>(frame[length + 5]) << 8U));
    if (expected != got) {
      ++stats_.crc_errors;
      ++stats_.skipped_bytes;
      skip(1);
      continue;
    }
    std::vector<std::byte> payload(frame.begin() + 4,
                                   frame.begin() + 4 + static_cast<std::ptrdiff_t>(length));
    skip(length + kFrameOverhead);
    ++stats_.frames;
    return payload;
  }
}

}  // namespace ethoarena::wire
