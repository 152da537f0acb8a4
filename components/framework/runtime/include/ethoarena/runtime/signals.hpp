#pragma once
/// @file
/// Clean stop on SIGINT/SIGTERM without global state: the constructor blocks both signals in the
/// calling thread (construct it first in main, before DDS starts its threads, so they inherit the
/// mask), and a watcher thread reads them from a signalfd and calls `on_signal(signo)`.

#include <signal.h>

#include <functional>
#include <memory>
#include <thread>

namespace ethoarena::runtime {

class SignalWatcher {
 public:
  explicit SignalWatcher(std::function<void(int)> on_signal);
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

  /// Replaces the callback (thread-safe with respect to delivery).
  void set_callback(std::function<void(int)> on_signal);
  /// The first signal received, or 0.
  [[nodiscard]] int received() const noexcept;

 private:
  struct State;
  std::shared_ptr<State> state_;
  sigset_t previous_mask_{};
  std::thread thread_;
};

}  // namespace ethoarena::runtime
