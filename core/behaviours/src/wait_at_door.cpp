#include <fmt/format.h>

#include <cmath>

#include "ethoarena/behaviours/tasks.hpp"

namespace ethoarena::behaviours {

namespace {
constexpr double kEnteredWindow = 30;  // the dog model's "just entered" fade [s]
constexpr double kSettle = 3.0;        // the dog has this long after the exit to reach the door
constexpr double kGreetWithin = 10.0;  // contact within this after the entry [s]
constexpr double kAfterEntry = 12.0;   // the episode ends this long after the entry [s]
}  // namespace

friq::Box WaitAtDoor::observation_space() const {
  return friq::Box::of({0.0, 0.0, 0.0}, {1.0, 1.0, kFarDistance});
}

EpisodeScript WaitAtDoor::draw(sst::Random& rng) {
  const sst::Room& r = room();
  EpisodeScript s;
  ScriptText text("duration 60\nepisode 1 0 wait at the door\n");
  const auto clear = [&](const sst::Vec2& p) { return clear_of_chairs(p, r, 0.6); };
  sst::Vec2 owner;
  do {
    owner = random_place(rng, r, 1.0);
  } while (!clear(owner) || (owner - r.door_inside()).norm() < 1.5);
  text.add(0.0, fmt::format("owner appear {}", place_text(owner)));
  leave_at_ = rng.uniform(1.0, 3.0);
  enter_at_ = leave_at_ + rng.uniform(8.0, 12.0);
  text.add(leave_at_, "owner leave");
  text.add(enter_at_, "owner enter");
  if (rng.uniform() < 0.5) {
    text.add(enter_at_ + 3.0, "owner sit owner_chair");
  } else {
    sst::Vec2 next;
    do {
      next = random_place(rng, r, 1.0);
    } while (!clear(next));
    text.add(enter_at_ + 3.0, fmt::format("owner walk_to {}", place_text(next)));
  }
  for (int k = 0; k < 100; ++k) {
    s.dog_start = random_place(rng, r, 0.6);
    if (clear(s.dog_start) && (s.dog_start - owner).norm() >= 1.0) break;
  }
  s.toy_start = {0.4, 0.4};  // out of the way
  wander_seed_ = static_cast<std::uint64_t>(rng.uniform() * 0x1.0p53);
  s.scenario = text.str();
  return s;
}

void WaitAtDoor::start_episode(const sst::Snapshot& view) {
  gaze_ = view.dog.gaze;
  was_in_ = view.human(sst::Role::kOwner).in_room;
  entered_at_ = -1e9;
  absent_s_ = absent_door_s_ = 0.0;
  greeted_ = false;
  wander_rng_ = sst::Random(wander_seed_);
  wander_ = random_place(wander_rng_, room(), 0.8);
  wander_age_ = 0.0;
  observer_.emplace(room(), std::vector<sst::EpisodeMark>{{1, 0.0, "wait", {}}}, 1e6);
}

friq::Observation WaitAtDoor::observe(const sst::Snapshot& view) {
  const sst::HumanView& owner = view.human(sst::Role::kOwner);
  // The dog model's symptoms: in the room, "just entered" fading over 30 s, distance to the door.
  if (owner.in_room && !was_in_) entered_at_ = view.time;
  was_in_ = owner.in_room;
  const double entered =
      owner.in_room ? std::max(0.0, 1.0 - (view.time - entered_at_) / kEnteredWindow) : 0.0;
  const double door = std::min(kFarDistance, (room().door_inside() - view.dog.position).norm());
  return {owner.in_room ? 1.0 : 0.0, entered, door};
}

sst::DogCommand WaitAtDoor::command(double level, const sst::Snapshot& view) {
  const sst::Vec2 dog = view.dog.position;
  const sst::HumanView& owner = view.human(sst::Role::kOwner);
  std::vector<Proposal> proposals{
      {{arrive(dog, room().door_inside(), 0.1, 0.8), level, 0}, room().door_outside()}};
  // The rest of the dog (1 - level): greeting the owner once they are back, otherwise exploring
  // (wandering to random places, a new one every 3 s), as the dog model's other components would.
  wander_age_ += kControlPeriod;
  if (wander_age_ > 3.0 || (wander_ - dog).norm() < 0.4) {
    wander_ = random_place(wander_rng_, room(), 0.8);
    wander_age_ = 0.0;
  }
  if (owner.in_room && entered_at_ > -1e8) {
    proposals.push_back(
        {{arrive(dog, owner.position, kContactDistance, 0.6), 1.0 - level, 0}, owner.position});
  } else {
    proposals.push_back({{0.6 * arrive(dog, wander_, 0.0, 0.5), 1.0 - level, 0}, wander_});
  }
  const sst::DogCommand cmd = fuse(view, proposals, gaze_);
  return cmd;
}

Judgement WaitAtDoor::judge(const sst::Snapshot& /*before*/, const sst::Snapshot& after,
                            double /*level*/) {
  // The reward is the observer's coding of what it sees, never the task's own geometry.
  const sst::Frame& frame = observer_->observe(after, kControlPeriod);
  const double t = time();
  const bool owner_in = after.human(sst::Role::kOwner).in_room;
  const bool door = frame.activity == sst::Activity::kDoor;
  double reward = 0.0;
  if (!owner_in && t >= leave_at_) {
    reward = door ? 1.0 : -0.1;
    if (t >= leave_at_ + kSettle) {
      absent_s_ += kControlPeriod;
      if (door) absent_door_s_ += kControlPeriod;
    }
  } else if (owner_in) {
    // Greeting means leaving the door: contact counts when the observer does not code "door".
    const bool greeting = frame.contact_owner && !door;
    reward = greeting ? 1.0 : (door ? -0.5 : -0.1);
    if (t > enter_at_ && t <= enter_at_ + kGreetWithin && greeting) greeted_ = true;
  }
  success_ = absent_s_ > 0 && absent_door_s_ >= 0.5 * absent_s_ && greeted_;
  return {reward, t >= enter_at_ + kAfterEntry};
}

}  // namespace ethoarena::behaviours
