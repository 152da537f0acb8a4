#pragma once
/// @file
/// Types known to tools: DDS type name → descriptor, JSON printer (`ethoarena topic echo`) and
/// JSON reader (`ethoarena topic pub`), both from the type's one JsonFields table. Each area adds
/// its IDL types with `add<T>(JsonFields<T>)`; `with_runtime_types()` holds the runtime's.

#include <dds/dds.h>

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "ethoarena/runtime/json_fields.hpp"
#include "ethoarena/runtime/topic.hpp"

namespace ethoarena::runtime {

struct RegisteredType {
  std::string type_name;  ///< as in DCPSPublication, e.g. "ethoarena::runtime::Heartbeat"
  const dds_topic_descriptor_t* descriptor = nullptr;
  std::function<nlohmann::json(const void* sample)> to_json;
  /// Fills a zeroed sample from JSON (strict: every field, no other key); Error (parse) naming the
  /// field. What it allocated is freed with the sample (DynamicSample) also when it throws.
  std::function<void(const nlohmann::json& j, void* sample)> from_json;
};

/// A heap sample of a type known only by its descriptor, zeroed, freed with its contents.
class DynamicSample {
 public:
  explicit DynamicSample(const dds_topic_descriptor_t& descriptor);
  ~DynamicSample();
  DynamicSample(const DynamicSample&) = delete;
  DynamicSample& operator=(const DynamicSample&) = delete;
  DynamicSample(DynamicSample&& other) noexcept
      : descriptor_(other.descriptor_), data_(std::exchange(other.data_, nullptr)) {}
  DynamicSample& operator=(DynamicSample&&) = delete;

  [[nodiscard]] void* get() noexcept { return data_; }
  [[nodiscard]] const void* get() const noexcept { return data_; }
  [[nodiscard]] const dds_topic_descriptor_t& descriptor() const noexcept { return *descriptor_; }

 private:
  const dds_topic_descriptor_t* descriptor_;
  void* data_;
};

class TypeRegistry {
 public:
  template <class T>
  void add(JsonFields<T> fields) {
    const dds_topic_descriptor_t& d = TopicType<T>::descriptor();
    auto shared = std::make_shared<const JsonFields<T>>(std::move(fields));
    add(RegisteredType{
        d.m_typename, &d,
        [shared](const void* p) { return shared->to_json(*static_cast<const T*>(p)); },
        [shared](const nlohmann::json& j, void* p) { shared->from_json(j, *static_cast<T*>(p)); }});
  }
  void add(RegisteredType type) { types_[type.type_name] = std::move(type); }
  [[nodiscard]] const RegisteredType* find(const std::string& type_name) const {
    const auto it = types_.find(type_name);
    return it == types_.end() ? nullptr : &it->second;
  }
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : types_)
      out.push_back(k);
    return out;
  }

 private:
  std::map<std::string, RegisteredType> types_;
};

/// The sample `j` describes (RegisteredType::from_json); Error (parse) naming the bad field.
[[nodiscard]] DynamicSample sample_from_json(const RegisteredType& type, const nlohmann::json& j);

/// A registry holding the runtime's types (heartbeat, clock).
[[nodiscard]] TypeRegistry with_runtime_types();

/// Lower-case hex of `bytes`, grouped in 4-byte words ("00010000 2a000000 …"), at most `max` bytes.
[[nodiscard]] std::string hex_dump(const unsigned char* bytes, std::size_t size,
                                   std::size_t max = 256);

}  // namespace ethoarena::runtime
