#pragma once
/// @file
/// Lossless conversions between core/sst's values and the IDL samples: doubles travel bit-exact, so
/// a distributed lock-step run computes on exactly the numbers the in-process run does.

#include <cstdint>

#include "ethoarena/sst/scenario.hpp"
#include "ethoarena/sst/world.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::sst_dds {

[[nodiscard]] View to_idl(const sst::Snapshot& snapshot);
[[nodiscard]] sst::Snapshot from_idl(const View& view);

/// `tick` and `step` tag the command with the update it answers.
[[nodiscard]] DogCommand to_idl(const sst::DogCommand& command, std::string_view dog_id,
                                std::uint64_t tick, std::uint64_t step);
[[nodiscard]] sst::DogCommand from_idl(const DogCommand& command);

/// `index` orders actions due at the same time (their position in the scenario).
[[nodiscard]] HumanAction to_idl(const sst::Action& action, std::uint32_t index);
[[nodiscard]] sst::Action from_idl(const HumanAction& action);

}  // namespace ethoarena::sst_dds
