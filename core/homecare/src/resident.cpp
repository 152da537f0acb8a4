#include "ethoarena/homecare/resident.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ethoarena::homecare {
namespace {
constexpr double kResidentRadius = 0.2;
constexpr double kFallDefaultMax = 4 * 3600.0;  ///< nobody came: gets up alone after this
constexpr double kWanderDefault = 8 * 60.0;
constexpr double kInactiveDefault = 45 * 60.0;
constexpr double kRecover = 20 * 60.0;
constexpr double kGiveUpReaching = 15 * 60.0;  ///< a wander that never reached an active zone
constexpr long kEventId = 500;
constexpr long kIncidentId = 900;
}  // namespace

Resident::Resident(const Apartment& apartment, const Routine& routine,
                   std::vector<IncidentSpec> incidents, std::uint64_t seed)
    : apt_(apartment),
      routine_(routine),
      plan_(apartment, kResidentRadius, true),
      rng_(derive_seed(seed, 11)) {
  std::stable_sort(incidents.begin(), incidents.end(),
                   [](const IncidentSpec& a, const IncidentSpec& b) { return a.time < b.time; });
  for (auto& s : incidents)
    records_.push_back({std::move(s)});
  // Start where the last activity of the day is (asleep in bed, in the standard scene).
  const auto& last = routine_.activities.back();
  const Task start =
      last.posture == Posture::kWalkAround
          ? at_place(apt_.resident_places().front()->name, Posture::kStand, "start", -2)
          : at_place(last.place, last.posture, "start", -2);
  pos_ = start.goal;
  z_ = heights_.stand;
  plan_day(0);
}

Resident::Task Resident::at_place(const std::string& place, Posture p, std::string label,
                                  long id) const {
  Task t;
  t.goal = apt_.place(place).at;
  t.posture = p;
  t.label = std::move(label);
  t.id = id;
  for (const auto& f : apt_.furniture)
    if (f.footprint.contains(t.goal)) t.surface = std::max(t.surface, f.height);
  if (p == Posture::kSit && t.surface == 0) t.surface = 0.45;  // a chair
  return t;
}

void Resident::plan_day(int day) {
  planned_day_ = day;
  day_.clear();
  events_.clear();
  speed_ = rng_.uniform(0.5, 0.7);
  const double base = day * kDay;
  const auto& acts = routine_.activities;
  double prev = -1e18;
  for (std::size_t i = 0; i < acts.size(); ++i) {
    double s = base + acts[i].start + rng_.uniform(-acts[i].jitter, acts[i].jitter);
    s = std::max(s, prev + 60);
    day_.push_back({s, 0, acts[i].place, acts[i].posture, day * 1000L + static_cast<long>(i)});
    prev = s;
  }
  for (std::size_t i = 0; i + 1 < day_.size(); ++i)
    day_[i].end = day_[i + 1].start;
  day_.back().end = 1e18;
  for (std::size_t k = 0; k < routine_.events.size(); ++k) {
    const auto& e = routine_.events[k];
    const bool happens = rng_.chance(e.probability);
    const double len = e.from <= e.to ? e.to - e.from : e.to + kDay - e.from;
    const double s = base + e.from + rng_.uniform(0, std::max(0.0, len - e.duration));
    if (!happens) continue;
    events_.push_back(
        {s, s + e.duration, e.place, e.posture, day * 1000L + kEventId + static_cast<long>(k)});
  }
}

long Resident::desired_id(double t) const {
  if (active_ >= 0) return kIncidentId + active_;
  if (recover_until_ > t) return -3;
  for (const auto& e : events_)
    if (t >= e.start && t < e.end) return e.id;
  const Planned* cur = nullptr;
  for (const auto& a : day_)
    if (t >= a.start) cur = &a;
  if (cur) return cur->id;
  return (planned_day_ - 1) * 1000L + static_cast<long>(routine_.activities.size() - 1);
}

