#pragma once
/// @file
/// The heartbeat topic ("ethoarena/heartbeat", keyed by component name): HeartbeatPublisher is what
/// every Component runs; HeartbeatMonitor is what `ethoarena component list`, the launcher and
/// tests use to see which peers are alive, stale or dead.

#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/runtime/lifecycle.hpp"
#include "ethoarena/runtime/liveness.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::runtime {

class HeartbeatPublisher {
 public:
  HeartbeatPublisher(const Participant& participant, std::string name, std::string ns,
                     std::chrono::nanoseconds period);

  /// Publishes now (also call it on every state change). Thread-safe: a component's heartbeat
  /// thread and its main thread (state changes) may both publish.
  void publish(LifecycleState state, double rate_hz, double measured_rate_hz,
               const std::string& last_error);
  /// Waits until readers acknowledged the last heartbeat (used for the final state at shutdown).
  bool flush(std::chrono::nanoseconds timeout) const { return writer_.wait_for_acks(timeout); }
  [[nodiscard]] std::chrono::nanoseconds period() const noexcept { return period_; }

 private:
  Topic<Heartbeat> topic_;
  Writer<Heartbeat> writer_;
  std::string name_;
  std::string ns_;
  std::chrono::nanoseconds period_;
  std::mutex mutex_;  ///< one publication at a time, seq in order
  std::uint64_t seq_ = 0;
};

/// What is known about one peer component.
struct PeerStatus {
  std::string name;
  std::string ns;
  LifecycleState state = LifecycleState::kUnconfigured;
  double rate_hz = 0;
  double measured_rate_hz = 0;
  std::string last_error;
  std::string host;
  std::uint32_t pid = 0;
  std::uint64_t seq = 0;
  double period_s = 0;  ///< the heartbeat period it announces
  double age_s = 0;     ///< seconds since its last heartbeat arrived
  Liveness liveness = Liveness::kDead;
};

class HeartbeatMonitor {
 public:
  explicit HeartbeatMonitor(const Participant& participant,
                            LivenessTracker::Thresholds thresholds = {});

  /// Takes pending heartbeats. Called by snapshot() and wait_until(); call it yourself when
  /// polling.
  void poll();
  [[nodiscard]] std::vector<PeerStatus> snapshot();
  [[nodiscard]] std::optional<PeerStatus> peer(const std::string& name);
  /// Waits (on the reader, with a deadline) until `predicate(snapshot)` holds; false on timeout.
  bool wait_until(const std::function<bool(const std::vector<PeerStatus>&)>& predicate,
                  std::chrono::nanoseconds timeout);

 private:
  Topic<Heartbeat> topic_;
  std::shared_ptr<LivenessTracker> tracker_;
  Reader<Heartbeat> reader_;
  std::map<std::string, PeerStatus> peers_;
};

}  // namespace ethoarena::runtime
