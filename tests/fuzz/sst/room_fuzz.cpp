// libFuzzer target for the SST room reader: any input either parses into a room that passes its
// own validation (door in the wall, furniture inside) or throws ethoarena::Error naming the file,
// with a printable message.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ethoarena/common/error.hpp"
#include "ethoarena/sst/room.hpp"
#include "message_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using ethoarena::sst::Room;
  if (size > Room::kMaxFileBytes) return 0;  // Room::load refuses larger files
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Room r = Room::parse(text, "fuzz.scene");
    r.validate("fuzz.scene");  // must not throw for a parsed room
  } catch (const ethoarena::Error& e) {
    if (!e.where() || e.where()->file != "fuzz.scene") __builtin_trap();
    ethoarena::fuzz::check_message(e.what());
  }
  return 0;
}
