// libFuzzer target for the home-care scene file: any input either parses into a scene that keeps
// the documented invariants or throws ethoarena::Error with file:line and a printable message.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "../sst/message_check.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ethoarena::homecare;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Scene s = parse_scene(text, "fuzz.home");
    const Apartment& a = s.apartment;
    if (a.rooms.empty() || a.beacons.size() < 3 || s.routine.activities.empty()) __builtin_trap();
    if (!(a.width >= 1 && a.width <= 100 && a.depth >= 1 && a.depth <= 100)) __builtin_trap();
    for (const auto& b : a.beacons)
      if (!(b.at.x() >= 0 && b.at.x() <= a.width && b.at.y() >= 0 && b.at.y() <= a.depth))
        __builtin_trap();
    for (const auto& act : s.routine.activities)
      if (!act.place.empty() && !a.find_place(act.place)) __builtin_trap();
    double last = -1;
    for (const auto& act : s.routine.activities) {
      if (!(act.start > last)) __builtin_trap();
      last = act.start;
    }
    if (!a.find_place(a.caregiver_place) || !a.find_place(a.dock_place)) __builtin_trap();
  } catch (const ethoarena::Error& e) {
    if (!e.where() || e.where()->line <= 0) __builtin_trap();
    ethoarena::fuzz::check_message(e.what());
  }
  return 0;
}
