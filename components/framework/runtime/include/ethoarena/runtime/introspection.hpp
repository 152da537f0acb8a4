#pragma once
/// @file
/// What tools see of a running system: endpoints from the DDS built-in topics (DCPSPublication /
/// DCPSSubscription) and readers for topics whose type is only known at run time.

#include <dds/dds.h>

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/runtime/entity.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/type_registry.hpp"

namespace ethoarena::runtime {

struct EndpointInfo {
  std::string topic;
  std::string type;
  bool writer = false;
  QosSpec qos;
  dds_guid_t participant{};
};

struct TopicSummary {
  std::string topic;
  std::string type;
  int writers = 0;
  int readers = 0;
  std::optional<QosSpec> writer_qos;  ///< of the first writer seen
};

/// Collects remote endpoints for `window` (discovery has no "done"; callers choose the window).
/// Endpoints of `participant` itself are left out. `stop_early` (optional) ends the wait once it
/// returns true for what was found so far.
[[nodiscard]] std::vector<EndpointInfo> discover_endpoints(
    const Participant& participant, std::chrono::nanoseconds window,
    const std::function<bool(const std::vector<EndpointInfo>&)>& stop_early = {});
/// Groups endpoints per topic, sorted by name.
[[nodiscard]] std::vector<TopicSummary> summarize(const std::vector<EndpointInfo>& endpoints);

/// One sample of a topic read without compile-time knowledge of its type.
struct GenericSample {
  bool valid = true;                   ///< false: an instance-state change only
  std::optional<nlohmann::json> json;  ///< when the type is in the registry
  std::vector<unsigned char> cdr;      ///< serialized form (always, for known and unknown types)
  dds_sample_info_t info{};
};

/// Reads any topic a writer announced: a typed reader when the type is in `registry`, else a reader
/// on the discovered type (dds_find_topic + dds_takecdr) that yields the serialized bytes.
/// The reader's QoS follows the writer's (reliability, durability, liveliness), so it always
/// matches.
class GenericReader {
 public:
  /// Throws Error(kMiddleware) if no writer of `topic` shows up within `timeout`.
  GenericReader(const Participant& participant, const std::string& topic,
                const TypeRegistry& registry, std::chrono::nanoseconds timeout);
  ~GenericReader();
  GenericReader(const GenericReader&) = delete;
  GenericReader& operator=(const GenericReader&) = delete;

  [[nodiscard]] const std::string& type_name() const noexcept { return type_name_; }
  [[nodiscard]] bool known_type() const noexcept { return known_ != nullptr; }
  [[nodiscard]] const QosSpec& qos() const noexcept { return qos_; }
  [[nodiscard]] std::vector<GenericSample> take(std::size_t max = 64);
  bool wait_for_data(std::chrono::nanoseconds timeout) const;

 private:
  struct DescriptorDeleter {
    void operator()(dds_topic_descriptor_t* d) const noexcept;
  };
  void resolve_type(const Participant& participant, dds_builtintopic_endpoint_t* endpoint,
                    std::chrono::steady_clock::time_point deadline);

  std::string topic_name_;
  std::string type_name_;
  const RegisteredType* known_ = nullptr;
  std::unique_ptr<dds_topic_descriptor_t, DescriptorDeleter> discovered_;
  QosSpec qos_;
  Entity topic_;
  Entity reader_;
};

}  // namespace ethoarena::runtime
