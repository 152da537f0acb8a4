#pragma once
/// @file
/// ethoarena-ping: sends Ping samples to ethoarena-pong and measures one-way latency (round trip /
/// 2). At --rate R it sends one ping per execute step; with `--param back_to_back=true` it sends the
/// next ping as soon as the previous pong arrives (like `ddsperf ping` without a rate). After
/// `count` answers it prints median/p99 and exits 0; exit 1 if it stopped earlier.

#include <memory>

#include "ethoarena/runtime/component.hpp"

namespace ethoarena::ping {

/// A new ping component (run it with runtime::run_component).
[[nodiscard]] std::unique_ptr<runtime::Component> make_ping_component();
/// Its name, description and default rate.
[[nodiscard]] runtime::ComponentInfo ping_info();

}  // namespace ethoarena::ping
