#pragma once
/// @file
/// QoS presets per kind of topic (docs/runtime.md, "QoS presets").
/// Readers and writers of one topic use the same preset, so they always match; `QosSpec` is a plain
/// value so a preset can be adjusted (`auto q = preset(TopicKind::kState); q.depth = 10;`).

#include <dds/dds.h>

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace ethoarena::runtime {

enum class TopicKind {
  kState,  ///< latest state of a device, keyed per device: reliable, keep-last 1, transient-local,
           ///< liveliness 2 s
  kSensorStream,  ///< high-rate sensor stream: best-effort, keep-last 1, volatile
  kCommand,       ///< commands to a device: reliable, keep-last 1, volatile, lifespan 300 ms
  kFrame,  ///< rendered frames (and other large, replaceable data): reliable, keep-last 1, volatile
  kParameter,  ///< parameters, world description: reliable, keep-last 1, transient-local
  kHeartbeat,  ///< component health, keyed per component: reliable, keep-last 1, transient-local,
               ///< liveliness 1 s
};

[[nodiscard]] std::string_view to_string(TopicKind kind) noexcept;
/// "state", "sensor", "command", "frame", "parameter", "heartbeat"; throws Error(kValidation)
/// otherwise.
[[nodiscard]] TopicKind topic_kind_from_string(std::string_view name);

/// The QoS policies ethoarena sets; everything else keeps Cyclone's default.
struct QosSpec {
  bool reliable = true;
  int depth = 1;  ///< keep-last depth; 0 = keep-all
  bool transient_local = false;
  std::optional<std::chrono::milliseconds> liveliness_lease;  ///< automatic liveliness
  std::optional<std::chrono::milliseconds> lifespan;
  std::optional<std::chrono::milliseconds> deadline;
  std::chrono::milliseconds max_blocking_time{100};  ///< reliable writes block at most this long

  friend bool operator==(const QosSpec&, const QosSpec&) = default;
};

/// The recommended QoS for a kind of topic (constexpr, so topic contracts can be constants).
[[nodiscard]] constexpr QosSpec preset(TopicKind kind) noexcept {
  using std::chrono::milliseconds;
  QosSpec q;
  switch (kind) {
    case TopicKind::kState:
      q.transient_local = true;
      q.liveliness_lease = milliseconds(2000);
      break;
    case TopicKind::kSensorStream:
      q.reliable = false;
      break;
    case TopicKind::kCommand:
      // Never replay stale commands; the device stops when they stop coming.
      q.lifespan = milliseconds(300);
      break;
    case TopicKind::kFrame:
      break;
    case TopicKind::kParameter:
      q.transient_local = true;
      break;
    case TopicKind::kHeartbeat:
      q.transient_local = true;
      q.liveliness_lease = milliseconds(1000);
      break;
  }
  return q;
}

/// `q` without a lifespan (samples never expire).
[[nodiscard]] constexpr QosSpec without_lifespan(QosSpec q) noexcept {
  q.lifespan.reset();
  return q;
}

/// `q` with another keep-last depth (0 = keep-all).
[[nodiscard]] constexpr QosSpec with_depth(QosSpec q, int depth) noexcept {
  q.depth = depth;
  return q;
}

/// Owns a dds_qos_t.
class Qos {
 public:
  explicit Qos(const QosSpec& spec);
  ~Qos();
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  Qos(Qos&& other) noexcept : qos_(other.qos_) { other.qos_ = nullptr; }
  Qos& operator=(Qos&&) = delete;

  [[nodiscard]] const dds_qos_t* get() const noexcept { return qos_; }
  [[nodiscard]] dds_qos_t* get() noexcept { return qos_; }

 private:
  dds_qos_t* qos_;
};

/// Reads back the policies of a dds_qos_t (for tests and `topic list -v`).
[[nodiscard]] QosSpec read_qos(const dds_qos_t* qos);
/// One line, e.g. "reliable keep-last 1 transient-local liveliness 1000ms".
[[nodiscard]] std::string describe(const QosSpec& spec);

}  // namespace ethoarena::runtime
