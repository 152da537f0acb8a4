// Any bytes as a recording file: the reader either throws ethoarena::Error or returns a
// recording whose samples and report are consistent, in both modes, and the replay pacing of
// what it returns is computed without overflow. Random bytes rarely pass a block checksum, so
// each input is also read a second time framed as valid blocks (the frame of
// idl/recorder/recording.proto with a correct CRC-32): that reaches the protobuf parsing and the
// checks behind it.
#include <zlib.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "ethoarena/common/error.hpp"
#include "ethoarena/recording/format.hpp"

namespace {

// One stored (uncompressed) block around `body`.
std::string frame(std::string_view body) {
  std::string f(20, '\0');
  f[0] = 'E';
  f[1] = 'A';
  f[2] = 'R';
  f[3] = 'B';
  const auto put = [&](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
      f[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xFFU);
  };
  put(8, static_cast<std::uint32_t>(body.size()));
  put(12, static_cast<std::uint32_t>(body.size()));
  auto crc = ::crc32(0L, reinterpret_cast<const Bytef*>(f.data()), 16);
  crc = ::crc32(crc, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
  put(16, static_cast<std::uint32_t>(crc));
  f.append(body);
  return f;
}

void read_both_ways(std::string_view bytes) {
  using namespace ethoarena;
  const std::size_t size = bytes.size();
  bool strict_ok = false;
  std::size_t strict_samples = 0;
  try {
    const auto rec = recording::parse_recording(bytes, "fuzz.rec", recording::ReadMode::kStrict);
    strict_ok = true;
    strict_samples = rec.samples.size();
    if (!rec.report.complete) std::abort();  // strict reading returns complete files only
  } catch (const Error&) {
  }
  try {
    const auto rec = recording::parse_recording(bytes, "fuzz.rec", recording::ReadMode::kRecover);
    if (rec.report.good_bytes > rec.report.file_bytes || rec.report.file_bytes != size)
      std::abort();
    if (strict_ok && (!rec.report.complete || rec.samples.size() != strict_samples)) std::abort();
    for (const auto& s : rec.samples) {
      if (s.topic >= rec.topics.size() || s.offset >= size) std::abort();
    }
    (void)recording::describe(rec);
    const auto offsets = recording::replay_offsets(rec, std::chrono::seconds(10));
    for (std::size_t i = 1; i < offsets.size(); ++i) {
      if (offsets[i] < offsets[i - 1]) std::abort();  // pacing never goes backwards
    }
    (void)recording::long_gaps(rec, std::chrono::seconds(10));
  } catch (const Error&) {
    if (strict_ok) std::abort();  // what strict accepts, recovery accepts too
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  read_both_ways(bytes);
  if (size > 0) {
    // First byte: where the input splits into the bodies of a first (header) and further blocks.
    const std::size_t split = std::min<std::size_t>(static_cast<std::uint8_t>(bytes[0]), size - 1);
    std::string framed = frame(bytes.substr(1, split));
    for (std::size_t at = 1 + split; at < size; at += 64)
      framed += frame(bytes.substr(at, 64));
    read_both_ways(framed);
  }
  return 0;
}
