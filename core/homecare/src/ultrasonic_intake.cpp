#include "ethoarena/homecare/ultrasonic_intake.hpp"

#include <cmath>

namespace ethoarena::homecare {

void UltrasonicIntake::count(wire::DecodeStatus status) noexcept {
  ++stats_.malformed;
  switch (status) {
    case wire::DecodeStatus::kTruncated:
      ++stats_.truncated;
      break;
    case wire::DecodeStatus::kOversized:
      ++stats_.oversized;
      break;
    case wire::DecodeStatus::kWrongMagic:
      ++stats_.wrong_magic;
      break;
    case wire::DecodeStatus::kWrongVersion:
      ++stats_.wrong_version;
      break;
    case wire::DecodeStatus::kWrongKind:
      ++stats_.wrong_kind;
      break;
    case wire::DecodeStatus::kMalformed:
    case wire::DecodeStatus::kOk:
      ++stats_.bad_payload;
      break;
  }
}

std::optional<wire::UltrasonicFrame> UltrasonicIntake::accept(
    std::span<const std::byte> datagram) noexcept {
  ++stats_.received;
  wire::Decoded<wire::UltrasonicFrame> d = wire::decode_ultrasonic(datagram);
  if (!d.ok()) {
    count(d.status);
    return std::nullopt;
  }
  if (d.value->tag != tag_) {
    ++stats_.unknown_tag;
    return std::nullopt;
  }
  if (last_seq_ && d.value->seq <= *last_seq_) {
    ++stats_.out_of_order;
    return std::nullopt;
  }
  last_seq_ = d.value->seq;
  ++stats_.accepted;
  return std::move(d.value);
}

void UltrasonicIntake::count_refused_source() noexcept {
  ++stats_.received;
  ++stats_.refused_source;
}

void UltrasonicIntake::count_oversized() noexcept {
  ++stats_.received;
  count(wire::DecodeStatus::kOversized);
}

RangeFrame to_range_frame(const wire::UltrasonicFrame& frame, double time) {
  RangeFrame out;
  out.sequence = static_cast<std::uint32_t>(frame.seq);
  out.time = time;
  out.tag = frame.tag;
  out.readings.reserve(frame.readings.size());
  for (const auto& r : frame.readings)
    out.readings.push_back({static_cast<std::uint16_t>(r.beacon), r.tof_us});
  return out;
}

wire::UltrasonicFrame to_wire(const RangeFrame& frame) {
  wire::UltrasonicFrame out;
  out.seq = frame.sequence;
  out.time_us = static_cast<std::uint64_t>(std::llround(std::max(0.0, frame.time) * 1e6));
  out.tag = frame.tag;
  out.readings.reserve(frame.readings.size());
  for (const auto& r : frame.readings)
    out.readings.push_back({r.beacon, r.tof_us});
  return out;
}

}  // namespace ethoarena::homecare
