#include "ethoarena/recording/recorder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <limits>
#include <mutex>

#include "ethoarena/common/error.hpp"
#include "ethoarena/runtime/serialized_reader.hpp"
#include "ethoarena/runtime/untyped_topic.hpp"
#include "ethoarena/runtime/waitset.hpp"

namespace ethoarena::recording {
namespace {

using SteadyClock = std::chrono::steady_clock;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

RecordedQos recorded(const runtime::QosSpec& q) {
  RecordedQos r;
  r.reliable = q.reliable;
  r.depth = q.depth;
  r.transient_local = q.transient_local;
  if (q.liveliness_lease) r.liveliness_lease_ms = q.liveliness_lease->count();
  if (q.lifespan) r.lifespan_ms = q.lifespan->count();
  if (q.deadline) r.deadline_ms = q.deadline->count();
  return r;
}

}  // namespace

struct Recorder::Impl {
  struct Sub {
    std::string name;
    runtime::UntypedTopic topic;
    runtime::SerializedReader reader;
    // Per instance, the source timestamp of its newest sample (see drain()).
    std::map<dds_instance_handle_t, std::int64_t> last_source;
  };
  explicit Impl(const runtime::Participant& participant) : waitset(participant) {}

  std::vector<std::unique_ptr<Sub>> subs;
  runtime::WaitSet waitset;
  std::vector<RecordedTopic> topics;
  std::int32_t domain_id = 0;
  std::atomic<bool> stop{false};
  mutable std::mutex mutex;
  mutable std::condition_variable taken;
  std::uint64_t count = 0;
  std::vector<std::uint64_t> valid_per_topic;  // by subscription index

  void append(RecordingWriter& writer, std::uint32_t id, const dds_sample_info_t& info,
              std::int64_t source_ns, std::int64_t received_ns, const std::string& cdr, bool valid,
              bool key_only) {
    RecordedSample s;
    s.topic = id;
    s.source_ns = source_ns;
    s.received_ns = received_ns;
    s.cdr = cdr;
    s.valid_data = valid;
    s.instance_state = static_cast<std::uint32_t>(info.instance_state);
    s.key_only = key_only;
    writer.add(s);
    const std::lock_guard lock(mutex);
    ++count;
    if (valid) {
      if (valid_per_topic.size() <= id) valid_per_topic.resize(id + 1, 0);
      ++valid_per_topic[id];
    }
    taken.notify_all();
  }

  void drain(RecordingWriter& writer, std::uint32_t id) {
    Sub& sub = *subs.at(id);
    const auto batch = sub.reader.take(std::numeric_limits<std::size_t>::max());
    // A dispose or unregister that came before the instance's last sample was taken shows only
    // as that sample's instance state; it becomes its own record right after that sample, whose
    // CDR carries the key.
    std::map<dds_instance_handle_t, std::size_t> last;
    for (std::size_t k = 0; k < batch.size(); ++k)
      last[batch[k].info.instance_handle] = k;
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const runtime::SerializedSample& t = batch[k];
      const std::int64_t received = now_ns();
      auto& newest = sub.last_source[t.info.instance_handle];
      if (t.info.valid_data) {
        newest = std::max(newest, t.info.source_timestamp);
        append(writer, id, t.info, t.info.source_timestamp, received, t.cdr, true, t.key_only);
      } else {
        // DDS stamps a state change it got no timestamp for (writer deleted, lease expired) with
        // the instance's newest sample's: then the reception time says when it happened, and
        // the lock-step replay orders by it.
        const std::int64_t at =
            t.info.source_timestamp > newest ? t.info.source_timestamp : received;
        append(writer, id, t.info, at, received, t.cdr, false, t.key_only);
      }
      if (t.info.valid_data && t.info.instance_state != DDS_IST_ALIVE &&
          last[t.info.instance_handle] == k)
        append(writer, id, t.info, received, received, t.cdr, false, false);
    }
  }
};

