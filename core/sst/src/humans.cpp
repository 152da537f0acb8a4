#include "ethoarena/sst/humans.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ethoarena::sst {
namespace {

constexpr double kWalkSpeed = 1.0;

double angle_of(const Vec2& v) {
  return std::atan2(v.y(), v.x());
}

ToyHolder holder_of(Role r) {
  return r == Role::kOwner ? ToyHolder::kOwner : ToyHolder::kStranger;
}

}  // namespace

HumanActor::HumanActor(Role role, const Room& room, std::uint64_t seed)
    : role_(role), room_(room), rng_(derive_seed(seed, 10 + static_cast<int>(role))) {}

Vec2 HumanActor::target_position(const Target& t, const Snapshot& view) const {
  switch (t.kind) {
    case Target::Kind::kPlace:
      return t.place;
    case Target::Kind::kPerson:
      return view.human(t.person).position;
    case Target::Kind::kDog:
      return view.dog.position;
    case Target::Kind::kToy:
      return view.toy.position;
  }
  return t.place;
}

void HumanActor::start(const Action& action, World& world) {
  action_ = action;
  active_ = true;
  path_.clear();
  wait_ = hold_ = 0.0;
  fetching_ = thrown_ = false;
  const Snapshot view = world.snapshot();
  const HumanView& me = view.human(role_);
  switch (action.kind) {
    case ActionKind::kEnter:
      if (!me.in_room)
        path_ = {room_.door_outside(), room_.door_inside(), room_.door_inside() + Vec2(0, -1.4)};
      break;
    case ActionKind::kLeave:
      world.human_drop_toy(role_);
      if (me.in_room)
        path_ = {room_.door_inside(), room_.door_outside(), room_.outside_rest(role_)};
      break;
    case ActionKind::kAppear:
      world.place_human(role_, action.target->place, -std::numbers::pi / 2);
      break;
    case ActionKind::kSit:
      path_ = {action.target->place + Vec2(0, 0.45)};
      break;
    default:
      break;
  }
}

bool HumanActor::follow_path(const Snapshot& view, HumanCommand& cmd, double stop_at) {
  const HumanView& me = view.human(role_);
  while (!path_.empty()) {
    const Vec2 d = path_.front() - me.position;
    const double tolerance = path_.size() > 1 ? 0.25 : stop_at;
    if (d.norm() <= tolerance) {
      path_.erase(path_.begin());
      continue;
    }
    const double speed = path_.size() > 1 ? kWalkSpeed : std::min(kWalkSpeed, 1.5 * d.norm());
    cmd.velocity = speed * d.normalized();
    cmd.heading = angle_of(d);
    return false;
  }
  return true;
}

void HumanActor::play_with_toy(const Snapshot& view, double dt, World& world, HumanCommand& cmd) {
  const HumanView& me = view.human(role_);
  const Vec2 to_dog = view.dog.position - me.position;
  cmd.heading = angle_of(to_dog);
  if (view.toy.holder == holder_of(role_)) {
    fetching_ = false;
    hold_ += dt;
    if (hold_ >= 1.0) {
      // Throw to a random spot in the middle of the room (away from walls, chairs and the door),
      // with the speed that makes the toy roll about that far.
      const Vec2 spot{rng_.uniform(1.8, room_.width - 1.8), rng_.uniform(1.6, room_.depth - 1.4)};
      const Vec2 d = spot - me.position;
      const double speed = std::max(0.5, d.norm() * -std::log(1.0 - 0.7) * 1.1);
      world.human_throw_toy(role_, angle_of(d), speed);
      hold_ = 0.0;
      wait_ = 0.0;
      thrown_ = true;
    }
    return;
  }
  hold_ = 0.0;
  if (view.toy.holder != ToyHolder::kNone) {
    wait_ = 0.0;  // the dog has it: wait for it to be brought
    return;
  }
  const double toy_distance = (view.toy.position - me.position).norm();
  const bool toy_still = view.toy.velocity.norm() < 0.2;
  if (toy_still && toy_distance < 1.0) {
    if (me.sitting || toy_distance <= 0.75) {
      world.human_pick_toy(role_);
    } else {
      cmd.velocity = kWalkSpeed * (view.toy.position - me.position).normalized();
      cmd.heading = angle_of(cmd.velocity);
    }
    return;
  }
  wait_ += dt;
  if (!me.sitting && toy_still && (fetching_ || wait_ > 6.0)) {
    fetching_ = true;  // the dog does not bring it: go and get it
    const Vec2 d = view.toy.position - me.position;
    cmd.velocity = kWalkSpeed * d.normalized();
    cmd.heading = angle_of(d);
  }
}

