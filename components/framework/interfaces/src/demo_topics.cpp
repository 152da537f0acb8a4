#include "ethoarena/demo_dds/topics.hpp"

namespace ethoarena::demo_dds {

void add_demo_types(runtime::TypeRegistry& registry) {
  registry.add(runtime::JsonFields<Ping>{}
                   .value("seq", &Ping::seq)
                   .value("sent_ns", &Ping::sent_ns)
                   .byte_count("payload_bytes", &Ping::payload, std::uint32_t{16} << 20));
  registry.add(runtime::JsonFields<DemoState>{}
                   .value("id", &DemoState::id)
                   .value("value", &DemoState::value)
                   .value("source", &DemoState::source));
}

}  // namespace ethoarena::demo_dds
