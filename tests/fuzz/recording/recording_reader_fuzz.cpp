// Any bytes as a recording file: the reader either throws ethoarena::Error or returns a
// recording whose samples and report are consistent, in both modes, and the replay pacing of
// what it returns is computed without overflow.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "ethoarena/common/error.hpp"
#include "ethoarena/recording/format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ethoarena;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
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
  return 0;
}
