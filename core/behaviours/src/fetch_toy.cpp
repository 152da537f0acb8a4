#include <fmt/format.h>

#include <cmath>

#include "ethoarena/behaviours/tasks.hpp"

namespace ethoarena::behaviours {

namespace {
constexpr double kPickDistance = 0.6;   // the dog model picks the toy up within this
constexpr double kDropDistance = 0.95;  // … and drops it this close to the partner
constexpr double kDelivered = 1.0;      // the toy counts as brought within this of the partner
}  // namespace

friq::Box FetchToy::observation_space() const {
  return friq::Box::of({0.0, 0.0, 0.0}, {1.0, kFarDistance, kFarDistance});
}

EpisodeScript FetchToy::draw(sst::Random& rng) {
  const sst::Room& r = room();
  EpisodeScript s;
  ScriptText text("duration 60\nepisode 1 0 fetch the toy\n");
  const auto clear = [&](const sst::Vec2& p) { return clear_of_chairs(p, r, 0.6); };
  sst::Vec2 owner;
  do {
    owner = random_place(rng, r, 1.0);
  } while (!clear(owner));
  text.add(0.0, fmt::format("owner appear {}", place_text(owner)));
  // The partner keeps walking about.
  for (double t = rng.uniform(1.0, 3.0); t < 30.0; t += rng.uniform(3.0, 6.0)) {
    sst::Vec2 next;
    do {
      next = random_place(rng, r, 1.0);
    } while (!clear(next));
    text.add(t, fmt::format("owner walk_to {}", place_text(next)));
  }
  do {
    s.toy_start = random_place(rng, r, 0.5);
  } while (!clear(s.toy_start) || (s.toy_start - owner).norm() < 1.5);
  for (int k = 0; k < 100; ++k) {
    s.dog_start = random_place(rng, r, 0.6);
    if (clear(s.dog_start) && (s.dog_start - s.toy_start).norm() >= 1.5 &&
        (s.dog_start - owner).norm() >= 1.0)
      break;
  }
  s.scenario = text.str();
  return s;
}

void FetchToy::start_episode(const sst::Snapshot& view) {
  gaze_ = view.dog.gaze;
  picked_ = false;
}

friq::Observation FetchToy::observe(const sst::Snapshot& view) {
  const bool holding = view.toy.holder == sst::ToyHolder::kDog;
  const sst::HumanView& owner = view.human(sst::Role::kOwner);
  const double toy =
      holding ? 0.0 : std::min(kFarDistance, (view.toy.position - view.dog.position).norm());
  const double partner = owner.in_room
                             ? std::min(kFarDistance, (owner.position - view.dog.position).norm())
                             : kFarDistance;
  return {holding ? 1.0 : 0.0, toy, partner};
}

sst::DogCommand FetchToy::command(double level, const sst::Snapshot& view) {
  const sst::Vec2 dog = view.dog.position;
  const sst::HumanView& owner = view.human(sst::Role::kOwner);
  const bool holding = view.toy.holder == sst::ToyHolder::kDog;
  const bool toy_free = view.toy.holder == sst::ToyHolder::kNone;
  std::vector<Proposal> proposals;
  if (toy_free && !holding) {
    proposals.push_back({{arrive(dog, view.toy.position, 0.0, 0.3), level, 0}, view.toy.position});
  }
  if (owner.in_room) {
    const double stop = holding ? kContactDistance + 0.1 : kContactDistance;
    proposals.push_back({{arrive(dog, owner.position, stop, 0.6), 1.0 - level, 0}, owner.position});
  }
  sst::DogCommand cmd = fuse(view, proposals, gaze_);
  if (!holding && toy_free && level > 0.35 && (view.toy.position - dog).norm() < kPickDistance) {
    cmd.toy = sst::ToyAction::kPick;
  } else if (holding && owner.in_room && (owner.position - dog).norm() < kDropDistance) {
    cmd.toy = sst::ToyAction::kDrop;
  }
  return cmd;
}

Judgement FetchToy::judge(const sst::Snapshot& before, const sst::Snapshot& after,
                          double /*level*/) {
  const bool held = before.toy.holder == sst::ToyHolder::kDog;
  const bool holds = after.toy.holder == sst::ToyHolder::kDog;
  const sst::HumanView& owner = after.human(sst::Role::kOwner);
  double reward = -0.05;
  if (holds && !held && !picked_) {
    picked_ = true;
    reward += 1.0;
  }
  if (held && !holds && owner.in_room &&
      (after.toy.position - owner.position).norm() <= kDelivered) {
    success_ = true;
    return {reward + 10.0, true};
  }
  return {reward, false};
}

}  // namespace ethoarena::behaviours
