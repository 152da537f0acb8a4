// Any byte stream on the robot's serial line, split at arbitrary points: the framer never crashes
// or loses bytes, and every frame it yields goes through both robot decoders.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "ethoarena/wire/packet.hpp"
#include "ethoarena/wire/serial_framer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ethoarena::wire;
  if (size == 0) return 0;
  // The first byte picks the read() chunk size, so resynchronisation across chunk borders is
  // exercised.
  const std::size_t chunk = 1 + data[0] % 64;
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data) + 1, size - 1);
  FrameDecoder decoder;
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    decoder.feed(bytes.subspan(at, std::min(chunk, bytes.size() - at)));
    while (auto payload = decoder.next()) {
      if (const auto command = decode_robot_command(*payload); command.ok()) {
        const auto again = decode_robot_command(encode(*command.value));
        if (!again.ok() || !(*again.value == *command.value)) std::abort();
      }
      if (const auto status = decode_robot_status(*payload); status.ok()) {
        const auto again = decode_robot_status(encode(*status.value));
        if (!again.ok() || !(*again.value == *status.value)) std::abort();
      }
      // Re-framing a good payload must give it back.
      FrameDecoder echo;
      echo.feed(encode_frame(*payload));
      const auto back = echo.next();
      if (!back || *back != *payload) std::abort();
    }
  }
  if (decoder.buffered() > bytes.size()) std::abort();
  return 0;
}
