#include "ethoarena/runtime/heartbeat.hpp"

#include <unistd.h>

#include <chrono>

namespace ethoarena::runtime {
namespace {
std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "?";
  return buf;
}
}  // namespace

HeartbeatPublisher::HeartbeatPublisher(const Participant& participant, std::string name,
                                       std::string ns, std::chrono::nanoseconds period)
    : topic_(participant, topics::heartbeat),
      writer_(topic_),
      name_(std::move(name)),
      ns_(std::move(ns)),
      period_(period) {}

void HeartbeatPublisher::publish(LifecycleState state, double rate_hz, double measured_rate_hz,
                                 const std::string& last_error) {
  static const std::string host = host_name();
  const std::lock_guard lock(mutex_);
  Heartbeat hb{};
  copy_bounded(hb.name, name_);
  copy_bounded(hb.ns, ns_);
  hb.state = static_cast<std::uint8_t>(state);
  hb.rate_hz = rate_hz;
  hb.measured_rate_hz = measured_rate_hz;
  hb.period_s = std::chrono::duration<double>(period_).count();
  copy_bounded(hb.last_error, last_error);
  hb.seq = ++seq_;
  hb.stamp_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::system_clock::now().time_since_epoch())
                    .count();
  hb.pid = static_cast<std::uint32_t>(::getpid());
  copy_bounded(hb.host, host);
  writer_.write(hb);
}

HeartbeatMonitor::HeartbeatMonitor(const Participant& participant,
                                   LivenessTracker::Thresholds thresholds)
    : topic_(participant, topics::heartbeat),
      tracker_(std::make_shared<LivenessTracker>(thresholds)),
      reader_(topic_, ReaderListeners{
                          .on_liveliness_changed =
                              [tracker = tracker_](const dds_liveliness_changed_status_t& s) {
                                // A decrease of alive writers names the writer that went away.
                                if (s.alive_count_change < 0 || s.not_alive_count_change > 0) {
                                  tracker->on_writer_not_alive(s.last_publication_handle);
                                }
                              },
                      }) {}

void HeartbeatMonitor::poll() {
  const auto now = LivenessTracker::Clock::now();
  for (;;) {
    auto samples = reader_.take(64);
    if (samples.empty()) break;
    for (const auto& s : samples) {
      const std::string name = s->name;
      if (!s.valid()) {
        tracker_->on_instance_not_alive(name);
        continue;
      }
      PeerStatus& p = peers_[name];
      p.name = name;
      p.ns = s->ns;
      p.state = static_cast<LifecycleState>(s->state);
      p.rate_hz = s->rate_hz;
      p.measured_rate_hz = s->measured_rate_hz;
      p.last_error = s->last_error;
      p.host = s->host;
      p.pid = s->pid;
      p.seq = s->seq;
      p.period_s = s->period_s;
      tracker_->on_sample(name, s.info().publication_handle,
                          std::chrono::duration_cast<std::chrono::nanoseconds>(
                              std::chrono::duration<double>(s->period_s)),
                          now, p.state == LifecycleState::kFinalized);
    }
  }
  for (auto& [name, p] : peers_) {
    p.liveness = tracker_->liveness(name, now);
    p.age_s = tracker_->age_s(name, now);
  }
}

std::vector<PeerStatus> HeartbeatMonitor::snapshot() {
  poll();
  std::vector<PeerStatus> out;
  for (const auto& [name, p] : peers_)
    out.push_back(p);
  return out;
}

std::optional<PeerStatus> HeartbeatMonitor::peer(const std::string& name) {
  poll();
  const auto it = peers_.find(name);
  if (it == peers_.end()) return std::nullopt;
  return it->second;
}

bool HeartbeatMonitor::wait_until(
    const std::function<bool(const std::vector<PeerStatus>&)>& predicate,
    std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (predicate(snapshot())) return true;
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) return false;
    // Liveness also changes without new samples (age): re-check at least every 100 ms.
    (void)reader_.wait_for_data(
        std::min<std::chrono::nanoseconds>(left, std::chrono::milliseconds(100)));
  }
}

}  // namespace ethoarena::runtime
