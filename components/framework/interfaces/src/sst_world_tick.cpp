#include "ethoarena/sst_dds/world_tick.hpp"

namespace ethoarena::sst_dds {

std::optional<runtime::Tick> newest_world_tick(const runtime::Reader<WorldUpdate>& world) {
  std::optional<runtime::Tick> newest;
  for (const auto& s : world.read(4)) {
    if (!s.valid() || (newest && s->tick <= newest->seq)) continue;
    const double time = s->has_decision ? s->decision.time : s->after.time;
    newest = runtime::Tick{
        s->tick,
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(time)),
        {},
        s->phase == ethoarena_sst_PHASE_FINAL};
  }
  return newest;
}

}  // namespace ethoarena::sst_dds
