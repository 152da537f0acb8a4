#pragma once
/// @file
/// A typed DDS topic over an idlc-generated C type. The type's descriptor comes from
/// `TopicType<T>` (specialise it next to your IDL, see runtime_types.hpp) or is passed explicitly.

#include <dds/dds.h>

#include <string>
#include <utility>

#include "ethoarena/runtime/dds_error.hpp"
#include "ethoarena/runtime/entity.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/qos.hpp"

namespace ethoarena::runtime {

/// Specialise with `static const dds_topic_descriptor_t& descriptor()` for each IDL type.
template <class T>
struct TopicType;

template <class T>
class Topic {
 public:
  Topic(const Participant& participant, std::string name, TopicKind kind)
      : Topic(participant, std::move(name), kind, TopicType<T>::descriptor()) {}
  Topic(const Participant& participant, std::string name, TopicKind kind,
        const dds_topic_descriptor_t& descriptor)
      : Topic(participant, std::move(name), preset(kind), descriptor) {}
  Topic(const Participant& participant, std::string name, const QosSpec& qos)
      : Topic(participant, std::move(name), qos, TopicType<T>::descriptor()) {}
  Topic(const Participant& participant, std::string name, const QosSpec& qos,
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
