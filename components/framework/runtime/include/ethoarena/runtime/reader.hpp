#pragma once
/// @file
/// A typed DDS data reader: take() gives owned samples (invalid ones report dispose/unregister),
/// for_each_loaned() gives zero-copy access with the loan always returned, and optional listener
/// callbacks run on Cyclone's threads (fast; your callback must be thread-safe).

#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "ethoarena/runtime/dds_error.hpp"
#include "ethoarena/runtime/entity.hpp"
#include "ethoarena/runtime/sample.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/waitset.hpp"

namespace ethoarena::runtime {

/// Callbacks run on a Cyclone thread. Exceptions must not escape them (the runtime catches them in
/// Component; here they terminate).
struct ReaderListeners {
  std::function<void()> on_data_available;
  std::function<void(const dds_liveliness_changed_status_t&)> on_liveliness_changed;
  std::function<void(const dds_requested_deadline_missed_status_t&)> on_deadline_missed;
  std::function<void(const dds_subscription_matched_status_t&)> on_subscription_matched;
};

namespace detail {
/// Owns a dds_listener_t whose callbacks forward to a heap-held ReaderListeners (stable address).
class ListenerBinding {
 public:
  explicit ListenerBinding(ReaderListeners listeners);
  ~ListenerBinding();
  ListenerBinding(const ListenerBinding&) = delete;
  ListenerBinding& operator=(const ListenerBinding&) = delete;
  [[nodiscard]] const dds_listener_t* get() const noexcept { return listener_; }

 private:
  ReaderListeners listeners_;
  dds_listener_t* listener_;
};
}  // namespace detail

template <class T>
class Reader {
 public:
  explicit Reader(const Topic<T>& topic, ReaderListeners listeners = {},
                  const std::optional<QosSpec>& qos = std::nullopt)
      : descriptor_(&topic.descriptor()), topic_name_(topic.name()) {
    create(topic, std::move(listeners), qos);
  }
  /// Creates (and owns) the topic of `spec`: `Reader<Pose> r{participant, topics::pose};`.
  Reader(const Participant& participant, const TopicSpec<T>& spec, ReaderListeners listeners = {},
         const std::optional<QosSpec>& qos = std::nullopt)
      : descriptor_(&spec.descriptor()),
        topic_name_(spec.name),
        own_topic_(std::in_place, participant, spec) {
    create(*own_topic_, std::move(listeners), qos);
  }
  ~Reader() {
    reader_.reset();  // before the listener binding it points to
  }
  Reader(Reader&&) noexcept = default;
  Reader& operator=(Reader&&) = delete;

  /// Takes up to `max` samples (valid and invalid), oldest first.
  [[nodiscard]] std::vector<Sample<T>> take(std::size_t max = 64) const { return fetch(max, true); }
  /// Like take() but leaves the samples in the reader (marked read).
  [[nodiscard]] std::vector<Sample<T>> read(std::size_t max = 64) const {
    return fetch(max, false);
  }

  /// Zero-copy: calls fn(const T&, const dds_sample_info_t&) on loaned samples; returns the count.
  /// The loan is returned even if fn throws.
  template <class Fn>
  std::size_t for_each_loaned(Fn&& fn, std::size_t max = 64) const {
    std::vector<void*> buffers(max, nullptr);
    std::vector<dds_sample_info_t> infos(max);
    const dds_return_t n = dds_check(
        dds_take(reader_.get(), buffers.data(), infos.data(), max, static_cast<uint32_t>(max)),
        "dds_take(" + topic_name_ + ")");
    struct LoanGuard {
      dds_entity_t reader;
      std::vector<void*>& buffers;
      dds_return_t n;
      ~LoanGuard() {
        if (n > 0) (void)dds_return_loan(reader, buffers.data(), n);
      }
    } guard{reader_.get(), buffers, n};
    for (dds_return_t i = 0; i < n; ++i)
      fn(*static_cast<const T*>(buffers[i]), infos[i]);
    return static_cast<std::size_t>(n);
  }

  /// Blocks until data is available or the timeout passes (true if data is there).
  bool wait_for_data(std::chrono::nanoseconds timeout) const;

