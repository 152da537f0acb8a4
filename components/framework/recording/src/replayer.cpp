#include "ethoarena/recording/replayer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <thread>

#include "ethoarena/common/error.hpp"
#include "ethoarena/recording/recordable.hpp"
#include "ethoarena/runtime/clock.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/serialized_writer.hpp"
#include "ethoarena/runtime/untyped_topic.hpp"

namespace ethoarena::recording {
namespace {
using SteadyClock = std::chrono::steady_clock;
}  // namespace

struct Replayer::Impl {
  struct Pub {
    std::string name;
    runtime::UntypedTopic topic;
    runtime::SerializedWriter writer;
  };
  const runtime::Participant* participant = nullptr;
  std::vector<std::unique_ptr<Pub>> pubs;
  const Recording* recording = nullptr;
  std::vector<runtime::CdrCheck> checks;  ///< per sample, from check_recording

  [[nodiscard]] std::optional<std::uint32_t> topic_index(const std::string& name) const {
    for (std::uint32_t i = 0; i < pubs.size(); ++i) {
      if (pubs[i]->name == name) return i;
    }
    return std::nullopt;
  }

  template <class T>
  [[nodiscard]] T decode(std::size_t i) const {
    const RecordedSample& s = recording->samples[i];
    const runtime::DecodedSample d(pubs[s.topic]->writer.descriptor(), s.cdr, checks[i]);
    return d.as<T>();  // ClockTick and ClockAck own no memory: a copy is complete
  }

  // Writes sample `i` (or replays its dispose/unregister) with its recorded source timestamp.
  void replay(std::size_t i, ReplayStats& stats) const {
    const RecordedSample& s = recording->samples[i];
    if (s.key_only) {
      ++stats.skipped;
      return;
    }
    const runtime::SerializedWriter& w = pubs[s.topic]->writer;
    if (s.valid_data) {
      w.write(s.cdr, checks[i], s.source_ns);
      ++stats.written;
    } else if (s.instance_state == static_cast<std::uint32_t>(InstanceState::kDisposed)) {
      w.dispose(s.cdr, checks[i], s.source_ns);
      ++stats.disposed;
    } else if (w.unregister(s.cdr, checks[i], s.source_ns) ==
               runtime::SerializedWriter::Unregistered::kDone) {
      ++stats.unregistered;
    } else {
      // The recording may start after the instance was written: nothing to unregister here.
      ++stats.skipped;
    }
  }

