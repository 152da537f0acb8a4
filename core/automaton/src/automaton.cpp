#include "ethoarena/automaton/automaton.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace ethoarena::automaton {
namespace {

constexpr std::string_view kNowSuffix = "_now";

Error validation(const SourceLocation& where, const std::string& message) {
  return Error(ErrorCategory::kValidation, where, message);
}

}  // namespace

std::size_t Automaton::add_input(const std::string& name, double initial) {
  if (input_lookup_.contains(name) || state_lookup_.contains(name)) {
    throw Error(ErrorCategory::kValidation, fmt::format("duplicate automaton variable '{}'", name));
  }
  compiled_ = false;
  input_lookup_.emplace(name, input_names_.size());
  input_names_.push_back(name);
  inputs_.push_back(initial);
  return input_names_.size() - 1;
}

void Automaton::add_state(StateSpec spec, std::shared_ptr<const TransitionFunction> transition) {
  if (input_lookup_.contains(spec.name) || state_lookup_.contains(spec.name)) {
    throw validation(spec.where, fmt::format("duplicate automaton variable '{}'", spec.name));
  }
  if (!transition)
    throw validation(spec.where, fmt::format("state '{}' has no rule base", spec.name));
  if (!(spec.initial >= 0.0 && spec.initial <= 1.0)) {
    throw validation(spec.where,
                     fmt::format("initial value of '{}' must lie in [0, 1]", spec.name));
  }
  if (!(spec.speed > 0.0) || !std::isfinite(spec.speed)) {
    throw validation(spec.where, fmt::format("speed of '{}' must be positive", spec.name));
  }
  compiled_ = false;
  state_lookup_.emplace(spec.name, state_defs_.size());
  state_names_.push_back(spec.name);
  state_defs_.push_back(State{std::move(spec), std::move(transition), {}});
}

void Automaton::add_alias(const std::string& alias, const std::string& target,
                          SourceLocation where) {
  if (aliases_.contains(alias)) throw validation(where, fmt::format("duplicate alias '{}'", alias));
  compiled_ = false;
  aliases_.emplace(alias, Alias{target, std::move(where)});
}

Automaton::Binding Automaton::resolve(const InputRef& ref, const std::string& file) const {
  std::string name = ref.name;
  if (const auto a = aliases_.find(name); a != aliases_.end()) name = a->second.target;
  if (const auto i = input_lookup_.find(name); i != input_lookup_.end()) {
    return {Source::kInput, i->second};
  }
  if (const auto s = state_lookup_.find(name); s != state_lookup_.end()) {
    return {Source::kPrevious, s->second};
  }
  if (name.size() > kNowSuffix.size() && name.ends_with(kNowSuffix)) {
    const auto base = name.substr(0, name.size() - kNowSuffix.size());
    if (const auto s = state_lookup_.find(base); s != state_lookup_.end()) {
      return {Source::kCurrent, s->second};
    }
  }
  SourceLocation where = ref.where;
  if (where.file.empty()) where.file = file;
  throw validation(where,
                   fmt::format("rule base refers to unknown variable '{}'{}", ref.name,
                               name == ref.name ? "" : fmt::format(" (alias of '{}')", name)));
}

void Automaton::compile() {
  compiled_ = false;
  for (auto& state : state_defs_) {
    state.bindings.clear();
    for (const auto& ref : state.transition->inputs()) {
      state.bindings.push_back(resolve(ref, state.transition->source()));
    }
  }
  // Depth-first topological order over the *_now edges; colour 1 = on the stack (cycle).
  const std::size_t n = state_defs_.size();
  std::vector<int> colour(n, 0);
  std::vector<std::size_t> order;
  std::vector<std::size_t> stack;
  std::function<void(std::size_t)> visit = [&](std::size_t s) {
    if (colour[s] == 2) return;
    if (colour[s] == 1) {
      std::string cycle;
      const auto from = std::find(stack.begin(), stack.end(), s);
      for (auto it = from; it != stack.end(); ++it) {
        cycle +=
            fmt::format("{} ({}) -> ", state_names_[*it], state_defs_[*it].transition->source());
      }
      cycle += state_names_[s];
      throw validation(state_defs_[s].spec.where,
                       fmt::format("cycle between rule bases through current-step inputs: {}; "
                                   "feed back through the previous state instead",
                                   cycle));
    }
    colour[s] = 1;
    stack.push_back(s);
    for (const auto& b : state_defs_[s].bindings) {
      if (b.source == Source::kCurrent) visit(b.index);
    }
    stack.pop_back();
    colour[s] = 2;
    order.push_back(s);
  };
  for (std::size_t s = 0; s < n; ++s)
    visit(s);
  order_ = std::move(order);
  compiled_ = true;
  trace_ = Trace(state_names_);
  reset();
}

std::size_t Automaton::input_index(std::string_view name) const {
  if (const auto i = input_lookup_.find(std::string(name)); i != input_lookup_.end())
    return i->second;
  throw Error(ErrorCategory::kValidation, fmt::format("unknown automaton input '{}'", name));
}

std::size_t Automaton::state_index(std::string_view name) const {
  if (const auto i = state_lookup_.find(std::string(name)); i != state_lookup_.end())
    return i->second;
  throw Error(ErrorCategory::kValidation, fmt::format("unknown automaton state '{}'", name));
}

void Automaton::reset() {
  states_.resize(state_defs_.size());
  for (std::size_t s = 0; s < state_defs_.size(); ++s)
    states_[s] = state_defs_[s].spec.initial;
  previous_ = states_;
  time_ = 0.0;
  trace_.clear();
}

void Automaton::set_state(std::size_t index, double value) {
  states_.at(index) = std::clamp(value, 0.0, 1.0);
}

void Automaton::enable_trace(bool on) {
  tracing_ = on;
}

void Automaton::step(double dt) {
  if (!compiled_) {
    throw Error(ErrorCategory::kRuntime, "automaton stepped before a successful compile()");
  }
  previous_ = states_;
  for (const std::size_t s : order_) {
    const State& def = state_defs_[s];
    scratch_.resize(def.bindings.size());
    for (std::size_t k = 0; k < def.bindings.size(); ++k) {
      const Binding& b = def.bindings[k];
      scratch_[k] = b.source == Source::kInput      ? inputs_[b.index]
                    : b.source == Source::kPrevious ? previous_[b.index]
                                                    : states_[b.index];
    }
    const double y = def.transition->evaluate(scratch_);
    if (!std::isfinite(y)) continue;  // no valid conclusion: hold the state
    const double prev = previous_[s];
    const double next = def.spec.mode == UpdateMode::kLevel
                            ? prev + std::min(1.0, def.spec.speed * dt) * (y - prev)
                            : prev + def.spec.speed * dt * std::clamp(y, -1.0, 1.0);
    states_[s] = std::clamp(next, 0.0, 1.0);
  }
  time_ += dt;
  if (tracing_) trace_.append(time_, states_);
}

}  // namespace ethoarena::automaton
