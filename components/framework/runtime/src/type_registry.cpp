#include "ethoarena/runtime/type_registry.hpp"

#include <fmt/format.h>

#include "ethoarena/runtime/lifecycle.hpp"
#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::runtime {

TypeRegistry with_runtime_types() {
  TypeRegistry r;
  r.add<Heartbeat>([](const Heartbeat& h) {
    return nlohmann::json{{"name", h.name},
                          {"ns", h.ns},
                          {"state", std::string(to_string(static_cast<LifecycleState>(h.state)))},
                          {"rate_hz", h.rate_hz},
                          {"measured_rate_hz", h.measured_rate_hz},
                          {"period_s", h.period_s},
                          {"last_error", h.last_error},
                          {"seq", h.seq},
                          {"stamp_ns", h.stamp_ns},
                          {"pid", h.pid},
                          {"host", h.host}};
  });
  r.add<ClockTick>([](const ClockTick& t) {
    return nlohmann::json{
        {"seq", t.seq}, {"sim_time_ns", t.sim_time_ns}, {"dt_ns", t.dt_ns}, {"last", t.last}};
  });
  r.add<ClockAck>([](const ClockAck& a) {
    return nlohmann::json{{"participant", a.participant}, {"seq", a.seq}};
  });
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
