// Any datagram on the home-care UDP links: the ultrasonic adapter's port (frames from the beacons)
// and the Pioneer link (commands to the robot, statuses back). Decoding never crashes, what decodes
// re-encodes to the same value, the adapter's intake counts every datagram exactly once and what it
// hands on is a frame the trilaterator takes without trouble.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "ethoarena/homecare/trilateration.hpp"
#include "ethoarena/homecare/ultrasonic_intake.hpp"
#include "ethoarena/wire/packet.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ethoarena;
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  const auto frame = wire::decode_ultrasonic(bytes);
  if (frame.ok()) {
    const auto again = wire::decode_ultrasonic(wire::encode(*frame.value));
    if (!again.ok() || !(*again.value == *frame.value)) std::abort();
  }
  const auto command = wire::decode_pioneer_command(bytes);
  if (command.ok()) {
    const auto again = wire::decode_pioneer_command(wire::encode(*command.value));
    if (!again.ok() || !(*again.value == *command.value)) std::abort();
  }
  const auto status = wire::decode_pioneer_status(bytes);
  if (status.ok()) {
    const auto again = wire::decode_pioneer_status(wire::encode(*status.value));
    if (!again.ok() || !(*again.value == *status.value)) std::abort();
  }
  homecare::UltrasonicIntake intake(1);
  std::size_t good = 0;
  homecare::Trilaterator trilaterator(
      {{0, 0, 2.5}, {4, 0, 2.5}, {0, 4, 2.5}, {4, 4, 2.5}});  // readings of beacon ≥ 4: rejected
  for (int i = 0; i < 2; ++i) {
    if (const auto f = intake.accept(bytes)) {
      ++good;
      (void)trilaterator.update(homecare::to_range_frame(*f, 0.1 * (i + 1)));
    }
  }
  const auto& s = intake.stats();
  if (s.received != 2 || s.accepted != good ||
      s.accepted + s.malformed + s.out_of_order + s.unknown_tag + s.refused_source != 2)
    std::abort();
  return 0;
}
