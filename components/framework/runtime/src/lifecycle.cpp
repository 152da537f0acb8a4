#include "ethoarena/runtime/lifecycle.hpp"

#include <fmt/format.h>

#include "ethoarena/common/error.hpp"

namespace ethoarena::runtime {

std::string_view to_string(LifecycleState state) noexcept {
  switch (state) {
    case LifecycleState::kUnconfigured:
      return "unconfigured";
    case LifecycleState::kInactive:
      return "inactive";
    case LifecycleState::kActive:
      return "active";
    case LifecycleState::kFinalized:
      return "finalized";
    case LifecycleState::kError:
      return "error";
  }
  return "unknown";
}

std::string_view to_string(Transition transition) noexcept {
  switch (transition) {
    case Transition::kConfigure:
      return "configure";
    case Transition::kActivate:
      return "activate";
    case Transition::kDeactivate:
      return "deactivate";
    case Transition::kShutdown:
      return "shutdown";
    case Transition::kError:
      return "error";
    case Transition::kRecover:
      return "recover";
  }
  return "unknown";
}

bool Lifecycle::allowed(LifecycleState from, Transition transition, LifecycleState* to) noexcept {
  using S = LifecycleState;
  using T = Transition;
  S next = from;
  bool ok = false;
  switch (transition) {
    case T::kConfigure:
      ok = from == S::kUnconfigured;
      next = S::kInactive;
      break;
    case T::kActivate:
      ok = from == S::kInactive;
      next = S::kActive;
      break;
    case T::kDeactivate:
      ok = from == S::kActive;
      next = S::kInactive;
      break;
    case T::kShutdown:
      ok = from == S::kUnconfigured || from == S::kInactive || from == S::kError;
      next = S::kFinalized;
      break;
    case T::kError:
      ok = from != S::kFinalized;
      next = S::kError;
      break;
    case T::kRecover:
      ok = from == S::kError;
      next = S::kUnconfigured;
      break;
  }
  if (ok && to != nullptr) *to = next;
  return ok;
}

LifecycleState Lifecycle::apply(Transition transition) {
  LifecycleState next{};
  if (!allowed(state_, transition, &next)) {
    throw Error(ErrorCategory::kRuntime, fmt::format("lifecycle: cannot {} from state {}",
                                                     to_string(transition), to_string(state_)));
  }
  state_ = next;
  return state_;
}

}  // namespace ethoarena::runtime
