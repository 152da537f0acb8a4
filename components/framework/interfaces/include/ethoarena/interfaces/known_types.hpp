#pragma once
/// @file
/// Every DDS type tools know (`ethoarena topic echo|pub|hz`): the runtime's (heartbeat, clock), the
/// SST's (world, poses, dog, devices, observer), the Intelligent Space's (vision stats, robot
/// status, tracked bodies) and the latency tool's (ping, demo state), each with its JSON fields.

#include "ethoarena/runtime/type_registry.hpp"

namespace ethoarena::interfaces {

[[nodiscard]] runtime::TypeRegistry known_types();

}  // namespace ethoarena::interfaces
