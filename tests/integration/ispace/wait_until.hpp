#pragma once
// Waiting for a condition with a deadline, driven by readiness of the descriptors involved (no
// sleeps).
#include <poll.h>

#include <chrono>
#include <initializer_list>
#include <vector>

#include "ethoarena/ispace_io/fd.hpp"

namespace ethoarena::ispace_io::testing {

/// Calls `step` until it returns true or `timeout` passes; between calls waits up to `tick` for any
/// of `fds` (negative entries are ignored) to become readable.
template <typename Step>
bool wait_until(Step step, std::initializer_list<int> fds,
                std::chrono::milliseconds timeout = std::chrono::seconds(5),
                std::chrono::milliseconds tick = std::chrono::milliseconds(10)) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    if (step()) return true;
    if (Clock::now() >= deadline) return false;
    std::vector<pollfd> p;
    for (const int fd : fds) {
      if (fd >= 0) p.push_back({.fd = fd, .events = POLLIN, .revents = 0});
    }
    (void)::poll(p.data(), p.size(), static_cast<int>(tick.count()));
  }
}

}  // namespace ethoarena::ispace_io::testing
