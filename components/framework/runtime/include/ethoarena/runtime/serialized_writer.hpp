#pragma once
/// @file
/// A type-erased DDS writer: writes, disposes and unregisters samples of an UntypedTopic given as
/// serialized bytes (as a SerializedReader took them), each with an explicit source timestamp.
/// The bytes are checked against the topic's type first (check_serialized) and decoded into a
/// sample of it, so a payload that is no sample of the type never reaches DDS.

#include <dds/dds.h>

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/runtime/entity.hpp"
#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/serialized_sample.hpp"
#include "ethoarena/runtime/untyped_topic.hpp"

namespace ethoarena::runtime {

struct SerializedWriterOptions {
  /// DDS's writer_data_lifecycle: whether unregistering an instance also disposes it. A replay
  /// wants false, so that a recorded unregister stays one.
  bool autodispose_unregistered = true;
};

class SerializedWriter {
 public:
  /// A writer with the topic's QoS unless `qos` is given; Error (middleware) on failure.
  explicit SerializedWriter(const UntypedTopic& topic,
                            const std::optional<QosSpec>& qos = std::nullopt,
                            SerializedWriterOptions options = {});

  /// Result of unregister(): DDS refuses to unregister an instance this writer never wrote.
  enum class Unregistered { kDone, kNotRegistered };

  /// Each throws Error (validation) when `check` is not ok and Error (middleware) when DDS fails.
  /// `check` is check_serialized(topic type, cdr) (done once, e.g. when a recording is read).
  void write(std::string_view cdr, const CdrCheck& check, dds_time_t source_time) const;
  void dispose(std::string_view cdr, const CdrCheck& check, dds_time_t source_time) const;
  Unregistered unregister(std::string_view cdr, const CdrCheck& check,
                          dds_time_t source_time) const;

  /// Number of matched readers.
  [[nodiscard]] int matched() const;
  /// Blocks until every matched reliable reader acknowledged everything written (false on
  /// timeout).
  bool wait_for_acks(std::chrono::nanoseconds timeout) const;

  [[nodiscard]] dds_entity_t handle() const noexcept { return writer_.get(); }
  [[nodiscard]] const std::string& topic_name() const noexcept { return topic_name_; }
  [[nodiscard]] const dds_topic_descriptor_t& descriptor() const noexcept { return *descriptor_; }

 private:
  const dds_topic_descriptor_t* descriptor_;
  std::string topic_name_;
  Entity writer_;
};

/// Waits (bounded) until each writer has at least one matched reader; returns whether all have.
bool wait_for_readers(const std::vector<const SerializedWriter*>& writers,
                      std::chrono::nanoseconds timeout);
/// The same for DDS writer handles (any writer: typed, serialized or `topic pub`'s).
bool wait_for_readers(const std::vector<dds_entity_t>& writers, std::chrono::nanoseconds timeout);

}  // namespace ethoarena::runtime
