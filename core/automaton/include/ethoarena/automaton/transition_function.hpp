#pragma once
/// @file
/// What the automaton needs from a rule base: the names of its inputs (with the place in the file
/// where each is declared, for error messages) and a way to conclude one value from them.
/// core/five's FLL rule bases are adapted to this in five_transition.hpp; tests may use lambdas.

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ethoarena/common/error.hpp"

namespace ethoarena::automaton {

/// One input of a transition function, named as in its rule-base file.
struct InputRef {
  std::string name;
  SourceLocation where;  ///< where the rule base declares it (file:line)
};

/// A state-transition rule base: conclusion = f(inputs). Evaluation must be const and thread-safe
/// for concurrent calls on different automata (the sweep runs one automaton per thread).
class TransitionFunction {
 public:
  virtual ~TransitionFunction() = default;
  /// Inputs in the order `evaluate` expects them.
  [[nodiscard]] virtual const std::vector<InputRef>& inputs() const = 0;
  /// The conclusion; NaN means "no valid conclusion" (the automaton then keeps the previous value).
  [[nodiscard]] virtual double evaluate(std::span<const double> x) const = 0;
  /// Where the rule base came from (a file name), for messages.
  [[nodiscard]] virtual const std::string& source() const = 0;
};

/// A transition function from a callable, for tests and for hand-written symptom rules.
class LambdaTransition final : public TransitionFunction {
 public:
  using Function = std::function<double(std::span<const double>)>;
  LambdaTransition(std::string source, std::vector<InputRef> inputs, Function f)
      : source_(std::move(source)), inputs_(std::move(inputs)), f_(std::move(f)) {}
  [[nodiscard]] const std::vector<InputRef>& inputs() const override { return inputs_; }
  [[nodiscard]] double evaluate(std::span<const double> x) const override { return f_(x); }
  [[nodiscard]] const std::string& source() const override { return source_; }

 private:
  std::string source_;
  std::vector<InputRef> inputs_;
  Function f_;
};

}  // namespace ethoarena::automaton
