// libFuzzer target for the population profile file (a distribution or a CSV of profiles) and the
// observed-figures CSVs of `sst fit` (one dog; many dogs, --observed-population): any input either
// parses into values in range or throws ethoarena::Error with a line and a printable message.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ethoarena/common/error.hpp"
#include "ethoarena/sst/fit.hpp"
#include "ethoarena/sst/population.hpp"
#include "ethoarena/sst/population_fit.hpp"
#include "message_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ethoarena::sst;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const ProfileSource s = ProfileSource::parse(text, "fuzz.dist");
    for (std::size_t i = 0; i < 3; ++i) {
      const Profile p = s.profile_of(i, i);
      p.validate();  // a parsed source yields factors in [0, 1]
    }
  } catch (const ethoarena::Error& e) {
    if (!e.where() || e.where()->line <= 0) __builtin_trap();
    ethoarena::fuzz::check_message(e.what());
  }
  try {
    const ObservedDog o = ObservedDog::parse(text, "fuzz.csv");
    if (o.cells() == 0) __builtin_trap();  // "nothing observed" is an error
    for (const auto& [ep, figs] : o.seconds) {
      for (const auto& [k, v] : figs) {
        if (!(v >= 0)) __builtin_trap();
      }
    }
  } catch (const ethoarena::Error& e) {
    if (!e.where() || e.where()->line <= 0) __builtin_trap();
    ethoarena::fuzz::check_message(e.what());
  }
  try {
    const ObservedPopulation pop = ObservedPopulation::parse(text, "fuzz-dogs.csv");
    if (pop.dogs.empty()) __builtin_trap();  // "no dogs" is an error
    for (const auto& dog : pop.dogs) {
      for (const auto& [ep, figs] : dog.seconds) {
        if (ep <= 0) __builtin_trap();
        for (const auto& [k, v] : figs) {
          if (!(v >= 0)) __builtin_trap();
        }
      }
    }
  } catch (const ethoarena::Error& e) {
    if (!e.where() || e.where()->line <= 0) __builtin_trap();
    ethoarena::fuzz::check_message(e.what());
  }
  return 0;
}
