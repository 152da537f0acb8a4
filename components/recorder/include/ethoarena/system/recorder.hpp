#pragma once
/// @file
/// Record and replay of DDS topics (`ethoarena record`, `ethoarena replay`). A recording is a file
/// of length-delimited protobuf records (idl/recorder/recording.proto): a Header naming each topic
/// with its DDS type and QoS, one Sample per received sample (serialized CDR exactly as received,
/// source and reception timestamps) and a Footer with the count. The file is written atomically at
/// the end, so a recording is complete or absent; a damaged one is rejected as a whole, naming the
/// byte offset of the first bad record — nothing is replayed half-way.
///
/// Replay writes the samples with their original source timestamps, at the original pace scaled by
/// `rate` (0 = as fast as possible), on writers with the recorded QoS: transient-local topics are
/// latched again, so late joiners of the replay get them as they would have in the recorded run.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ethoarena/runtime/participant.hpp"

namespace ethoarena::system {

/// Names of the topics the recorder knows (the SST's and the runtime's).
[[nodiscard]] std::vector<std::string> recordable_topics();

class Recorder {
 public:
  /// Subscribes to `topics`; throws ethoarena::Error (validation) for an unknown topic.
  Recorder(const runtime::Participant& participant, const std::vector<std::string>& topics);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Records until `deadline` or until `stop` becomes true, then writes `file` (atomically).
  /// Returns the number of samples recorded.
  std::uint64_t record(const std::filesystem::path& file,
                       std::chrono::steady_clock::time_point deadline,
                       const std::atomic<bool>& stop);
  /// Samples taken so far (thread-safe).
  [[nodiscard]] std::uint64_t samples() const noexcept { return count_.load(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<std::uint64_t> count_{0};
};

struct RecordedTopic {
  std::string name;
  std::string type_name;
};

struct RecordedSample {
  std::uint32_t topic = 0;  ///< index into Recording::topics
  std::int64_t source_ns = 0;
  std::int64_t received_ns = 0;
  std::string cdr;
  bool valid_data = true;
};

struct Recording {
  std::vector<RecordedTopic> topics;
  std::vector<RecordedSample> samples;
  std::int64_t start_ns = 0;
};

/// Reads and checks a whole recording. Throws ethoarena::Error (parse) "FILE: offset N: …" for a
/// damaged file, (io) for an unreadable one, (validation) for a topic this build does not know.
[[nodiscard]] Recording read_recording(const std::filesystem::path& file);

/// Replays a recording on writers with the recorded QoS. The writers live as long as the Replayer,
/// so transient-local topics stay latched for late joiners after `run` returns.
class Replayer {
 public:
  Replayer(const runtime::Participant& participant, const Recording& recording);
  ~Replayer();
  Replayer(const Replayer&) = delete;
  Replayer& operator=(const Replayer&) = delete;
  /// Writes every sample at the recorded pace scaled by `rate` (0: as fast as possible); returns
  /// the number written (dispose/unregister records are not replayed).
  std::uint64_t run(double rate);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ethoarena::system
