#pragma once
/// @file
/// Per-peer alive/stale/dead judgement. The rule (docs/runtime.md, "Heartbeat and liveness"):
/// a peer is **dead** when it said goodbye (its last heartbeat was its last word: `finalized`) and
/// its writer is gone, or when nothing came from it for `dead_periods` of the period it announced;
/// it is **stale** after `stale_periods` of silence, or as soon as DDS reports its writer lost
/// (liveliness lease expired, no writers) or a missed deadline, until its next sample. DDS events
/// alone never make a peer dead: over DDS a paused process (SIGSTOP, debugger, overloaded host)
/// looks exactly like a killed one, and a pause shorter than `dead_periods` must be survived. Pure
/// logic and thread-safe; HeartbeatMonitor feeds it from DDS.

#include <dds/dds.h>

#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ethoarena::runtime {

enum class Liveness : std::uint8_t { kAlive, kStale, kDead };
[[nodiscard]] std::string_view to_string(Liveness liveness) noexcept;

class LivenessTracker {
 public:
  using Clock = std::chrono::steady_clock;

  struct Thresholds {
    double stale_periods = 2.5;  ///< no sample for this many periods → stale
    double dead_periods = 5.0;   ///< … this many → dead
    std::chrono::milliseconds min_stale{500};
  };

  LivenessTracker() = default;
  explicit LivenessTracker(Thresholds thresholds) : thresholds_(thresholds) {}

  /// A sample from `peer`, written by publication `writer`, announcing its period; `last_word`: the
  /// peer's last word (it is shutting down), dead as soon as its writer is gone.
  void on_sample(const std::string& peer, dds_instance_handle_t writer,
                 std::chrono::nanoseconds period, Clock::time_point now, bool last_word = false);
  /// The writer lost liveliness (killed, paused, lease expired) or was deleted: stale (dead after
  /// a final sample) until its next sample.
  void on_writer_not_alive(dds_instance_handle_t writer);
  /// A deadline was missed on the peer's instance: at least stale until the next sample.
  void on_deadline_missed(const std::string& peer);
  /// The peer's instance became not alive (disposed / no writers): as on_writer_not_alive.
  void on_instance_not_alive(const std::string& peer);

  [[nodiscard]] Liveness liveness(const std::string& peer, Clock::time_point now) const;
  [[nodiscard]] std::vector<std::string> peers() const;
  /// Seconds since the last sample (NaN if never seen).
  [[nodiscard]] double age_s(const std::string& peer, Clock::time_point now) const;

 private:
  struct Peer {
    dds_instance_handle_t writer = 0;
    std::chrono::nanoseconds period{std::chrono::seconds(1)};
    Clock::time_point last_sample{};
    bool writer_gone = false;
    bool deadline_missed = false;
    bool last_word = false;
  };
  Thresholds thresholds_{};
  mutable std::mutex mutex_;
  std::map<std::string, Peer> peers_;
};

}  // namespace ethoarena::runtime