Recorder::Recorder(const runtime::Participant& participant, const std::vector<std::string>& topics)
    : impl_(std::make_unique<Impl>(participant)) {
  if (topics.empty()) throw Error(ErrorCategory::kUsage, "record: name at least one topic");
  const auto table = recordable_topic_table();
  impl_->domain_id = static_cast<std::int32_t>(participant.domain_id());
  for (const auto& name : topics) {
    const RecordableTopic& k = find_recordable(table, name);
    runtime::UntypedTopic topic(participant, k.name, k.qos, *k.descriptor);
    // Keep everything that arrives: the recorder's own history must not drop samples.
    runtime::QosSpec reader_qos = k.qos;
    reader_qos.depth = 0;
    runtime::SerializedReader reader(topic, reader_qos);
    impl_->waitset.attach_reader(reader.handle(), static_cast<dds_attach_t>(impl_->subs.size()));
    impl_->topics.push_back({k.name, k.descriptor->m_typename, recorded(k.qos)});
    impl_->subs.push_back(
        std::make_unique<Impl::Sub>(Impl::Sub{name, std::move(topic), std::move(reader), {}}));
  }
}

Recorder::~Recorder() = default;

void Recorder::request_stop() {
  impl_->stop = true;
  impl_->waitset.trigger();
}

std::uint64_t Recorder::samples() const noexcept {
  const std::lock_guard lock(impl_->mutex);
  return impl_->count;
}

bool Recorder::wait_for_samples(std::uint64_t count, std::chrono::nanoseconds timeout) const {
  std::unique_lock lock(impl_->mutex);
  return impl_->taken.wait_for(lock, timeout, [&] { return impl_->count >= count; });
}

bool Recorder::wait_for_topic_samples(const std::string& topic, std::uint64_t count,
                                      std::chrono::nanoseconds timeout) const {
  std::size_t id = impl_->subs.size();
  for (std::size_t i = 0; i < impl_->subs.size(); ++i) {
    if (impl_->subs[i]->name == topic) id = i;
  }
  if (id == impl_->subs.size()) {
    throw Error(ErrorCategory::kValidation, "recorder: '" + topic + "' is not recorded");
  }
  std::unique_lock lock(impl_->mutex);
  return impl_->taken.wait_for(lock, timeout, [&] {
    return id < impl_->valid_per_topic.size() && impl_->valid_per_topic[id] >= count;
  });
}

bool Recorder::wait_for_writers(const std::map<std::string, int>& writers,
                                std::chrono::nanoseconds timeout) const {
  std::vector<std::pair<const runtime::SerializedReader*, int>> wanted;
  for (const auto& [name, count] : writers) {
    const auto it = std::find_if(impl_->subs.begin(), impl_->subs.end(),
                                 [&](const auto& s) { return s->name == name; });
    if (it == impl_->subs.end())
      throw Error(ErrorCategory::kUsage, fmt::format("record: not recording '{}'", name));
    wanted.emplace_back(&(*it)->reader, count);
  }
  const auto deadline = SteadyClock::now() + timeout;
  return std::all_of(wanted.begin(), wanted.end(), [&](const auto& w) {
    return w.first->wait_for_matched(w.second, deadline - SteadyClock::now());
  });
}

std::uint64_t Recorder::record(const std::filesystem::path& file, SteadyClock::time_point deadline,
                               const RecordOptions& options) {
  Impl& m = *impl_;
  RecordingWriter writer(file, {m.topics, now_ns(), m.domain_id}, options.writer);
  {
    const std::lock_guard lock(m.mutex);
    m.count = 0;
  }
  std::uint64_t reported = 0;
  const auto report_flush = [&] {
    if (writer.flushed_samples() != reported) {
      reported = writer.flushed_samples();
      if (options.on_flush) options.on_flush(reported);
    }
  };
  while (!m.stop.load()) {
    const auto now = SteadyClock::now();
    if (now >= deadline) break;
    auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - now);
    if (const auto due = writer.next_flush_ns())
      timeout =
          std::min(timeout, std::chrono::nanoseconds(std::max<std::int64_t>(0, *due - now_ns())));
    for (const dds_attach_t token : m.waitset.wait(timeout)) {
      if (token != runtime::WaitSet::kGuard) m.drain(writer, static_cast<std::uint32_t>(token));
    }
    (void)writer.flush_due(now_ns());
    report_flush();
  }
  for (std::uint32_t id = 0; id < m.subs.size(); ++id)
    m.drain(writer, id);
  writer.finish(now_ns());
  report_flush();
  return samples();
}

}  // namespace ethoarena::recording