Resident::Task Resident::desired(double t) {
  if (active_ >= 0) {
    auto& r = records_[static_cast<std::size_t>(active_)];
    Task task;
    task.id = kIncidentId + active_;
    task.label = to_string(r.spec.kind);
    task.goal = incident_spot_;
    task.posture = r.spec.kind == IncidentKind::kFall ? Posture::kLie : Posture::kStand;
    return task;
  }
  if (recover_until_ > t) return at_place("sofa", Posture::kSit, "recover", -3);
  for (const auto& e : events_)
    if (t >= e.start && t < e.end) return at_place(e.place, e.posture, "event " + e.place, e.id);
  const Planned* cur = nullptr;
  for (const auto& a : day_)
    if (t >= a.start) cur = &a;
  long id;
  std::string place;
  Posture posture;
  if (cur) {
    id = cur->id;
    place = cur->place;
    posture = cur->posture;
  } else {
    // Before today's first activity: yesterday's last one goes on (same identity, no new walk).
    const auto& last = routine_.activities.back();
    id = (planned_day_ - 1) * 1000L + static_cast<long>(routine_.activities.size() - 1);
    place = last.place;
    posture = last.posture;
  }
  if (posture == Posture::kWalkAround) {
    Task task;
    task.id = id;
    task.posture = Posture::kWalkAround;
    task.label = "walk";
    task.goal = walk_goal_;
    return task;
  }
  return at_place(place, posture, place + " " + to_string(posture), id);
}

void Resident::start_walk(const Vec2& goal) {
  path_ = plan_.path(pos_, goal);
  if (path_.empty()) path_ = {pos_, goal};
  waypoint_ = 1;
}

Vec2 Resident::random_place() {
  const auto places = apt_.resident_places();
  return places[static_cast<std::size_t>(rng_.uniform() * static_cast<double>(places.size())) %
                places.size()]
      ->at;
}

Vec2 Resident::unusual_spot() {
  for (int tries = 0; tries < 2000; ++tries) {
    const Vec2 p{rng_.uniform(0, apt_.width), rng_.uniform(0, apt_.depth)};
    if (!plan_.free(p) || apt_.room_at(p) < 0) continue;
    if (apt_.distance_to_nearest_place(p) < 1.5) continue;
    bool in_zone = false;
    for (const auto& z : apt_.zones)
      if (z.area.distance(p) < 0.5) in_zone = true;
    if (in_zone) continue;
    return p;
  }
  return pos_;
}

void Resident::help(double t) {
  if (active_ < 0) return;
  auto& r = records_[static_cast<std::size_t>(active_)];
  r.end = t;
  r.helped = true;
  if (r.spec.kind == IncidentKind::kFall) recover_until_ = t + kRecover;
  active_ = -1;
}
void Resident::add_incident(IncidentSpec spec) {
  spec.time = std::max(spec.time, time_);
  // Into the part of the script not begun yet, in time order (stable: after equal times).
  const auto first = records_.begin() + static_cast<std::ptrdiff_t>(next_incident_);
  const auto at =
      std::upper_bound(first, records_.end(), spec.time,
                       [](double t, const IncidentRecord& r) { return t < r.spec.time; });
  records_.insert(at, IncidentRecord{std::move(spec)});
}

void Resident::step(double t, double dt) {
  time_ = t;
  const int day = static_cast<int>(std::floor(t / kDay));
  if (day != planned_day_) plan_day(day);

  // Incidents: begin, progress, end.
  if (active_ < 0 && next_incident_ < records_.size() && records_[next_incident_].spec.time <= t) {
    active_ = static_cast<int>(next_incident_++);
    auto& r = records_[static_cast<std::size_t>(active_)];
    incident_phase_start_ = t;
    recover_until_ = -1;
    switch (r.spec.kind) {
      case IncidentKind::kFall:
        pos_ = plan_.nearest_free(pos_);  // off the bed or sofa if they were on it
        incident_spot_ = pos_;
        path_.clear();
        r.start = t;
        r.at = pos_;
        r.room = apt_.room_name(pos_);
        break;
      case IncidentKind::kWander: {
        const ForbiddenZone* zone = nullptr;
        for (const auto& z : apt_.zones)
          if (r.spec.target.empty() || z.name == r.spec.target) {
            zone = &z;
            break;
          }
        incident_spot_ = zone ? zone->area.centre() : pos_;
        r.zone = zone ? zone->name : "";
        break;
      }
      case IncidentKind::kInactive:
        incident_spot_ = unusual_spot();
        break;
    }
  }
  if (active_ >= 0) {
    auto& r = records_[static_cast<std::size_t>(active_)];
    const bool arrived = waypoint_ >= path_.size();
    // Wander and inactivity: begin when the condition holds, last `stay`, or give up unreached.
    const auto stay_phase = [&](bool condition, double stay) {
      if (r.start < 0 && condition) {
        r.start = t;
        r.at = pos_;
        r.room = apt_.room_name(pos_);
      }
      if (r.start >= 0 && t - r.start >= stay) r.end = t;
      if (r.start < 0 && t - incident_phase_start_ > kGiveUpReaching) r.end = t;
    };
    const double stay = r.spec.duration;
    switch (r.spec.kind) {
      case IncidentKind::kFall:
        if (t - r.start >= kFallDefaultMax) r.end = t;
        break;
      case IncidentKind::kWander:
        stay_phase(apt_.forbidden_at(pos_, t) != nullptr, stay > 0 ? stay : kWanderDefault);
        break;
      case IncidentKind::kInactive:
        stay_phase(arrived && task_.id == kIncidentId + active_,
                   stay > 0 ? stay : kInactiveDefault);
        break;
    }
    if (r.end >= 0) active_ = -1;
  }

  if (desired_id(t) != task_.id) {
    const Task want = desired(t);
    if (want.posture == task_.posture && want.posture != Posture::kWalkAround &&
        (want.goal - task_.goal).norm() < 1e-9 && waypoint_ >= path_.size()) {
      task_ = want;  // the same place and posture again (e.g. over midnight): stay
    } else {
      task_ = want;
      if (task_.posture == Posture::kWalkAround) {
        walk_goal_ = random_place();
        task_.goal = walk_goal_;
      }
      if (active_ >= 0 &&
          records_[static_cast<std::size_t>(active_)].spec.kind == IncidentKind::kFall) {
        path_.clear();
        waypoint_ = 0;
      } else {
        start_walk(task_.goal);
      }
    }
  }
  move(dt);
  state_.tag = {pos_.x(), pos_.y(), z_};
  state_.walking = waypoint_ < path_.size();
  state_.posture = task_.posture;
  state_.incident = active_;
  state_.doing = task_.label;
}

