#include "ethoarena/runtime/lifecycle.hpp"

#include <gtest/gtest.h>

#include "ethoarena/common/error.hpp"

namespace ethoarena::runtime {
namespace {
using S = LifecycleState;
using T = Transition;

TEST(Lifecycle, NormalRun) {
  Lifecycle l;
  EXPECT_EQ(l.state(), S::kUnconfigured);
  EXPECT_EQ(l.apply(T::kConfigure), S::kInactive);
  EXPECT_EQ(l.apply(T::kActivate), S::kActive);
  EXPECT_EQ(l.apply(T::kDeactivate), S::kInactive);
  EXPECT_EQ(l.apply(T::kActivate), S::kActive);
  EXPECT_EQ(l.apply(T::kDeactivate), S::kInactive);
  EXPECT_EQ(l.apply(T::kShutdown), S::kFinalized);
}

TEST(Lifecycle, ErrorFromAnyLiveStateThenShutdownOrRecover) {
  for (const auto path : {std::vector<T>{}, {T::kConfigure}, {T::kConfigure, T::kActivate}}) {
    Lifecycle l;
    for (const T t : path)
      l.apply(t);
    EXPECT_EQ(l.apply(T::kError), S::kError);
    Lifecycle copy = l;
    EXPECT_EQ(copy.apply(T::kRecover), S::kUnconfigured);
    EXPECT_EQ(l.apply(T::kShutdown), S::kFinalized);
  }
}

TEST(Lifecycle, IllegalTransitionsThrowAndKeepState) {
  Lifecycle l;
  EXPECT_THROW(l.apply(T::kActivate), Error);
  EXPECT_EQ(l.state(), S::kUnconfigured);
  l.apply(T::kConfigure);
  l.apply(T::kActivate);
  EXPECT_THROW(l.apply(T::kShutdown), Error);  // deactivate first
  EXPECT_THROW(l.apply(T::kConfigure), Error);
  EXPECT_THROW(l.apply(T::kRecover), Error);
  EXPECT_EQ(l.state(), S::kActive);
}

TEST(Lifecycle, FinalizedIsTerminal) {
  Lifecycle l;
  l.apply(T::kShutdown);
  for (const T t :
       {T::kConfigure, T::kActivate, T::kDeactivate, T::kShutdown, T::kError, T::kRecover}) {
    EXPECT_FALSE(Lifecycle::allowed(S::kFinalized, t)) << to_string(t);
  }
}

TEST(Lifecycle, Names) {
  EXPECT_EQ(to_string(S::kActive), "active");
  EXPECT_EQ(to_string(S::kFinalized), "finalized");
  EXPECT_EQ(to_string(T::kDeactivate), "deactivate");
}

}  // namespace
}  // namespace ethoarena::runtime
