#pragma once
/// @file
/// The FRI fuzzy automaton of dissertation 5.3: a vector of named state variables in [0, 1], one
/// transition rule base per state variable, evaluated once per step in a defined order.
///
/// Name resolution of a rule base's inputs (after aliases):
///  - an input declared with `add_input` (an observation or a secondary parameter) → its value now;
///  - `X` where X is a state variable → X's value at the end of the *previous* step (the feedback
///    loop of Fig. 26; any cycles are allowed through it);
///  - `X_now` where X is a state variable → X's value computed *this* step (hierarchical rule
///  bases,
///    e.g. DogGreetsOwner feeding DogGoesToOwner). These edges must form a DAG; a cycle is reported
///    at `compile()` naming the rule-base files involved.
/// Unknown names are reported at `compile()` with the file and line where the rule base declares
/// them.
///
/// Update modes: `kLevel` moves the state towards the conclusion with a first-order lag
/// (s += min(1, speed·dt)·(y − s)); `kRate` reads the conclusion as a signed rate in [−1, 1]
/// ("Increasing"/"Decreasing" of dissertation Example 1: s += speed·dt·y). Both clamp to [0, 1].

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ethoarena/automaton/trace.hpp"
#include "ethoarena/automaton/transition_function.hpp"
#include "ethoarena/common/error.hpp"

namespace ethoarena::automaton {

enum class UpdateMode { kLevel, kRate };

struct StateSpec {
  std::string name;
  double initial = 0.0;
  UpdateMode mode = UpdateMode::kLevel;
  double speed = 1.0;    ///< kLevel: 1/time constant [1/s]; kRate: full-scale change per second
  SourceLocation where;  ///< where the state was declared (model file), for messages
};

class Automaton {
 public:
  /// Declares an observation or parameter input; returns its index. Names must be unique.
  std::size_t add_input(const std::string& name, double initial = 0.0);
  /// Declares a state variable with its transition rule base.
  void add_state(StateSpec spec, std::shared_ptr<const TransitionFunction> transition);
  /// `alias` in a rule base reads `target` (which is resolved like any input name).
  void add_alias(const std::string& alias, const std::string& target, SourceLocation where = {});

  /// Resolves names, orders the evaluation and resets the states. Throws ethoarena::Error; after a
  /// throw the automaton stays uncompiled and `step` refuses to run.
  void compile();
  [[nodiscard]] bool compiled() const noexcept { return compiled_; }

  [[nodiscard]] std::size_t input_index(std::string_view name) const;
  [[nodiscard]] std::size_t state_index(std::string_view name) const;
  void set_input(std::size_t index, double value) { inputs_.at(index) = value; }
  [[nodiscard]] double input(std::size_t index) const { return inputs_.at(index); }
  [[nodiscard]] const std::vector<std::string>& input_names() const noexcept {
    return input_names_;
  }

  /// One step: evaluates every state's rule base in order and applies the update rule.
  void step(double dt);
  /// States back to their initial values; clears the trace.
  void reset();

  [[nodiscard]] double state(std::size_t index) const { return states_.at(index); }
  [[nodiscard]] std::span<const double> states() const noexcept { return states_; }
  void set_state(std::size_t index, double value);
  [[nodiscard]] const std::vector<std::string>& state_names() const noexcept {
    return state_names_;
  }
  /// The transition rule base of a state (by index, as state_index gives it).
  [[nodiscard]] const TransitionFunction& transition(std::size_t index) const {
    return *state_defs_.at(index).transition;
  }
  /// State indices in evaluation order.
  [[nodiscard]] const std::vector<std::size_t>& order() const noexcept { return order_; }

  /// Records every state after every step (off by default).
  void enable_trace(bool on);
  [[nodiscard]] const Trace& trace() const noexcept { return trace_; }

 private:
  enum class Source { kInput, kPrevious, kCurrent };
  struct Binding {
    Source source;
    std::size_t index;
  };
  struct State {
    StateSpec spec;
    std::shared_ptr<const TransitionFunction> transition;
    std::vector<Binding> bindings;
  };
  [[nodiscard]] Binding resolve(const InputRef& ref, const std::string& file) const;

  std::vector<std::string> input_names_;
  std::vector<double> inputs_;
  std::unordered_map<std::string, std::size_t> input_lookup_;
  std::vector<State> state_defs_;
  std::vector<std::string> state_names_;
  std::unordered_map<std::string, std::size_t> state_lookup_;
  struct Alias {
    std::string target;
    SourceLocation where;
  };
  std::unordered_map<std::string, Alias> aliases_;
  std::vector<std::size_t> order_;
  std::vector<double> states_;
  std::vector<double> previous_;
  std::vector<double> scratch_;
  bool compiled_ = false;
  bool tracing_ = false;
  double time_ = 0.0;
  Trace trace_;
};

}  // namespace ethoarena::automaton