void Resident::move(double dt) {
  const bool fallen =
      active_ >= 0 && records_[static_cast<std::size_t>(active_)].spec.kind == IncidentKind::kFall;
  const double tod = time_of_day(time_);
  double z_target;
  double z_rate = 1.0;
  if (fallen) {
    z_target = heights_.lie;
    z_rate = 2.5;
  } else if (bend_until_ > time_) {
    z_target = heights_.bend;
  } else if (waypoint_ < path_.size()) {
    // Walking: stand first, then go.
    z_target = heights_.stand;
    if (z_ > heights_.stand - 0.2) {
      double step = speed_ * dt;
      while (step > 0 && waypoint_ < path_.size()) {
        const Vec2 d = path_[waypoint_] - pos_;
        const double n = d.norm();
        if (n <= step) {
          pos_ = path_[waypoint_++];
          step -= n;
        } else {
          pos_ += d / n * step;
          step = 0;
        }
      }
      // Now and then, in the day, the resident bends down to pick something up (normal).
      if (time_ >= next_bend_check_) {
        next_bend_check_ = time_ + 30;
        if (!apt_.night.contains(tod) && rng_.chance(0.08))
          bend_until_ = time_ + rng_.uniform(3, 8);
      }
    }
    fidget_ = Vec2::Zero();
  } else {
    switch (task_.posture) {
      case Posture::kSit:
        z_target = task_.surface + heights_.sit;
        break;
      case Posture::kLie:
        z_target = task_.surface + heights_.lie;
        break;
      case Posture::kWalkAround:
        z_target = heights_.stand;
        if (wander_pause_until_ < 0) {
          wander_pause_until_ = time_ + rng_.uniform(10, 60);
        } else if (time_ >= wander_pause_until_) {
          wander_pause_until_ = -1;
          walk_goal_ = random_place();
          task_.goal = walk_goal_;
          start_walk(walk_goal_);
        }
        break;
      default:
        z_target = heights_.stand;
        break;
    }
    // Small movements while staying (shifting, reaching); a bounded random walk of a few cm.
    const double sigma = task_.posture == Posture::kLie ? 0.003 : 0.01;
    fidget_ += Vec2(rng_.normal(0, sigma), rng_.normal(0, sigma)) * std::sqrt(dt);
    if (fidget_.norm() > 0.05) fidget_ *= 0.05 / fidget_.norm();
  }
  if (fallen) fidget_ = Vec2::Zero();
  const double dz = z_target - z_;
  z_ += std::clamp(dz, -z_rate * dt, z_rate * dt);
  if (!fallen && waypoint_ >= path_.size()) {
    // Stay at the goal, fidgeting around it.
    pos_ = task_.goal + fidget_;
  }
}

}  // namespace ethoarena::homecare
