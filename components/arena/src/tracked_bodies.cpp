#include "ethoarena/arena/tracked_bodies.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "ethoarena/common/error.hpp"

namespace ethoarena::arena {

std::vector<TrackedDevice> parse_tracked(const std::string& list,
                                         const std::array<std::string, 4>& ids) {
  std::vector<TrackedDevice> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, end - start);
    start = end + 1;
    const auto first = item.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    const std::string id = item.substr(first, item.find_last_not_of(' ') - first + 1);
    const auto it = std::find(ids.begin(), ids.end(), id);
    if (it == ids.end()) {
      throw Error(ErrorCategory::kValidation,
                  fmt::format("tracked: '{}' is not a body of the arena (known: {})", id,
                              fmt::join(ids, ", ")));
    }
    const auto body = static_cast<sst::Body>(it - ids.begin());
    if (std::any_of(out.begin(), out.end(), [&](const TrackedDevice& d) { return d.id == id; }))
      throw Error(ErrorCategory::kValidation, fmt::format("tracked: '{}' is listed twice", id));
    out.push_back({id, body});
  }
  return out;
}

TrackedBodies::TrackedBodies(std::vector<TrackedDevice> devices, TrackerConfig config)
    : devices_(std::move(devices)), entries_(devices_.size(), Entry{BodyTracker(config), 0.0}) {}

void TrackedBodies::attach(sst::World& world) const {
  for (const TrackedDevice& d : devices_)
    world.set_tracked(d.body, true);
}

bool TrackedBodies::observe(std::string_view id, double capture_s, const sst::Vec2& position,
                            double heading, double arrival_s) {
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    if (devices_[i].id == id)
      return entries_[i].tracker.observe(capture_s, position, heading, arrival_s);
  }
  return false;
}

std::vector<std::string> TrackedBodies::update(double now_s) {
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    Entry& e = entries_[i];
    const std::string& id = devices_[i].id;
    const TrackState before = e.tracker.state();
    const auto changed = e.tracker.update(now_s);
    if (!changed) continue;
    const auto est = e.tracker.estimate();
    const sst::Vec2 p = est ? est->position : sst::Vec2::Zero();
    switch (*changed) {
      case TrackState::kFresh:
        if (before == TrackState::kStale) {
          lines.push_back(fmt::format("{}: observed again at ({:.2f}, {:.2f}) after {:.1f} s", id,
                                      p.x(), p.y(),
                                      now_s - e.stale_since + e.tracker.config().timeout_s));
        } else {
          lines.push_back(fmt::format(
              "{}: first observed pose at ({:.2f}, {:.2f}): its body follows the observations", id,
              p.x(), p.y()));
        }
        break;
      case TrackState::kStale:
        e.stale_since = now_s;
        lines.push_back(fmt::format(
            "{}: no observed pose for {:.1f} s: holding its body at its last pose ({:.2f}, {:.2f})",
            id, e.tracker.config().timeout_s, p.x(), p.y()));
        break;
      case TrackState::kWaiting:
        break;
    }
  }
  return lines;
}

void TrackedBodies::apply(sst::World& world) const {
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    if (const auto est = entries_[i].tracker.estimate())
      world.move_tracked(devices_[i].body, est->position, est->heading, est->velocity);
  }
}

bool TrackedBodies::all_observed() const {
  return std::all_of(entries_.begin(), entries_.end(),
                     [](const Entry& e) { return e.tracker.estimate().has_value(); });
}

std::vector<std::string> TrackedBodies::unobserved() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    if (!entries_[i].tracker.estimate()) out.push_back(devices_[i].id);
  }
  return out;
}

std::vector<TrackedBodies::Status> TrackedBodies::status(double now_s) const {
  std::vector<Status> out;
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    const BodyTracker& t = entries_[i].tracker;
    out.push_back({devices_[i].id, t.state(), t.age(now_s), t.estimate(), t.counters()});
  }
  return out;
}

}  // namespace ethoarena::arena
