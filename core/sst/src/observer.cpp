#include "ethoarena/sst/observer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ethoarena::sst {
namespace {

double wrap(double a) {
  a = std::fmod(a + std::numbers::pi, 2 * std::numbers::pi);
  if (a < 0) a += 2 * std::numbers::pi;
  return a - std::numbers::pi;
}
double deg(double d) {
  return d * std::numbers::pi / 180.0;
}

}  // namespace

const char* to_string(Activity a) noexcept {
  switch (a) {
    case Activity::kPlaying:
      return "playing";
    case Activity::kDoor:
      return "door";
    case Activity::kExploring:
      return "exploring";
    case Activity::kPassive:
      return "passive";
    case Activity::kCircling:
      return "circling";
  }
  return "?";
}

Observer::Observer(Room room, std::vector<EpisodeMark> episodes, double duration,
                   ObserverSettings settings)
    : room_(std::move(room)),
      marks_(std::move(episodes)),
      duration_(duration),
      settings_(settings) {
  if (marks_.empty()) marks_.push_back({1, 0.0, "whole test", {}});
  for (std::size_t i = 0; i < marks_.size(); ++i) {
    EpisodeSummary e;
    e.episode = marks_[i].number;
    e.label = marks_[i].label;
    e.start_s = marks_[i].start;
    e.duration_s = (i + 1 < marks_.size() ? marks_[i + 1].start : duration_) - marks_[i].start;
    episodes_.push_back(std::move(e));
  }
  presence_.assign(marks_.size(), {0.0, 0.0});
}

std::size_t Observer::episode_index(double t) const {
  std::size_t idx = 0;
  for (std::size_t i = 0; i < marks_.size(); ++i) {
    if (t >= marks_[i].start - 1e-9) idx = i;
  }
  return idx;
}

bool Observer::circling_now(const Snapshot& view) {
  // Running in circles: while moving, the direction of motion has turned through a full circle
  // within the last 6 s without the dog going anywhere (all positions within 1.5 m).
  const Vec2 v = view.dog.velocity;
  if (v.norm() > settings_.moving_speed) {
    recent_.push_back({view.time, std::atan2(v.y(), v.x()), view.dog.position});
  }
  while (!recent_.empty() && recent_.front().time < view.time - 6.0)
    recent_.erase(recent_.begin());
  if (recent_.size() < 10) return false;
  double turned = 0;
  for (std::size_t i = 1; i < recent_.size(); ++i)
    turned += wrap(recent_[i].direction - recent_[i - 1].direction);
  Vec2 mean = Vec2::Zero();
  for (const auto& s : recent_)
    mean += s.position;
  mean /= static_cast<double>(recent_.size());
  double spread = 0;
  for (const auto& s : recent_)
    spread = std::max(spread, (s.position - mean).norm());
  return std::abs(turned) >= 2 * std::numbers::pi && spread < 1.5;
}

