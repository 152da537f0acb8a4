#pragma once
/// @file
/// The topics of ethoarena-ping / ethoarena-pong (idl/demo/demo.idl), the component-to-component
/// latency tool that the runtime's integration tests also use.

#include "demo.h"  // idlc output
#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/type_registry.hpp"

namespace ethoarena::demo_dds {

using Ping = ethoarena_demo_Ping;
using DemoState = ethoarena_demo_DemoState;

namespace topics {
using runtime::preset;
using runtime::TopicKind;
using runtime::TopicSpec;
/// ping → pong and back: reliable keep-last 1 volatile (the frame preset: replaceable data).
inline constexpr TopicSpec<Ping> ping{"ethoarena/demo/ping", preset(TopicKind::kFrame)};
inline constexpr TopicSpec<Ping> pong{"ethoarena/demo/pong", preset(TopicKind::kFrame)};
/// Keyed transient-local state, for late-joiner checks.
inline constexpr TopicSpec<DemoState> state{"ethoarena/demo/state", preset(TopicKind::kState)};
}  // namespace topics

/// Adds Ping and DemoState to a registry (`ethoarena topic echo`).
void add_demo_types(runtime::TypeRegistry& registry);

}  // namespace ethoarena::demo_dds

ETHOARENA_TOPIC_TYPE(ethoarena_demo_Ping);
ETHOARENA_TOPIC_TYPE(ethoarena_demo_DemoState);
