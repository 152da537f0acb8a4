#pragma once
/// @file
/// A transition function from an FLL linguistic rule base file (core/five): the rule base's input
/// variables become the automaton inputs it reads, its single output the conclusion. Observations
/// outside a variable's universe are clamped to it (a distance of 9 m reads as "far").

#include <filesystem>
#include <memory>
#include <string>

#include "ethoarena/automaton/transition_function.hpp"

namespace ethoarena::automaton {

class FiveTransition;

/// Loads and compiles `file`. Throws ethoarena::Error naming the file (and line where known) for
/// unreadable files, FLL errors (unknown terms, …) or a rule base that does not have exactly one
/// output variable.
[[nodiscard]] std::shared_ptr<const TransitionFunction> load_five_transition(
    const std::filesystem::path& file);

/// The output variable's name of a transition loaded by load_five_transition (empty otherwise).
[[nodiscard]] std::string output_name(const TransitionFunction& f);
/// Where the output variable is declared (file:line), for messages.
[[nodiscard]] SourceLocation output_location(const TransitionFunction& f);

}  // namespace ethoarena::automaton
