#pragma once
/// @file
/// The component lifecycle (ROS 2 managed nodes / OpenRTM):
///   unconfigured --configure--> inactive --activate--> active --deactivate--> inactive
///   inactive|unconfigured --shutdown--> finalized;   any --error--> error --recover-->
///   unconfigured error --shutdown--> finalized.
/// A pure state machine (no DDS) so it can be tested on its own.

#include <cstdint>
#include <string_view>

namespace ethoarena::runtime {

enum class LifecycleState : std::uint8_t {
  kUnconfigured = 0,
  kInactive = 1,
  kActive = 2,
  kFinalized = 3,
  kError = 4,
};

enum class Transition : std::uint8_t {
  kConfigure,
  kActivate,
  kDeactivate,
  kShutdown,
  kError,
  kRecover
};

[[nodiscard]] std::string_view to_string(LifecycleState state) noexcept;
[[nodiscard]] std::string_view to_string(Transition transition) noexcept;

class Lifecycle {
 public:
  [[nodiscard]] LifecycleState state() const noexcept { return state_; }
  /// The state `transition` leads to from `from`, or false if it is not allowed.
  [[nodiscard]] static bool allowed(LifecycleState from, Transition transition,
                                    LifecycleState* to = nullptr) noexcept;
  /// Applies a transition; throws Error(kRuntime) "cannot <t> from <state>" when not allowed.
  LifecycleState apply(Transition transition);

 private:
  LifecycleState state_ = LifecycleState::kUnconfigured;
};

}  // namespace ethoarena::runtime