  ReplayStats run_realtime(const ReplayOptions& options) const;
  ReplayStats run_lockstep(const ReplayOptions& options) const;
};

Replayer::Replayer(const runtime::Participant& participant, const Recording& recording)
    : impl_(std::make_unique<Impl>()) {
  impl_->participant = &participant;
  impl_->recording = &recording;
  // Every payload first: a recording that does not decode is not replayed half-way.
  impl_->checks = check_recording(recording, "recording");
  const auto table = recordable_topic_table();
  for (const auto& t : recording.topics) {
    const RecordableTopic& k = find_recordable(table, t.name);
    runtime::UntypedTopic topic(participant, k.name, k.qos, *k.descriptor);
    // A recorded unregister is only an unregister: the dispose, if any, is its own record.
    runtime::SerializedWriter writer(topic, std::nullopt, {.autodispose_unregistered = false});
    impl_->pubs.push_back(
        std::make_unique<Impl::Pub>(Impl::Pub{t.name, std::move(topic), std::move(writer)}));
  }
}

Replayer::~Replayer() = default;

ReplayStats Replayer::Impl::run_realtime(const ReplayOptions& options) const {
  ReplayStats stats;
  const auto offsets = replay_offsets(*recording, options.max_gap);
  stats.clamped_gaps = long_gaps(*recording, options.max_gap).size();
  const auto start = SteadyClock::now();
  // Pacing, not synchronisation: the recording's own clock says when a sample is due.
  constexpr double kMaxWait = 1e17;  // ns; far beyond any clamped recording, inside the clock
  for (std::size_t i = 0; i < recording->samples.size(); ++i) {
    if (options.rate > 0) {
      const double at = std::min(kMaxWait, static_cast<double>(offsets[i]) / options.rate);
      std::this_thread::sleep_until(start +
                                    std::chrono::nanoseconds(static_cast<std::int64_t>(at)));
    }
    replay(i, stats);
    if (options.progress) {
      options.progress({i + 1, recording->samples.size(), static_cast<double>(offsets[i]) * 1e-9,
                        static_cast<double>(offsets.back()) * 1e-9});
    }
  }
  return stats;
}

ReplayStats Replayer::Impl::run_lockstep(const ReplayOptions& options) const {
  const auto tick_topic = topic_index(runtime::topics::clock_tick.name);
  const auto ack_topic = topic_index(runtime::topics::clock_ack.name);
  if (!tick_topic || !ack_topic) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("lock-step replay needs {} and {} in the recording",
                            runtime::topics::clock_tick.name, runtime::topics::clock_ack.name));
  }
  ReplayStats stats;
  const auto& samples = recording->samples;
  // The order the recorded run published in (one host, one clock): a tick's world update
  // before the tick, a client's answers before its ack, the master's next update after the
  // last ack. The last recorded ack of each tick is the point the replay may pass only when
  // its own clients acknowledged that tick.
  std::vector<std::size_t> order(samples.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return samples[a].source_ns < samples[b].source_ns;
  });
  std::map<std::uint64_t, std::int64_t> last_ack;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const RecordedSample& s = samples[i];
    if (s.topic != *ack_topic || !s.valid_data || s.key_only) continue;
    const std::uint64_t seq = decode<runtime::ClockAck>(i).seq;
    if (seq == 0) continue;
    auto& t = last_ack[seq];
    t = std::max(t, s.source_ns);
  }

  // The runtime's master issues the recorded ticks; the recorded acks are not written.
  runtime::LockstepMaster master(*participant, std::chrono::nanoseconds::zero());
  master.wait_for_participants(options.wait_for, options.start_timeout);
  std::vector<const runtime::SerializedWriter*> writers;
  for (std::uint32_t t = 0; t < pubs.size(); ++t) {
    if (t != *ack_topic && t != *tick_topic) writers.push_back(&pubs[t]->writer);
  }
  // Bounded: until every writer is matched, so the first samples are not only latched.
  (void)runtime::wait_for_readers(
      writers, std::min<std::chrono::milliseconds>(options.start_timeout, std::chrono::seconds(5)));
  // The tick topic may rightly have no reader: a client can take its ticks from a data topic
  // (runtime ComponentContext::lockstep_ticks_from; the SST's clients tick on the world update).
  // Its acks are what the replay waits for either way.
  for (std::uint32_t t = 0; t < pubs.size(); ++t) {
    if (t == *ack_topic || t == *tick_topic) continue;
    if (pubs[t]->writer.matched() == 0) stats.unmatched.push_back(pubs[t]->name);
  }

  bool pending = false;  // a tick whose acks are still to come
  std::uint64_t pending_seq = 0;
  std::set<std::string> expected;
  const auto settle = [&] {
    if (!pending) return;
    master.await_acks(pending_seq, expected, options.step_timeout);
    ++stats.ticks;
    pending = false;
  };
  const auto offsets = replay_offsets(*recording, options.max_gap);
  std::size_t done = 0;
  const auto report = [&](std::size_t i) {
    ++done;
    if (options.progress) {
      options.progress({done, samples.size(), static_cast<double>(offsets[i]) * 1e-9,
                        offsets.empty() ? 0.0 : static_cast<double>(offsets.back()) * 1e-9});
    }
  };
  for (const std::size_t i : order) {
    const RecordedSample& s = samples[i];
    if (s.topic == *ack_topic) {  // the replay's own clients answer
      report(i);
      continue;
    }
    if (pending) {
      const auto barrier = last_ack.find(pending_seq);
      if (s.topic == *tick_topic || (barrier != last_ack.end() && s.source_ns > barrier->second))
        settle();
    }
    if (s.topic == *tick_topic) {
      if (!s.valid_data || s.key_only) {
        report(i);
        continue;
      }
      const auto tick = decode<runtime::ClockTick>(i);
      expected = master.publish(tick, s.source_ns);
      ++stats.written;
      pending = true;
      pending_seq = tick.seq;
      report(i);
      continue;
    }
    replay(i, stats);
    report(i);
  }
  settle();
  return stats;
}

ReplayStats Replayer::run(const ReplayOptions& options) {
  ReplayStats stats =
      options.lockstep ? impl_->run_lockstep(options) : impl_->run_realtime(options);
  // Reliable readers get what was written before the replay returns (bounded: a reader that
  // left must not hold it up).
  for (const auto& p : impl_->pubs)
    (void)p->writer.wait_for_acks(std::chrono::seconds(2));
  return stats;
}

}  // namespace ethoarena::recording
