#pragma once
/// @file
/// ethoarena-pong: answers every Ping on "ethoarena/demo/ping" with the same sample on
/// "ethoarena/demo/pong", from a listener (on Cyclone's receive thread, like `ddsperf pong`).

#include <memory>

#include "ethoarena/runtime/component.hpp"

namespace ethoarena::pong {

/// A new pong component (run it with runtime::run_component).
[[nodiscard]] std::unique_ptr<runtime::Component> make_pong_component();
/// Its name, description and default rate.
[[nodiscard]] runtime::ComponentInfo pong_info();

}  // namespace ethoarena::pong
