#pragma once
/// @file
/// The runtime's own DDS types (idl/runtime/runtime.idl) and their topic contracts.

#include <string_view>

#include "ethoarena/runtime/topic.hpp"
#include "runtime.h"  // idlc output of idl/runtime/runtime.idl

namespace ethoarena::runtime {

using Heartbeat = ethoarena_runtime_Heartbeat;
using ClockTick = ethoarena_runtime_ClockTick;
using ClockAck = ethoarena_runtime_ClockAck;

/// The runtime's topic contracts.
namespace topics {
/// Every component's health, keyed by qualified name.
inline constexpr TopicSpec<Heartbeat> heartbeat{"ethoarena/heartbeat", preset(TopicKind::kHeartbeat)};
/// Lock-step clock: reliable transient-local, so a participant that joins late sees the last tick.
inline constexpr TopicSpec<ClockTick> clock_tick{"ethoarena/clock/tick", preset(TopicKind::kParameter)};
inline constexpr TopicSpec<ClockAck> clock_ack{"ethoarena/clock/ack", preset(TopicKind::kParameter)};
}  // namespace topics


/// Copies `text` into a bounded IDL string field (char[N]), truncating and always terminating.
template <std::size_t N>
void copy_bounded(char (&field)[N], std::string_view text) noexcept {
  const std::size_t n = text.size() < N - 1 ? text.size() : N - 1;
  for (std::size_t i = 0; i < n; ++i)
    field[i] = text[i];
  field[n] = '\0';
}

/// A bounded IDL string field (char[N]) as a string_view: up to its terminator or its end.
template <std::size_t N>
[[nodiscard]] std::string_view bounded_view(const char (&field)[N]) noexcept {
  std::size_t n = 0;
  while (n < N && field[n] != '\0')
    ++n;
  return {field, n};
}

}  // namespace ethoarena::runtime

ETHOARENA_TOPIC_TYPE(ethoarena_runtime_Heartbeat);
ETHOARENA_TOPIC_TYPE(ethoarena_runtime_ClockTick);
ETHOARENA_TOPIC_TYPE(ethoarena_runtime_ClockAck);
