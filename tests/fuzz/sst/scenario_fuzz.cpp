// libFuzzer target for the SST scenario reader: any input either parses into a scenario that
// keeps the documented limits or throws ethoarena::Error whose message is printable.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ethoarena/common/error.hpp"
#include "ethoarena/sst/scenario.hpp"
#include "message_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using ethoarena::sst::Scenario;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Scenario s = Scenario::parse(text, "fuzz.scenario");
    if (!(s.duration() > 0 && s.duration() <= ethoarena::sst::ScenarioOptions::kDefaultMaxDuration))
      __builtin_trap();
    if (s.episodes().empty()) __builtin_trap();
    double last = 0;
    for (const auto& a : s.actions()) {
      if (a.time < last || a.time > s.duration() || a.where.line <= 0) __builtin_trap();
      last = a.time;
    }
    for (std::size_t i = 0; i < s.episodes().size(); ++i) {
      const auto& e = s.episodes()[i];
      if (!(e.start < s.episode_end(i))) __builtin_trap();
      if (s.episode_at(e.start) != e.number) __builtin_trap();
    }
  } catch (const ethoarena::Error& e) {
    if (!e.where() || e.where()->line <= 0) __builtin_trap();  // every error with file:line
    ethoarena::fuzz::check_message(e.what());
  }
  return 0;
}
