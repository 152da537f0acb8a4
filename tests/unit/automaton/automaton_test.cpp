#include "ethoarena/automaton/automaton.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace ethoarena::automaton {
namespace {

std::shared_ptr<const TransitionFunction> rule(std::vector<std::string> inputs,
                                               LambdaTransition::Function f,
                                               std::string file = "test.fll") {
  std::vector<InputRef> refs;
  int line = 1;
  for (auto& n : inputs)
    refs.push_back({std::move(n), SourceLocation{file, line++, 0}});
  return std::make_shared<LambdaTransition>(file, std::move(refs), std::move(f));
}

TEST(Automaton, LevelStateFollowsConclusionWithLag) {
  Automaton a;
  const auto in = a.add_input("Stimulus");
  a.add_state({.name = "Mood", .initial = 0.0, .mode = UpdateMode::kLevel, .speed = 2.0},
              rule({"Stimulus"}, [](auto x) { return x[0]; }));
  a.compile();
  a.set_input(in, 1.0);
  a.step(0.1);
  EXPECT_NEAR(a.state(0), 0.2, 1e-12);
  for (int i = 0; i < 100; ++i)
    a.step(0.1);
  EXPECT_NEAR(a.state(0), 1.0, 1e-9);
}

TEST(Automaton, RateStateIntegratesAndClamps) {
  Automaton a;
  a.add_state({.name = "Miss", .initial = 0.5, .mode = UpdateMode::kRate, .speed = 0.1},
              rule({"Miss"}, [](auto) { return 1.0; }));
  a.compile();
  a.step(1.0);
  EXPECT_NEAR(a.state(0), 0.6, 1e-12);
  for (int i = 0; i < 20; ++i)
    a.step(1.0);
  EXPECT_DOUBLE_EQ(a.state(0), 1.0);
}

TEST(Automaton, PlainStateNameReadsThePreviousStep) {
  // B copies A; with the feedback semantics B lags A by one step.
  Automaton a;
  a.add_state({.name = "A", .initial = 0.0, .speed = 1e9}, rule({"A"}, [](auto) { return 1.0; }));
  a.add_state({.name = "B", .initial = 0.0, .speed = 1e9},
              rule({"A"}, [](auto x) { return x[0]; }));
  a.compile();
  a.step(1.0);
  EXPECT_DOUBLE_EQ(a.state(0), 1.0);
  EXPECT_DOUBLE_EQ(a.state(1), 0.0);
  a.step(1.0);
  EXPECT_DOUBLE_EQ(a.state(1), 1.0);
}

TEST(Automaton, NowSuffixReadsThisStepAndOrdersTheHierarchy) {
  // Declared in the "wrong" order on purpose: B needs A_now, so A must be evaluated first.
  Automaton a;
  a.add_state({.name = "B", .initial = 0.0, .speed = 1e9},
              rule({"A_now"}, [](auto x) { return x[0]; }));
  a.add_state({.name = "A", .initial = 0.0, .speed = 1e9}, rule({"A"}, [](auto) { return 1.0; }));
  a.compile();
  ASSERT_EQ(a.order().size(), 2u);
  EXPECT_EQ(a.state_names()[a.order()[0]], "A");
  a.step(1.0);
  EXPECT_DOUBLE_EQ(a.state(a.state_index("B")), 1.0);
}

TEST(Automaton, AliasesResolveToInputsAndStates) {
  Automaton a;
  const auto in = a.add_input("OwnerInTheRoom");
  a.add_alias("oir", "OwnerInTheRoom");
  a.add_state({.name = "X", .speed = 1e9}, rule({"oir"}, [](auto x) { return x[0]; }));
  a.compile();
  a.set_input(in, 0.75);
  a.step(0.1);
  EXPECT_DOUBLE_EQ(a.state(0), 0.75);
}

TEST(Automaton, CycleThroughCurrentStepInputsIsRejectedAtCompile) {
  Automaton a;
  a.add_state({.name = "A"}, rule(
                                 {"B_now"}, [](auto x) { return x[0]; }, "a.fll"));
  a.add_state({.name = "B"}, rule(
                                 {"A_now"}, [](auto x) { return x[0]; }, "b.fll"));
  try {
    a.compile();
    FAIL() << "expected a cycle error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a.fll"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(a.compiled());
  EXPECT_THROW(a.step(0.1), Error);
}

TEST(Automaton, CycleThroughPreviousStateIsAllowed) {
  Automaton a;
  a.add_state({.name = "A"}, rule({"B"}, [](auto x) { return x[0]; }));
  a.add_state({.name = "B"}, rule({"A"}, [](auto x) { return x[0]; }));
  EXPECT_NO_THROW(a.compile());
}

TEST(Automaton, UnknownInputNamesFileAndLine) {
  Automaton a;
  a.add_input("Known");
  a.add_state({.name = "S"}, rule(
                                 {"Known", "Unknwon"}, [](auto) { return 0.0; }, "rules/S.fll"));
  try {
    a.compile();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where()->file, "rules/S.fll");
    EXPECT_EQ(e.where()->line, 2);
    EXPECT_NE(e.detail().find("Unknwon"), std::string::npos);
  }
}

TEST(Automaton, NanConclusionHoldsTheState) {
  Automaton a;
  a.add_state({.name = "S", .initial = 0.4}, rule({"S"}, [](auto) { return std::nan(""); }));
  a.compile();
  a.step(0.1);
  EXPECT_DOUBLE_EQ(a.state(0), 0.4);
}

TEST(Automaton, TraceRecordsEveryStateEveryStep) {
  Automaton a;
  a.add_state({.name = "A", .speed = 1.0}, rule({"A"}, [](auto) { return 1.0; }));
  a.add_state({.name = "B", .speed = 1.0}, rule({"B"}, [](auto) { return 0.5; }));
  a.compile();
  a.enable_trace(true);
  for (int i = 0; i < 5; ++i)
    a.step(0.1);
  const Trace& t = a.trace();
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t.names(), (std::vector<std::string>{"A", "B"}));
  EXPECT_NEAR(t.time(4), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(t.at(4)[0], a.state(0));
  EXPECT_EQ(t.series(1).size(), 5u);
}

TEST(Automaton, RejectsDuplicatesAndBadSpecs) {
  Automaton a;
  a.add_input("X");
  EXPECT_THROW(a.add_input("X"), Error);
  EXPECT_THROW(a.add_state({.name = "X"}, rule({"X"}, [](auto) { return 0.0; })), Error);
  EXPECT_THROW(a.add_state({.name = "Y", .initial = 1.5}, rule({"X"}, [](auto) { return 0.0; })),
               Error);
  EXPECT_THROW(a.add_state({.name = "Z"}, nullptr), Error);
}

}  // namespace
}  // namespace ethoarena::automaton
