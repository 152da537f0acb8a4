#include "ethoarena/demo_dds/topics.hpp"

namespace ethoarena::demo_dds {

void add_demo_types(runtime::TypeRegistry& registry) {
  registry.add<Ping>([](const Ping& p) {
    return nlohmann::json{
        {"seq", p.seq}, {"sent_ns", p.sent_ns}, {"payload_bytes", p.payload._length}};
  });
  registry.add<DemoState>([](const DemoState& s) {
    return nlohmann::json{{"id", s.id}, {"value", s.value}, {"source", s.source}};
  });
}

}  // namespace ethoarena::demo_dds
