#pragma once
/// @file
/// A DDS topic whose C type is known only by its descriptor at run time (type-erased), for
/// components that handle every topic alike: the recorder and the replayer read and write
/// serialized samples on them (serialized_reader.hpp, serialized_writer.hpp).

#include <dds/dds.h>

#include <string>

#include "ethoarena/runtime/dds_error.hpp"
#include "ethoarena/runtime/entity.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/qos.hpp"

namespace ethoarena::runtime {

class UntypedTopic {
 public:
  /// Creates (or finds) the topic `name` of type `descriptor`; Error (middleware) on failure.
  UntypedTopic(const Participant& participant, std::string name, const QosSpec& qos,
               const dds_topic_descriptor_t& descriptor)
      : participant_(participant.handle()),
        name_(std::move(name)),
        qos_(qos),
        descriptor_(&descriptor) {
    const Qos q(qos_);
    topic_ = Entity(
        dds_check(dds_create_topic(participant_, descriptor_, name_.c_str(), q.get(), nullptr),
                  "dds_create_topic(" + name_ + ")"));
  }

  [[nodiscard]] dds_entity_t handle() const noexcept { return topic_.get(); }
  [[nodiscard]] dds_entity_t participant() const noexcept { return participant_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] const QosSpec& qos() const noexcept { return qos_; }
  [[nodiscard]] const dds_topic_descriptor_t& descriptor() const noexcept { return *descriptor_; }

 private:
  dds_entity_t participant_;
  std::string name_;
  QosSpec qos_;
  const dds_topic_descriptor_t* descriptor_;
  Entity topic_;
};

}  // namespace ethoarena::runtime
