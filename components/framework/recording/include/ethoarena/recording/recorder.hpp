#pragma once
/// @file
/// Record and replay of DDS topics (`ethoarena record`, `ethoarena replay`). A recording is a file
/// of length-delimited protobuf records (idl/recorder/recording.proto): a Header naming each topic
/// with its DDS type and QoS, one Sample per received sample (serialized CDR exactly as received,
/// source and reception timestamps, instance state) and a Footer with the count. Dispose and
/// unregister are recorded as samples with `valid_data = false` carrying the instance's key. The
/// file is written atomically at the end, so a recording is complete or absent; a damaged one is
/// rejected as a whole, naming the byte offset of the first bad record — nothing is replayed
/// half-way. Every payload is checked against its type before anything decodes it.
///
/// Replay writes the samples with their original source timestamps on writers with the recorded
/// QoS: transient-local topics are latched again, so late joiners of the replay get them as they
/// would have in the recorded run. In real time the pace is the recorded one times `rate`. In
/// lock-step the replay is the clock master: it re-issues the recorded ticks and waits for the
/// replay's own lock-step clients (e.g. a fresh observer) to acknowledge each one, releasing every
/// other sample in the order the recorded run published it, so those clients step exactly as the
/// recorded ones did (see docs/distributed.md, "Record and replay").

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ethoarena/runtime/participant.hpp"

namespace ethoarena::recording {

/// Names of the topics the recorder knows (the SST's and the runtime's).
[[nodiscard]] std::vector<std::string> recordable_topics();

class Recorder {
 public:
  /// Subscribes to `topics`; throws ethoarena::Error (validation) for an unknown topic.
  Recorder(const runtime::Participant& participant, const std::vector<std::string>& topics);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Records until `deadline` or request_stop(), then writes `file` (atomically). Returns the
  /// number of records (samples and state changes).
  std::uint64_t record(const std::filesystem::path& file,
                       std::chrono::steady_clock::time_point deadline);
  /// Ends record() at once (thread-safe; e.g. from a signal watcher).
  void request_stop();
  /// Records taken so far (thread-safe).
  [[nodiscard]] std::uint64_t samples() const noexcept;
  /// Waits until at least `count` records were taken; false on timeout (thread-safe).
  bool wait_for_samples(std::uint64_t count, std::chrono::nanoseconds timeout) const;
  /// Waits until each named topic's reader has matched at least that many writers (thread-safe):
  /// what a recording that must hold a run from its first sample waits for before the run
  /// starts. False on timeout.
  bool wait_for_writers(const std::map<std::string, int>& writers,
                        std::chrono::nanoseconds timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct RecordedTopic {
  std::string name;
  std::string type_name;
};

/// Instance states as DDS reports them (dds_instance_state_t).
enum class InstanceState : std::uint32_t { kAlive = 16, kDisposed = 32, kNoWriters = 64 };

struct RecordedSample {
  std::uint32_t topic = 0;  ///< index into Recording::topics
  std::int64_t source_ns = 0;
  std::int64_t received_ns = 0;
  std::string cdr;         ///< encapsulation header + CDR of the whole sample
  bool valid_data = true;  ///< false: a dispose/unregister of the key in `cdr`
  std::uint32_t instance_state = static_cast<std::uint32_t>(InstanceState::kAlive);
  bool key_only = false;  ///< `cdr` holds only the key (see recording.proto): not replayable
};

struct Recording {
  std::vector<RecordedTopic> topics;
  std::vector<RecordedSample> samples;
  std::int64_t start_ns = 0;
};

/// Reads and checks a whole recording. Throws ethoarena::Error (parse) "FILE: offset N: …" for a
/// damaged file or a payload that does not decode as its topic's type, (io) for an unreadable
/// one, (validation) for a topic this build does not know.
[[nodiscard]] Recording read_recording(const std::filesystem::path& file);

struct ReplayOptions {
  /// Real time: pace factor on the recorded reception times (2 = twice as fast, 0 = as fast as
  /// possible). Ignored in lock-step, where the clients set the pace.
  double rate = 1.0;
  /// Be the lock-step master (the recording must hold ethoarena/clock/tick and …/clock/ack).
  bool lockstep = false;
  /// Lock-step clients that must register before the first tick (e.g. "observer").
  std::vector<std::string> wait_for;
  std::chrono::milliseconds start_timeout{30000};  ///< for `wait_for` to register
  std::chrono::milliseconds step_timeout{10000};   ///< for the acks of one tick
};

struct ReplayStats {
  std::uint64_t written = 0;       ///< samples written (ticks included)
  std::uint64_t disposed = 0;      ///< dispose records replayed
  std::uint64_t unregistered = 0;  ///< unregister records replayed
  std::uint64_t ticks = 0;         ///< lock-step ticks issued and acknowledged
  std::uint64_t skipped = 0;       ///< key-only state changes that could not be replayed
  /// Lock-step: topics no reader had matched when the first tick went out (their samples only
  /// reach readers that match later, and only as far as the topic's history keeps them).
  std::vector<std::string> unmatched;
};

/// Replays a recording on writers with the recorded QoS. The writers live as long as the Replayer,
/// so transient-local topics stay latched for late joiners after `run` returns.
class Replayer {
 public:
  /// Checks every payload first (Error (parse) naming the sample): nothing is written unless all
  /// of them decode.
  Replayer(const runtime::Participant& participant, const Recording& recording);
  ~Replayer();
  Replayer(const Replayer&) = delete;
  Replayer& operator=(const Replayer&) = delete;
  /// Writes every sample, dispose and unregister. Lock-step: throws Error (middleware) naming
  /// the clients that did not register or acknowledge in time.
  ReplayStats run(const ReplayOptions& options);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ethoarena::recording