void HumanActor::update(const Snapshot& view, double dt, World& world) {
  HumanCommand cmd;
  const HumanView& me = view.human(role_);
  cmd.heading = me.heading;
  cmd.sit = me.sitting;
  if (!active_) {
    world.apply_human(role_, cmd);
    return;
  }
  const Vec2 to_dog = view.dog.position - me.position;
  switch (action_.kind) {
    case ActionKind::kEnter:
    case ActionKind::kLeave:
      cmd.sit = false;
      if (follow_path(view, cmd) && me.in_room) cmd.heading = angle_of(to_dog);
      break;
    case ActionKind::kAppear:
      cmd.heading = angle_of(to_dog);
      break;
    case ActionKind::kWalkTo: {
      cmd.sit = false;
      const Vec2 goal = target_position(*action_.target, view);
      const bool to_body = action_.target->kind == Target::Kind::kPerson ||
                           action_.target->kind == Target::Kind::kDog;
      path_ = {goal};
      if (follow_path(view, cmd, to_body ? 0.8 : 0.1)) cmd.heading = angle_of(to_dog);
      break;
    }
    case ActionKind::kSit:
      if (!me.sitting) {
        if (follow_path(view, cmd, 0.15)) cmd.sit = true;
      } else {
        cmd.heading = angle_of(to_dog);
      }
      break;
    case ActionKind::kInvitePlay:
      cmd.sit = false;
      cmd.activity = HumanActivity::kInvitePlay;
      play_with_toy(view, dt, world, cmd);
      break;
    case ActionKind::kThrowToy:
      cmd.sit = false;
      if (!thrown_) {
        if (view.toy.holder == holder_of(role_)) {
          const Vec2 goal =
              action_.target ? target_position(*action_.target, view) : room_.centre();
          const Vec2 d = goal - me.position;
          world.human_throw_toy(role_, angle_of(d), std::max(0.5, d.norm() * 1.3));
          thrown_ = true;
        } else if (view.toy.holder == ToyHolder::kNone) {
          const Vec2 d = view.toy.position - me.position;
          if (!world.human_pick_toy(role_)) {
            cmd.velocity = kWalkSpeed * d.normalized();
            cmd.heading = angle_of(d);
          }
        }
      } else {
        cmd.heading = angle_of(to_dog);
      }
      break;
    case ActionKind::kPet:
      cmd.activity = HumanActivity::kPetting;
      cmd.heading = angle_of(to_dog);
      break;
    case ActionKind::kPassive:
      cmd.activity = HumanActivity::kPassive;
      break;
  }
  if (!me.in_room && action_.kind != ActionKind::kEnter && action_.kind != ActionKind::kLeave) {
    cmd = HumanCommand{};  // outside the room nothing else happens
    cmd.heading = me.heading;
  }
  world.apply_human(role_, cmd);
}

ScenarioPlayer::ScenarioPlayer(const Scenario& scenario, const Room& room, std::uint64_t seed)
    : scenario_(&scenario) {
  actors_.emplace_back(Role::kOwner, room, seed);
  actors_.emplace_back(Role::kStranger, room, seed);
}

void ScenarioPlayer::update(const Snapshot& view, double dt, World& world) {
  const auto& actions = scenario_->actions();
  while (next_ < actions.size() && actions[next_].time <= view.time + 1e-9) {
    actors_[static_cast<int>(actions[next_].who)].start(actions[next_], world);
    ++next_;
  }
  const Snapshot now = world.snapshot();  // after teleports of `appear`
  for (auto& a : actors_)
    a.update(now, dt, world);
}

}  // namespace ethoarena::sst
