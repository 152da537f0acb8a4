#include <fmt/format.h>

#include <cmath>

#include "ethoarena/behaviours/tasks.hpp"

namespace ethoarena::behaviours {

namespace {
constexpr double kContactZone = 0.9;  // the observer's contact distance
constexpr double kContactDeg = 40;    // … and angle
}  // namespace

std::vector<double> component_levels() {
  return {0.0, 0.5, 1.0};
}

friq::Box ApproachOwner::observation_space() const {
  return friq::Box::of({0.0, 0.0, 0.0}, {1.0, kFarDistance, kFarDistance});
}

EpisodeScript ApproachOwner::draw(sst::Random& rng) {
  const sst::Room& r = room();
  EpisodeScript s;
  ScriptText text("duration 60\nepisode 1 0 approach the owner\n");
  owner_sits_ = rng.uniform() < 0.5;
  sst::Vec2 owner = r.owner_chair;
  if (owner_sits_) {
    text.add(0.0, "owner appear owner_chair");
    text.add(0.0, "owner sit owner_chair");
  } else {
    // Standing somewhere, clear of both chairs, and later walking elsewhere.
    do {
      owner = random_place(rng, r, 0.8);
    } while (chair_distance(owner, r.owner_chair, r) < 1.0 ||
             chair_distance(owner, r.stranger_chair, r) < 1.0);
    text.add(0.0, fmt::format("owner appear {}", place_text(owner)));
  }
  sst::Vec2 stranger;
  do {
    stranger = random_place(rng, r, 0.8);
  } while ((stranger - owner).norm() < 1.5);
  text.add(0.0, fmt::format("stranger appear {}", place_text(stranger)));
  for (int k = 0; k < 100; ++k) {
    s.dog_start = random_place(rng, r, 0.6);
    if ((s.dog_start - owner).norm() >= 2.0 && (s.dog_start - stranger).norm() >= 1.0 &&
        chair_distance(s.dog_start, r.owner_chair, r) >= 0.5 &&
        chair_distance(s.dog_start, r.stranger_chair, r) >= 0.5)
      break;
  }
  s.toy_start = {0.4, r.depth - 0.4};  // out of the way
  // The stranger crosses the dog's way to the owner (through the middle of it, from 1.5-2.5 m on
  // one side to as far on the other), then walks off to a place away from it; half of them cross
  // once more later.
  const sst::Vec2 mid = 0.5 * (s.dog_start + owner);
  const sst::Vec2 way = (owner - s.dog_start).normalized();
  const sst::Vec2 across(-way.y(), way.x());
  const auto inside = [&](sst::Vec2 p) {
    p.x() = std::clamp(p.x(), 0.6, r.width - 0.6);
    p.y() = std::clamp(p.y(), 0.6, r.depth - 0.6);
    return p;
  };
  const auto off_the_way = [&](sst::Random& g) {
    sst::Vec2 p;
    for (int k = 0; k < 100; ++k) {
      p = random_place(g, r, 0.8);
      const double along =
          std::clamp((p - s.dog_start).dot(way), 0.0, (owner - s.dog_start).norm());
      if ((p - (s.dog_start + along * way)).norm() >= 1.5 && (p - owner).norm() >= 1.5) break;
    }
    return p;
  };
  double t = rng.uniform(0.0, 2.0);
  double side = rng.uniform() < 0.5 ? 1.0 : -1.0;
  const int crossings = rng.uniform() < 0.5 ? 1 : 2;
  for (int c = 0; c < crossings; ++c) {
    text.add(t, fmt::format("stranger walk_to {}",
                            place_text(inside(mid + side * rng.uniform(1.5, 2.5) * across))));
    t += rng.uniform(2.5, 4.0);
    text.add(t, fmt::format("stranger walk_to {}",
                            place_text(inside(mid - side * rng.uniform(1.5, 2.5) * across))));
    t += rng.uniform(3.0, 4.0);
    text.add(t, fmt::format("stranger walk_to {}", place_text(off_the_way(rng))));
    t += rng.uniform(3.0, 6.0);
  }
  if (!owner_sits_ && rng.uniform() < 0.5) {
    sst::Vec2 next;
    do {
      next = random_place(rng, r, 0.8);
    } while (chair_distance(next, r.owner_chair, r) < 1.0 ||
             chair_distance(next, r.stranger_chair, r) < 1.0);
    text.add(rng.uniform(3.0, 10.0), fmt::format("owner walk_to {}", place_text(next)));
  }
  wish_from_ = rng.uniform() < 0.4 ? 0.0 : rng.uniform(3.0, 8.0);
  s.scenario = text.str();
  return s;
}

void ApproachOwner::start_episode(const sst::Snapshot& view) {
  gaze_ = view.dog.gaze;
  contact_s_ = 0.0;
  hit_stranger_ = false;
  last_velocity_ = sst::Vec2::Zero();
  unwanted_m_ = 0.0;
}

friq::Observation ApproachOwner::observe(const sst::Snapshot& view) {
  const auto distance = [&](sst::Role role) {
    const sst::HumanView& h = view.human(role);
    return h.in_room ? std::min(kFarDistance, (h.position - view.dog.position).norm())
                     : kFarDistance;
  };
  return {time() >= wish_from_ - 1e-9 ? 1.0 : 0.0, distance(sst::Role::kOwner),
          distance(sst::Role::kStranger)};
}

sst::DogCommand ApproachOwner::command(double level, const sst::Snapshot& view) {
  const sst::HumanView& owner = view.human(sst::Role::kOwner);
  std::vector<Proposal> proposals;
  if (owner.in_room) {
    proposals.push_back(
        {{arrive(view.dog.position, owner.position, kContactDistance, 0.6), level, 0},
         owner.position});
  }
  const sst::DogCommand cmd = fuse(view, proposals, gaze_);
  last_velocity_ = cmd.velocity;
  return cmd;
}

Judgement ApproachOwner::judge(const sst::Snapshot& before, const sst::Snapshot& after,
                               double level) {
  const sst::Room& r = room();
  const sst::Vec2 dog = after.dog.position;
  const sst::HumanView& owner = after.human(sst::Role::kOwner);
  const sst::HumanView& stranger = after.human(sst::Role::kStranger);
  // Running into the stranger or a chair nobody sits on: touching it while the dog's own command
  // takes it there (being walked into or pushed is not the dog's collision).
  const auto runs_into = [&](const sst::Vec2& towards) {
    const sst::Vec2 d = towards - dog;
    return d.norm() > 1e-9 && last_velocity_.dot(d.normalized()) > 0.2;
  };
  bool hit = stranger.in_room &&
             (stranger.position - dog).norm() < r.dog_radius + r.human_radius + 0.05 &&
             runs_into(stranger.position);
  const double touch = r.dog_radius + 0.02;
  hit = hit || (chair_distance(dog, r.stranger_chair, r) < touch && runs_into(r.stranger_chair));
  hit = hit ||
        (!owner_sits_ && chair_distance(dog, r.owner_chair, r) < touch && runs_into(r.owner_chair));
  if (hit) {
    collision_ = true;
    hit_stranger_ =
        stranger.in_room && (stranger.position - dog).norm() < r.dog_radius + r.human_radius + 0.05;
    success_ = false;
    return {-100.0, true};
  }
  const bool wanted = time() >= wish_from_ - 1e-9;
  const bool contact = owner.in_room && (owner.position - dog).norm() <= kContactZone &&
                       facing(after, owner.position, kContactDeg);
  if (contact) contact_s_ += kControlPeriod;
  // Unwanted, the dog keeps still: moving costs, and more than 0.3 m of it fails the episode.
  if (!wanted) unwanted_m_ += last_velocity_.norm() * kControlPeriod;
  success_ = wanted && contact && contact_s_ >= 3.0 && unwanted_m_ <= 0.3;
  if (!wanted) return {-1.0 * level, false};
  // Progress towards contact distance counts (5 per metre), being in contact 1 per step.
  const auto gap = [&](const sst::Snapshot& v) {
    const sst::HumanView& o = v.human(sst::Role::kOwner);
    return o.in_room ? std::max(0.0, (o.position - v.dog.position).norm() - kContactDistance) : 0.0;
  };
  // Rushing at a stranger who is close costs (3 per m/s towards them within 1.2 m).
  double rush = 0.0;
  if (stranger.in_room && (stranger.position - dog).norm() < 1.2) {
    rush = std::max(0.0, last_velocity_.dot((stranger.position - dog).normalized()));
  }
  return {5.0 * (gap(before) - gap(after)) + (contact ? 1.0 : -0.1) - 3.0 * rush, false};
}

}  // namespace ethoarena::behaviours