const Frame& Observer::observe(const Snapshot& view, double dt) {
  const ObserverSettings& cfg = settings_;
  const std::size_t ep = episode_index(view.time - dt / 2);
  EpisodeSummary& sum = episodes_[ep];
  const DogView& dog = view.dog;
  const double speed = dog.velocity.norm();
  Frame f;
  f.time = view.time;
  f.episode = marks_[ep].number;

  std::array<double, kHumanCount> distance{};
  std::array<bool, kHumanCount> contact_now{};
  for (int h = 0; h < kHumanCount; ++h) {
    const HumanView& hv = view.humans[h];
    distance[h] = hv.in_room ? (hv.position - dog.position).norm() : 1e9;
    if (hv.in_room) presence_[ep][h] += dt;
    const Vec2 d = hv.position - dog.position;
    const bool looking =
        std::abs(wrap(std::atan2(d.y(), d.x()) - dog.gaze)) <= deg(cfg.contact_angle_deg);
    const bool close = hv.in_room && distance[h] <= cfg.contact_distance && looking;
    if (close) {
      const double before = bout_[h];
      bout_[h] += dt;
      if (bout_[h] >= cfg.contact_min_s - 1e-9) {
        // The bout counts from its start once it has lasted long enough.
        const double add = before < cfg.contact_min_s - 1e-9 ? bout_[h] : dt;
        (h == 0 ? sum.contact_owner_s : sum.contact_stranger_s) += add;
        contact_now[h] = true;
        for (auto& g : greetings_) {
          GreetingScore& gs = episodes_[g.episode].greetings[g.index];
          if (static_cast<int>(gs.who) == h) {
            gs.contact_s += add;
            gs.contact_reached = true;
          }
        }
      }
    } else {
      bout_[h] = 0;
    }
  }
  f.contact_owner = contact_now[0];
  f.contact_stranger = contact_now[1];

  const Vec2 door = room_.door_inside();
  const bool in_door_zone = std::abs(dog.position.x() - room_.door_x) <= cfg.door_zone / 2 &&
                            dog.position.y() >= room_.depth - cfg.door_zone;
  const Vec2 to_door = room_.door_outside() - dog.position;
  const bool facing_door =
      std::abs(wrap(std::atan2(to_door.y(), to_door.x()) - dog.gaze)) <= deg(cfg.door_facing_deg);
  const double toy_distance = (view.toy.position - dog.position).norm();
  const bool holding = view.toy.holder == ToyHolder::kDog;
  const bool someone_invites = std::any_of(
      view.humans.begin(), view.humans.end(),
      [](const HumanView& h) { return h.in_room && h.activity == HumanActivity::kInvitePlay; });
  const bool toy_moves = view.toy.holder == ToyHolder::kNone && view.toy.velocity.norm() > 0.2;
  const bool near_anyone = std::min(distance[0], distance[1]) <= cfg.near_distance;

  // Circling is judged on the motion history whatever the class, so a bout is seen as soon as it
  // is one; it then takes the step from exploring and passive (the classes are exclusive).
  const bool circling = circling_now(view);
  // Running after the toy in a game (moving towards it and looking at it, both within ±30°, while
  // it rolls or someone invites play) is play too, not exploration.
  const Vec2 to_toy = view.toy.position - dog.position;
  const bool game = someone_invites || toy_moves;
  const bool looks_at_toy =
      toy_distance < 0.3 ||
      std::abs(wrap(std::atan2(to_toy.y(), to_toy.x()) - dog.gaze)) <= deg(30);
  const bool chasing_toy = game && looks_at_toy && speed > cfg.moving_speed &&
                           dog.velocity.dot(to_toy) >= std::cos(deg(30)) * speed * toy_distance;
  // At the toy in a game means at it and attending to it (a dog lying by its owner while the
  // stranger picks the toy up beside it is not playing).
  if (holding || (toy_distance <= cfg.near_toy && game && looks_at_toy) || chasing_toy) {
    f.activity = Activity::kPlaying;
  } else if (in_door_zone && speed < cfg.moving_speed && facing_door) {
    f.activity = Activity::kDoor;
  } else if (circling) {
    f.activity = Activity::kCircling;
  } else if (speed > cfg.moving_speed && !near_anyone && !in_door_zone) {
    f.activity = Activity::kExploring;
  } else {
    f.activity = Activity::kPassive;
  }
  f.circling = f.activity == Activity::kCircling;

  switch (f.activity) {
    case Activity::kPlaying: {
      sum.playing_s += dt;
      // Partner: the person inviting play, else whoever threw the toy last.
      const HumanView& o = view.human(Role::kOwner);
      const HumanView& s = view.human(Role::kStranger);
      const bool owner_plays = o.in_room && o.activity == HumanActivity::kInvitePlay;
      const bool stranger_plays = s.in_room && s.activity == HumanActivity::kInvitePlay;
      if (owner_plays && !stranger_plays)
        sum.play_with_owner_s += dt;
      else if (stranger_plays && !owner_plays)
        sum.play_with_stranger_s += dt;
      else if (view.toy.last_thrower == ToyHolder::kOwner)
        sum.play_with_owner_s += dt;
      else if (view.toy.last_thrower == ToyHolder::kStranger)
        sum.play_with_stranger_s += dt;
      break;
    }
    case Activity::kDoor:
      sum.door_s += dt;
      break;
    case Activity::kExploring:
      sum.exploring_s += dt;
      break;
    case Activity::kPassive:
      sum.passive_s += dt;
      break;
    case Activity::kCircling:
      sum.circling_s += dt;
      break;
  }
  for (int h = 0; h < kHumanCount; ++h) {
    if (distance[h] <= cfg.near_distance && !close_[h]) {
      close_[h] = true;
      ++(h == 0 ? sum.approaches_owner : sum.approaches_stranger);
    } else if (distance[h] > 1.5) {
      close_[h] = false;
    }
  }
  if (dog.tail_length < 0.5) sum.tail_low_s += dt;
  if (dog.tail_length > 0.75) sum.tail_high_s += dt;
  if (dog.tail_rate >= 0.7) sum.wagging_s += dt;
  const double tail = dog.tail_length;
  sum.tail_position_s += dt * (tail < 0.3    ? 1
                               : tail < 0.5  ? 2
                               : tail < 0.7  ? 3
                               : tail < 0.85 ? 4
                                             : 5);
  if (distance[0] <= cfg.near_distance) sum.near_owner_s += dt;
  if (distance[1] <= cfg.near_distance) sum.near_stranger_s += dt;
  if ((dog.position - door).norm() <= cfg.near_distance) sum.near_door_s += dt;
  if (toy_distance <= cfg.near_toy || holding) sum.near_toy_s += dt;

  // Entries open greeting windows; exits open separation records.
  for (int h = 0; h < kHumanCount; ++h) {
    const bool in = view.humans[h].in_room;
    if (first_look_) {
      was_in_[h] = in;  // already there when observation starts: neither entry nor exit
      continue;
    }
    if (in && !was_in_[h]) {
      GreetingScore g;
      g.who = static_cast<Role>(h);
      g.entry_s = view.time;
      sum.greetings.push_back(g);
      greetings_.push_back({ep, sum.greetings.size() - 1});
    } else if (!in && was_in_[h]) {
      SeparationScore s;
      s.who = static_cast<Role>(h);
      s.exit_s = view.time;
      sum.separations.push_back(s);
      separations_.push_back({ep, sum.separations.size() - 1});
    }
    was_in_[h] = in;
  }
  first_look_ = false;
  for (auto it = greetings_.begin(); it != greetings_.end();) {
    GreetingScore& g = episodes_[it->episode].greetings[it->index];
    const int h = static_cast<int>(g.who);
    const double since = view.time - g.entry_s;
    if (since > cfg.greeting_window_s || !view.humans[h].in_room) {
      // Close the window: score it.
      g.approach = g.latency_s < 0 ? 0 : g.latency_s <= 5 ? 3 : g.latency_s <= 12 ? 2 : 1;
      const double mean_tail = it->near_time > 0 ? it->near_tail_sum / it->near_time : 0.0;
      g.tail = mean_tail >= 2.0 ? 3.0 : mean_tail >= 0.7 ? 1.5 : 0.0;
      const double mean_distance = it->time > 0 ? it->distance_sum / it->time : 1e9;
      g.enthusiasm = g.latency_s < 0 && mean_distance > 2.5 ? 0
                     : g.contact_s < 3                      ? 1
                     : g.contact_s < 10 || g.tail < 3.0     ? 2
                                                            : 3;
      it = greetings_.erase(it);
      continue;
    }
    it->time += dt;
    it->distance_sum += std::min(distance[h], 8.0) * dt;
    // Approach: the dog comes close to the person once they are inside (away from the door), so a
    // dog that happens to wait at the door is not scored as approaching.
    const bool person_inside = (view.humans[h].position - door).norm() > 1.2;
    if (distance[h] <= cfg.near_distance && person_inside && g.latency_s < 0) g.latency_s = since;
    if (distance[h] <= 1.5) {
      it->near_tail_sum += dog.tail_rate * dt;
      it->near_time += dt;
    }
    ++it;
  }
  for (const auto& s : separations_) {
    SeparationScore& sep = episodes_[s.episode].separations[s.index];
    if (s.episode != ep) continue;  // records run to the end of their episode
    // Following: the dog is at the door (near it) for at least half of the window after the exit.
    if ((dog.position - door).norm() <= cfg.near_distance &&
        view.time - sep.exit_s <= cfg.follow_window_s) {
      if (sep.follow_latency_s < 0) sep.follow_latency_s = view.time - sep.exit_s;
      sep.near_door_window_s += dt;
      if (sep.near_door_window_s >= cfg.follow_window_s / 2 - 1e-9) sep.follows = 1;
    }
    if (f.activity == Activity::kDoor) sep.door_s += dt;
    if (f.activity == Activity::kPassive) sep.passive_s += dt;
    if (f.circling) sep.circling_s += dt;
  }
  frames_.push_back(f);
  return frames_.back();
}

std::vector<EpisodeSummary> Observer::summary() const {
  std::vector<EpisodeSummary> out = episodes_;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].present.clear();
    for (int h = 0; h < kHumanCount; ++h) {
      if (presence_[i][h] > 0.5 * out[i].duration_s)
        out[i].present.push_back(to_string(static_cast<Role>(h)));
    }
  }
  // Greeting windows still open at the end are scored as they stand.
  for (const auto& g : greetings_) {
    GreetingScore& gs = out[g.episode].greetings[g.index];
    gs.approach = gs.latency_s < 0 ? 0 : gs.latency_s <= 5 ? 3 : gs.latency_s <= 12 ? 2 : 1;
    const double mean_tail = g.near_time > 0 ? g.near_tail_sum / g.near_time : 0.0;
    gs.tail = mean_tail >= 2.0 ? 3.0 : mean_tail >= 0.7 ? 1.5 : 0.0;
    gs.enthusiasm = gs.contact_s < 3 ? 1 : gs.contact_s < 10 || gs.tail < 3.0 ? 2 : 3;
  }
  return out;
}

}  // namespace ethoarena::sst
