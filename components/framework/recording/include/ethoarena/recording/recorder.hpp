#pragma once
/// @file
/// The recorder of `ethoarena record`: subscribes to DDS topics with type-erased readers
/// (runtime::SerializedReader) and writes what it takes — the serialized CDR exactly as received,
/// the source and reception timestamps, the instance state — to a recording file (format.hpp) as
/// it goes: a chunk is flushed every `flush_samples` samples or `flush_interval` of data,
/// whichever comes first, so a killed recorder leaves a file readable up to its last chunk.
/// Dispose and unregister are recorded as samples with `valid_data = false` carrying the
/// instance's key. Replay: replayer.hpp.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ethoarena/recording/format.hpp"
#include "ethoarena/recording/recordable.hpp"
#include "ethoarena/runtime/participant.hpp"

namespace ethoarena::recording {

struct RecordOptions {
  /// Flush policy; `replace` false (the default) refuses an existing file.
  WriterOptions writer;
  /// Called on the recording thread after each flush with the number of samples on disk.
  std::function<void(std::uint64_t flushed)> on_flush;
};

class Recorder {
 public:
  /// Subscribes to `topics`; throws ethoarena::Error (validation) for an unknown topic.
  Recorder(const runtime::Participant& participant, const std::vector<std::string>& topics);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Records into `file` (created now: Error (usage) if it exists and `options.writer.replace` is
  /// false) until `deadline` or request_stop(), then writes the footer. Returns the number of
  /// records (samples and state changes).
  std::uint64_t record(const std::filesystem::path& file,
                       std::chrono::steady_clock::time_point deadline,
                       const RecordOptions& options = {});
  /// Ends record() at once (thread-safe; e.g. from a signal watcher).
  void request_stop();
  /// Records taken so far (thread-safe).
  [[nodiscard]] std::uint64_t samples() const noexcept;
  /// Waits until at least `count` records were taken; false on timeout (thread-safe).
  bool wait_for_samples(std::uint64_t count, std::chrono::nanoseconds timeout) const;
  /// Waits until at least `count` valid samples of `topic` were taken; false on timeout. A
  /// recorder that joins a lock-step run answers a tick only once it holds the samples before it,
  /// so no keep-last writer can replace a sample it has not received yet (thread-safe).
  bool wait_for_topic_samples(const std::string& topic, std::uint64_t count,
                              std::chrono::nanoseconds timeout) const;
  /// Waits until each named topic's reader has matched at least that many writers (thread-safe):
  /// what a recording that must hold a run from its first sample waits for before the run
  /// starts. False on timeout.
  bool wait_for_writers(const std::map<std::string, int>& writers,
                        std::chrono::nanoseconds timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ethoarena::recording
