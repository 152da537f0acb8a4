#include "ethoarena/arena/arena_sim.hpp"

namespace ethoarena::arena {

ArenaSim::ArenaSim(std::uint64_t seed, double dt, double duration, const sst::Room& room)
    : dt_(dt),
      duration_(duration),
      world_(sst::WorldSettings{.room = room}, seed),
      actors_{sst::HumanActor(sst::Role::kOwner, world_.settings().room, seed),
              sst::HumanActor(sst::Role::kStranger, world_.settings().room, seed)} {}

void ArenaSim::announce(const sst::Action& action, std::uint32_t index) {
  if (fired_any_ && index < fired_up_to_) return;
  pending_.emplace(index, action);
}

bool ArenaSim::finished() const noexcept {
  return world_.time() >= duration_ - 1e-9;
}

sst::Snapshot ArenaSim::begin_step() {
  // As ScenarioPlayer::update: fire in scenario order while the next action is due, then let both
  // humans act on the view after any teleports.
  const sst::Snapshot before = world_.snapshot();
  while (!pending_.empty() && pending_.begin()->second.time <= before.time + 1e-9) {
    const auto it = pending_.begin();
    actors_[static_cast<int>(it->second.who)].start(it->second, world_);
    fired_up_to_ = it->first + 1;
    fired_any_ = true;
    pending_.erase(it);
  }
  const sst::Snapshot now = world_.snapshot();
  for (auto& actor : actors_)
    actor.update(now, dt_, world_);
  return world_.snapshot();
}

sst::Snapshot ArenaSim::end_step(const sst::DogCommand& command) {
  world_.apply_dog(command);
  world_.step(dt_);
  ++steps_;
  return world_.snapshot();
}

sst::ActionKind ArenaSim::current(sst::Role role) const noexcept {
  return actors_[static_cast<int>(role)].current();
}

}  // namespace ethoarena::arena
