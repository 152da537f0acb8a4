#pragma once
// The example's topic contract: name, type and QoS in one constant both sides use.
#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "hello.h"  // idlc output of hello.idl

ETHOARENA_TOPIC_TYPE(hello_Greeting);

namespace hello {
inline constexpr ethoarena::runtime::TopicSpec<hello_Greeting> greeting{
    "hello/greeting", ethoarena::runtime::preset(ethoarena::runtime::TopicKind::kState)};
}
