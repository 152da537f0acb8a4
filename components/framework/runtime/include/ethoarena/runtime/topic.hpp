#pragma once
/// @file
/// A typed DDS topic over an idlc-generated C type, and `TopicSpec<T>`, the contract of one topic
/// (name, type, QoS) as a constant. The type's descriptor comes from `TopicType<T>` (declare it
/// next to the topic contracts with ETHOARENA_TOPIC_TYPE) or is passed explicitly.
///
///   inline constexpr TopicSpec<Pose> pose{"ethoarena/sst/pose", preset(TopicKind::kState)};
///   Writer<Pose> w{participant, pose};   // every writer and reader of the topic agrees

#include <dds/dds.h>

#include <string>
#include <utility>

#include "ethoarena/runtime/dds_error.hpp"
#include "ethoarena/runtime/entity.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/untyped_topic.hpp"

namespace ethoarena::runtime {

/// Specialise with `static const dds_topic_descriptor_t& descriptor()` for each IDL type.
template <class T>
struct TopicType;

/// The contract of one topic: its name and QoS, typed by the sample type. Components and tools
/// take these constants from one table (components/framework/interfaces) instead of pairing a
/// name, a type and a QoS by hand at every use.
template <class T>
struct TopicSpec {
  using Type = T;
  const char* name;
  QosSpec qos;

  [[nodiscard]] static const dds_topic_descriptor_t& descriptor() {
    return TopicType<T>::descriptor();
  }
};

/// A topic contract with its type erased, for tools that handle every topic alike (the recorder,
/// `topic echo`): made from a TopicSpec by erased(), so it never restates a name or a QoS.
struct AnyTopicSpec {
  const char* name = nullptr;
  const dds_topic_descriptor_t* descriptor = nullptr;
  QosSpec qos;
};

template <class T>
[[nodiscard]] AnyTopicSpec erased(const TopicSpec<T>& spec) {
  return {spec.name, &spec.descriptor(), spec.qos};
}

/// A topic of the idlc-generated C type T: an UntypedTopic whose descriptor is T's.
template <class T>
class Topic : public UntypedTopic {
 public:
  Topic(const Participant& participant, const TopicSpec<T>& spec)
      : UntypedTopic(participant, spec.name, spec.qos, TopicType<T>::descriptor()) {}
  Topic(const Participant& participant, std::string name, TopicKind kind)
      : UntypedTopic(participant, std::move(name), preset(kind), TopicType<T>::descriptor()) {}
  Topic(const Participant& participant, std::string name, TopicKind kind,
        const dds_topic_descriptor_t& descriptor)
      : UntypedTopic(participant, std::move(name), preset(kind), descriptor) {}
  Topic(const Participant& participant, std::string name, const QosSpec& qos)
      : UntypedTopic(participant, std::move(name), qos, TopicType<T>::descriptor()) {}
  Topic(const Participant& participant, std::string name, const QosSpec& qos,
        const dds_topic_descriptor_t& descriptor)
      : UntypedTopic(participant, std::move(name), qos, descriptor) {}
};

}  // namespace ethoarena::runtime

/// Declares the TopicType of an idlc-generated C type `c_type` (its descriptor is `c_type##_desc`).
/// Use at global scope, next to the topic contracts of the type.
#define ETHOARENA_TOPIC_TYPE(c_type)                                            \
  template <>                                                                   \
  struct ethoarena::runtime::TopicType<c_type> {                                \
    static const dds_topic_descriptor_t& descriptor() { return c_type##_desc; } \
  }
