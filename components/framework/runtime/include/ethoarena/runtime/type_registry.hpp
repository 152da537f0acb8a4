#pragma once
/// @file
/// Types known to tools (`ethoarena topic echo`): DDS type name → descriptor and a JSON printer.
/// Each area adds its IDL types with `add<T>(to_json)`; `with_runtime_types()` holds the runtime's.

#include <dds/dds.h>

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ethoarena/runtime/topic.hpp"

namespace ethoarena::runtime {

struct RegisteredType {
  std::string type_name;  ///< as in DCPSPublication, e.g. "ethoarena::runtime::Heartbeat"
  const dds_topic_descriptor_t* descriptor = nullptr;
  std::function<nlohmann::json(const void* sample)> to_json;
};

class TypeRegistry {
 public:
  template <class T>
  void add(std::function<nlohmann::json(const T&)> to_json) {
    const dds_topic_descriptor_t& d = TopicType<T>::descriptor();
    add(RegisteredType{d.m_typename, &d, [fn = std::move(to_json)](const void* p) {
                         return fn(*static_cast<const T*>(p));
                       }});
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

/// A registry holding the runtime's types (heartbeat, clock).
[[nodiscard]] TypeRegistry with_runtime_types();

/// Lower-case hex of `bytes`, grouped in 4-byte words ("00010000 2a000000 …"), at most `max` bytes.
[[nodiscard]] std::string hex_dump(const unsigned char* bytes, std::size_t size,
                                   std::size_t max = 256);

}  // namespace ethoarena::runtime
