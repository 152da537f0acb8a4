#include "ethoarena/runtime/liveness.hpp"

#include <cmath>
#include <limits>

namespace ethoarena::runtime {

std::string_view to_string(Liveness liveness) noexcept {
  switch (liveness) {
    case Liveness::kAlive:
      return "alive";
    case Liveness::kStale:
      return "stale";
    case Liveness::kDead:
      return "dead";
  }
  return "?";
}

void LivenessTracker::on_sample(const std::string& peer, dds_instance_handle_t writer,
                                std::chrono::nanoseconds period, Clock::time_point now,
                                bool last_word) {
  const std::lock_guard lock(mutex_);
  Peer& p = peers_[peer];
  p.writer = writer;
  if (period.count() > 0) p.period = period;
  p.last_sample = now;
  p.writer_gone = false;
  p.deadline_missed = false;
  p.last_word = last_word;
}

void LivenessTracker::on_writer_not_alive(dds_instance_handle_t writer) {
  const std::lock_guard lock(mutex_);
  for (auto& [name, p] : peers_) {
    if (p.writer == writer) p.writer_gone = true;
  }
}

void LivenessTracker::on_deadline_missed(const std::string& peer) {
  const std::lock_guard lock(mutex_);
  if (const auto it = peers_.find(peer); it != peers_.end()) it->second.deadline_missed = true;
}

void LivenessTracker::on_instance_not_alive(const std::string& peer) {
  const std::lock_guard lock(mutex_);
  if (const auto it = peers_.find(peer); it != peers_.end()) it->second.writer_gone = true;
}

Liveness LivenessTracker::liveness(const std::string& peer, Clock::time_point now) const {
  const std::lock_guard lock(mutex_);
  const auto it = peers_.find(peer);
  if (it == peers_.end()) return Liveness::kDead;
  const Peer& p = it->second;
  if (p.writer_gone && p.last_word) return Liveness::kDead;  // said goodbye, then left
  const auto age = now - p.last_sample;
  const auto period = std::chrono::duration<double>(p.period);
  const auto dead = std::chrono::duration_cast<Clock::duration>(period * thresholds_.dead_periods);
  auto stale = std::chrono::duration_cast<Clock::duration>(period * thresholds_.stale_periods);
  if (stale < thresholds_.min_stale) stale = thresholds_.min_stale;
  if (age > std::max(dead, stale)) return Liveness::kDead;
  if (age > stale || p.deadline_missed || p.writer_gone) return Liveness::kStale;
  return Liveness::kAlive;
}

std::vector<std::string> LivenessTracker::peers() const {
  const std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [name, p] : peers_)
    out.push_back(name);
  return out;
}

double LivenessTracker::age_s(const std::string& peer, Clock::time_point now) const {
  const std::lock_guard lock(mutex_);
  const auto it = peers_.find(peer);
  if (it == peers_.end()) return std::numeric_limits<double>::quiet_NaN();
  return std::chrono::duration<double>(now - it->second.last_sample).count();
}

}  // namespace ethoarena::runtime
