#pragma once
/// @file
/// A type-erased DDS reader: takes samples of an UntypedTopic as the serialized bytes Cyclone
/// received (dds_takecdr), with their sample info. Instance-state changes (dispose, unregister)
/// come as whole samples holding the key once the reader has seen one valid sample of the topic
/// (it needs the type's serializer from it), as bare keys before that (`key_only`).

#include <dds/dds.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/runtime/entity.hpp"
#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/serialized_sample.hpp"
#include "ethoarena/runtime/untyped_topic.hpp"

struct ddsi_sertype;

namespace ethoarena::runtime {

class SerializedReader {
 public:
  /// A reader with the topic's QoS unless `qos` is given; Error (middleware) on failure.
  explicit SerializedReader(const UntypedTopic& topic,
                            const std::optional<QosSpec>& qos = std::nullopt);
  SerializedReader(SerializedReader&&) noexcept = default;
  SerializedReader& operator=(SerializedReader&&) = delete;
  SerializedReader(const SerializedReader&) = delete;
  SerializedReader& operator=(const SerializedReader&) = delete;
  ~SerializedReader() = default;

  /// Takes up to `max` samples (valid and invalid, any state), oldest first.
  [[nodiscard]] std::vector<SerializedSample> take(std::size_t max = 64);
  /// Number of matched writers.
  [[nodiscard]] int matched() const;
  /// Waits until at least `count` writers are matched; false on timeout.
  bool wait_for_matched(int count, std::chrono::nanoseconds timeout) const;

  [[nodiscard]] dds_entity_t handle() const noexcept { return reader_.get(); }
  [[nodiscard]] const std::string& topic_name() const noexcept { return topic_name_; }
  [[nodiscard]] const dds_topic_descriptor_t& descriptor() const noexcept { return *descriptor_; }

 private:
  const dds_topic_descriptor_t* descriptor_;
  std::string topic_name_;
  Entity reader_;
  /// The reader's sertype, from its first valid sample; lives as long as the reader.
  const ddsi_sertype* type_ = nullptr;
};

}  // namespace ethoarena::runtime
