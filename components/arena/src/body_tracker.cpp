#include "ethoarena/arena/body_tracker.hpp"

#include <cmath>

namespace ethoarena::arena {

const char* to_string(TrackState s) noexcept {
  switch (s) {
    case TrackState::kWaiting:
      return "waiting";
    case TrackState::kFresh:
      return "fresh";
    case TrackState::kStale:
      return "stale";
  }
  return "?";
}

bool BodyTracker::observe(double capture_s, const sst::Vec2& position, double heading,
                          double arrival_s) {
  if (!std::isfinite(capture_s) || !position.allFinite() || !std::isfinite(heading) ||
      !std::isfinite(arrival_s)) {
    ++counters_.rejected;
    return false;
  }
  if (!window_.empty()) {
    const double newest = window_.back().capture;
    if (capture_s <= newest) {
      if (newest - capture_s <= config_.restart_s) {
        ++counters_.out_of_order;
        return false;
      }
      // A restarted positioning system numbers its clock from scratch: start over.
      window_.clear();
      ++counters_.restarts;
    }
  }
  window_.push_back({.capture = capture_s, .position = position, .heading = heading});
  while (capture_s - window_.front().capture > config_.window_s)
    window_.pop_front();
  last_arrival_ = arrival_s;
  ++counters_.received;
  refit();
  return true;
}

void BodyTracker::refit() {
  const double newest = window_.back().capture;
  const auto n = static_cast<double>(window_.size());
  double tm = 0;
  sst::Vec2 pm = sst::Vec2::Zero();
  double s = 0;
  double c = 0;
  for (const Sample& x : window_) {
    tm += x.capture - newest;
    pm += x.position;
    s += std::sin(x.heading);
    c += std::cos(x.heading);
  }
  tm /= n;
  pm /= n;
  fit_.heading = std::atan2(s, c);
  const double span = newest - window_.front().capture;
  if (window_.size() < 3 || span < config_.min_span_s) {
    fit_.position = window_.back().position;
    fit_.velocity = sst::Vec2::Zero();
    return;
  }
  double stt = 0;
  sst::Vec2 stp = sst::Vec2::Zero();
  for (const Sample& x : window_) {
    const double dt = x.capture - newest - tm;
    stt += dt * dt;
    stp += dt * (x.position - pm);
  }
  fit_.velocity = stp / stt;
  fit_.position = pm - tm * fit_.velocity;  // the line at the newest sample (t = 0)
}

std::optional<TrackState> BodyTracker::update(double now_s) {
  TrackState next = TrackState::kWaiting;
  if (last_arrival_) {
    next = now_s - *last_arrival_ > config_.timeout_s ? TrackState::kStale : TrackState::kFresh;
  }
  if (next == state_) return std::nullopt;
  if (state_ == TrackState::kFresh && next == TrackState::kStale) ++counters_.stale_events;
  state_ = next;
  return next;
}

std::optional<TrackEstimate> BodyTracker::estimate() const {
  if (window_.empty()) return std::nullopt;
  TrackEstimate e = fit_;
  if (state_ == TrackState::kStale) e.velocity = sst::Vec2::Zero();
  return e;
}

std::optional<double> BodyTracker::age(double now_s) const {
  if (!last_arrival_) return std::nullopt;
  return now_s - *last_arrival_;
}

}  // namespace ethoarena::arena
