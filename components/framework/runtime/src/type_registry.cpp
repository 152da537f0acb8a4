#include "ethoarena/runtime/type_registry.hpp"

#include <fmt/format.h>

#include <cstring>

#include "ethoarena/runtime/lifecycle.hpp"
#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::runtime {

DynamicSample::DynamicSample(const dds_topic_descriptor_t& descriptor)
    : descriptor_(&descriptor), data_(dds_alloc(descriptor.m_size)) {
  std::memset(data_, 0, descriptor.m_size);
}

DynamicSample::~DynamicSample() {
  if (data_ != nullptr) dds_sample_free(data_, descriptor_, DDS_FREE_ALL);
}

DynamicSample sample_from_json(const RegisteredType& type, const nlohmann::json& j) {
  DynamicSample sample(*type.descriptor);
  type.from_json(j, sample.get());
  return sample;
}

TypeRegistry with_runtime_types() {
  TypeRegistry r;
  std::vector<std::string> states;
  for (std::uint8_t s = 0; s <= static_cast<std::uint8_t>(LifecycleState::kError); ++s)
    states.emplace_back(to_string(static_cast<LifecycleState>(s)));
  r.add(JsonFields<Heartbeat>{}
            .value("name", &Heartbeat::name)
            .value("ns", &Heartbeat::ns)
            .names("state", &Heartbeat::state, states)
            .value("rate_hz", &Heartbeat::rate_hz)
            .value("measured_rate_hz", &Heartbeat::measured_rate_hz)
            .value("period_s", &Heartbeat::period_s)
            .value("last_error", &Heartbeat::last_error)
            .value("seq", &Heartbeat::seq)
            .value("stamp_ns", &Heartbeat::stamp_ns)
            .value("pid", &Heartbeat::pid)
            .value("host", &Heartbeat::host));
  r.add(JsonFields<ClockTick>{}
            .value("seq", &ClockTick::seq)
            .value("sim_time_ns", &ClockTick::sim_time_ns)
            .value("dt_ns", &ClockTick::dt_ns)
            .value("last", &ClockTick::last));
  r.add(JsonFields<ClockAck>{}
            .value("participant", &ClockAck::participant)
            .value("seq", &ClockAck::seq));
  return r;
}

std::string hex_dump(const unsigned char* bytes, std::size_t size, std::size_t max) {
  std::string out;
  const std::size_t n = std::min(size, max);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && i % 4 == 0) out += ' ';
    out += fmt::format("{:02x}", bytes[i]);
  }
  if (size > max) out += fmt::format(" … (+{} bytes)", size - max);
  return out;
}

}  // namespace ethoarena::runtime
