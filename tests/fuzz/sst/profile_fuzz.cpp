// libFuzzer target for the SST dog-profile reader: any input either parses into a profile whose
// factors lie in [0, 1] or throws ethoarena::Error (file:line) whose message is printable.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ethoarena/common/error.hpp"
#include "ethoarena/sst/profile.hpp"
#include "message_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using ethoarena::sst::Profile;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Profile p = Profile::parse(text, "fuzz.profile");
    p.validate();  // throws if a factor left [0, 1]: must not happen for a parsed profile
    ethoarena::fuzz::check_message(p.name);
    ethoarena::fuzz::check_message(p.description);
  } catch (const ethoarena::Error& e) {
    if (!e.where() || e.where()->line <= 0) __builtin_trap();
    ethoarena::fuzz::check_message(e.what());
  }
  return 0;
}
