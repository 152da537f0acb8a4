#pragma once
/// @file
/// The SST's lock-step clients (dog brain, scripted devices, observer) take their ticks from the
/// world update: the arena writes one per tick, before the tick, and it names the tick (`tick`;
/// the final update is the last tick). So the master's tick topic has no reader in an SST run and
/// the arena sends each client one datagram per tick instead of two (docs/runtime.md, "One
/// lock-step tick on the wire"). Acks, registration and liveness are the runtime's as before.

#include <chrono>
#include <optional>

#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::sst_dds {

/// The newest tick the world updates in `world` name (read, not taken), as a runtime Tick: seq =
/// the update's tick, sim_time = the time of its view, last = the final update.
[[nodiscard]] std::optional<runtime::Tick> newest_world_tick(
    const runtime::Reader<WorldUpdate>& world);

/// Lock-step: `ctx` executes one tick per world update of `world` (which must outlive the run).
/// Nothing changes in real time.
inline void tick_on_world_updates(runtime::ComponentContext& ctx,
                                  const runtime::Reader<WorldUpdate>& world) {
  ctx.lockstep_ticks_from(world.handle(), [&world] { return newest_world_tick(world); });
}

}  // namespace ethoarena::sst_dds