  /// Number of matched writers.
  [[nodiscard]] int matched() const {
    dds_subscription_matched_status_t status{};
    dds_check(dds_get_subscription_matched_status(reader_.get(), &status),
              "dds_get_subscription_matched_status");
    return static_cast<int>(status.current_count);
  }

  [[nodiscard]] dds_entity_t handle() const noexcept { return reader_.get(); }
  [[nodiscard]] const std::string& topic_name() const noexcept { return topic_name_; }
  [[nodiscard]] const dds_topic_descriptor_t& descriptor() const noexcept { return *descriptor_; }

 private:
  void create(const Topic<T>& topic, ReaderListeners listeners, const std::optional<QosSpec>& qos) {
    const Qos q(qos.value_or(topic.qos()));
    const bool any = listeners.on_data_available || listeners.on_liveliness_changed ||
                     listeners.on_deadline_missed || listeners.on_subscription_matched;
    if (any) binding_ = std::make_unique<detail::ListenerBinding>(std::move(listeners));
    reader_ = Entity(dds_check(dds_create_reader(topic.participant(), topic.handle(), q.get(),
                                                 binding_ ? binding_->get() : nullptr),
                               "dds_create_reader(" + topic_name_ + ")"));
    waiter_ = DataWaiter(reader_.get());
  }

  /// Buffers handed to one dds_take. A lock-step loop asks for up to 16–256 samples and mostly gets
  /// 0 or 1: only the buffers DDS fills become Samples (a zeroed buffer owns nothing and needs no
  /// dds_sample_free), and take() goes on in batches only while batches come back full.
  static constexpr std::size_t kBatch = 8;

  std::vector<Sample<T>> fetch(std::size_t max, bool take) const {
    std::vector<Sample<T>> samples;
    // read() returns read samples again, so it cannot go on in batches: one call of `max`.
    const std::size_t batch = take ? std::min(max, kBatch) : max;
    // Scratch buffers of this thread, kept between calls: most calls of a lock-step loop find
    // nothing (a topic polled every tick, the look after the last sample) and then allocate
    // nothing. Every element of `raw` is zero between calls, as DDS expects of an empty sample
    // (a filled one is adopted by its Sample and reset below).
    thread_local std::vector<T> raw;
    thread_local std::vector<void*> buffers;
    thread_local std::vector<dds_sample_info_t> infos;
    if (raw.size() < batch) {
      raw.resize(batch);  // value-initialised: zero
      buffers.resize(batch);
      infos.resize(batch);
    }
    while (samples.size() < max) {
      const std::size_t want = std::min(batch, max - samples.size());
      for (std::size_t i = 0; i < want; ++i)
        buffers[i] = &raw[i];
      const dds_return_t n = take ? dds_take(reader_.get(), buffers.data(), infos.data(), want,
                                             static_cast<uint32_t>(want))
                                  : dds_read(reader_.get(), buffers.data(), infos.data(), want,
                                             static_cast<uint32_t>(want));
      dds_check(n, (take ? "dds_take(" : "dds_read(") + topic_name_ + ")");
      if (samples.empty() && n > 0) samples.reserve(static_cast<std::size_t>(n));
      for (dds_return_t i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        samples.emplace_back(*descriptor_, raw[k], infos[k]);  // adopts the contents
        raw[k] = T{};
      }
      if (!take || static_cast<std::size_t>(n) < want) break;
    }
    return samples;
  }

  const dds_topic_descriptor_t* descriptor_;
  std::string topic_name_;
  std::optional<Topic<T>> own_topic_;  // declared before reader_: deleted after it
  std::unique_ptr<detail::ListenerBinding> binding_;
  Entity reader_;
  DataWaiter waiter_;  // after reader_: its read condition goes first
};

/// Waits on a DDS waitset for data on `reader` (implementation shared by all Reader<T>).
bool wait_for_data_on(dds_entity_t reader, std::chrono::nanoseconds timeout);

template <class T>
bool Reader<T>::wait_for_data(std::chrono::nanoseconds timeout) const {
  return waiter_.wait(timeout);
}

}  // namespace ethoarena::runtime
