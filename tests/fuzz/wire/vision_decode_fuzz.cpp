// Any datagram on the vision port: decoding never crashes, and what decodes re-encodes to the same
// value.
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "ethoarena/wire/packet.hpp"
#include "ethoarena/wire/vision_intake.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ethoarena::wire;
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  const Decoded<VisionFrame> decoded = decode_vision(bytes);
  if (decoded.ok()) {
    const Decoded<VisionFrame> again = decode_vision(encode(*decoded.value));
    if (!again.ok() || !(*again.value == *decoded.value)) std::abort();
  }
  // The adapter's cycle on the same bytes: counts add up whatever arrives.
  VisionIntake intake(TagMap({{1, "owner"}, {10, "dog"}}));
  std::vector<std::vector<std::byte>> queue(2, std::vector<std::byte>(bytes.begin(), bytes.end()));
  (void)intake.process(queue, 0);
  const IntakeStats& s = intake.stats();
  if (s.received != 2 ||
      s.published + s.dropped + s.out_of_order + s.seq_jumps + s.stale + s.malformed != 2)
    std::abort();
  return 0;
}
