#pragma once
/// @file
/// The replayer of `ethoarena replay`: writes a recording's samples with their original source
/// timestamps on type-erased writers (runtime::SerializedWriter) with the recorded topics' QoS, so
/// transient-local topics are latched again for late joiners. In real time the pace is the
/// recorded one times `rate`, every gap between two samples clamped to `max_gap`. In lock-step the
/// replay is the clock master (runtime::LockstepMaster): it re-issues the recorded ticks and waits
/// for the replay's own lock-step clients (e.g. a fresh observer) to acknowledge each one,
/// releasing every other sample in the order the recorded run published it, so those clients step
/// exactly as the recorded ones did (see docs/distributed.md, "Record and replay").

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ethoarena/recording/format.hpp"
#include "ethoarena/runtime/participant.hpp"

namespace ethoarena::recording {

/// Where a replay pass is: samples done of all, and the recorded time reached of the whole.
struct ReplayProgress {
  std::size_t done = 0;
  std::size_t total = 0;
  double at_s = 0;     ///< recorded time of the last sample written, from the first (gaps clamped)
  double total_s = 0;  ///< recorded duration (gaps clamped)
};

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
  /// Real time: a longer gap between two samples' reception times is replayed as this long
  /// (long_gaps() lists them), so a recording with a far-future time stamp cannot stall a replay.
  std::chrono::nanoseconds max_gap{std::chrono::seconds(10)};
  /// Called after each sample written (the caller decides how often to show it).
  std::function<void(const ReplayProgress&)> progress;
};

struct ReplayStats {
  std::uint64_t written = 0;       ///< samples written (ticks included)
  std::uint64_t disposed = 0;      ///< dispose records replayed
  std::uint64_t unregistered = 0;  ///< unregister records replayed
  std::uint64_t ticks = 0;         ///< lock-step ticks issued and acknowledged
  std::uint64_t skipped = 0;       ///< key-only state changes that could not be replayed
  std::uint64_t clamped_gaps = 0;  ///< real time: gaps longer than max_gap, shortened to it
  /// Lock-step: data topics no reader had matched when the first tick went out (their samples only
  /// reach readers that match later, and only as far as the topic's history keeps them).
  std::vector<std::string> unmatched;
};

/// Replays a recording on writers with the recorded QoS. The writers live as long as the Replayer,
/// so transient-local topics stay latched for late joiners after `run` returns.
class Replayer {
 public:
  /// Checks every payload first (check_recording: Error (parse) naming the sample): nothing is
  /// written unless all of them decode. `recording` must outlive the Replayer.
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
