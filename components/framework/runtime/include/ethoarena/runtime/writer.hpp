#pragma once
/// @file
/// A typed DDS data writer.

#include <dds/dds.h>

#include <chrono>
#include <optional>

#include "ethoarena/runtime/dds_error.hpp"
#include "ethoarena/runtime/entity.hpp"
#include "ethoarena/runtime/topic.hpp"

namespace ethoarena::runtime {

template <class T>
class Writer {
 public:
  /// Uses the topic's QoS unless `qos` is given.
  explicit Writer(const Topic<T>& topic, const std::optional<QosSpec>& qos = std::nullopt)
      : topic_name_(topic.name()) {
    create(topic, qos);
  }
  /// Creates (and owns) the topic of `spec`: `Writer<Pose> w{participant, topics::pose};`.
  Writer(const Participant& participant, const TopicSpec<T>& spec,
         const std::optional<QosSpec>& qos = std::nullopt)
      : topic_name_(spec.name), own_topic_(std::in_place, participant, spec) {
    create(*own_topic_, qos);
  }

  void write(const T& sample) const {
    dds_check(dds_write(writer_.get(), &sample), "dds_write(" + topic_name_ + ")");
  }
  /// Write with an explicit source timestamp (ns since the epoch), e.g. for replay.
  void write(const T& sample, dds_time_t source_time) const {
    dds_check(dds_write_ts(writer_.get(), &sample, source_time),
              "dds_write_ts(" + topic_name_ + ")");
  }
  /// Marks the instance (by the sample's key fields) disposed for every reader.
  void dispose(const T& key_sample) const {
    dds_check(dds_dispose(writer_.get(), &key_sample), "dds_dispose(" + topic_name_ + ")");
  }
  void unregister(const T& key_sample) const {
    dds_check(dds_unregister_instance(writer_.get(), &key_sample),
              "dds_unregister_instance(" + topic_name_ + ")");
  }
  /// Blocks until every matched reliable reader acknowledged everything written (false on timeout).
  bool wait_for_acks(std::chrono::nanoseconds timeout) const {
    const dds_return_t rc = dds_wait_for_acks(writer_.get(), timeout.count());
    if (rc == DDS_RETCODE_TIMEOUT) return false;
    dds_check(rc, "dds_wait_for_acks(" + topic_name_ + ")");
    return true;
  }
  /// Number of matched readers.
  [[nodiscard]] int matched() const {
    dds_publication_matched_status_t status{};
    dds_check(dds_get_publication_matched_status(writer_.get(), &status),
              "dds_get_publication_matched_status");
    return static_cast<int>(status.current_count);
  }

  [[nodiscard]] dds_entity_t handle() const noexcept { return writer_.get(); }
  [[nodiscard]] const std::string& topic_name() const noexcept { return topic_name_; }

 private:
  void create(const Topic<T>& topic, const std::optional<QosSpec>& qos) {
    const Qos q(qos.value_or(topic.qos()));
    writer_ =
        Entity(dds_check(dds_create_writer(topic.participant(), topic.handle(), q.get(), nullptr),
                         "dds_create_writer(" + topic_name_ + ")"));
  }

  std::string topic_name_;
  std::optional<Topic<T>> own_topic_;  // declared before writer_: deleted after it
  Entity writer_;
};

}  // namespace ethoarena::runtime
