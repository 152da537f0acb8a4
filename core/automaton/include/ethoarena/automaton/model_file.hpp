#pragma once
/// @file
/// A model file: the list of an automaton's state variables with their rule bases, update modes and
/// aliases, one statement per line (`#` comments), paths relative to the file:
///     state <Name> <rule base file> level|rate <speed> [initial <v>]
///     alias <name used in a rule base> <automaton variable>
/// A scene may allow statements of its own (the SST's `secondary`); they are handed back in file
/// order, unparsed, with their location. Every scene's model (scenes/*/ *.model) is read here.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/automaton/automaton.hpp"
#include "ethoarena/automaton/transition_function.hpp"
#include "ethoarena/common/error.hpp"

namespace ethoarena::automaton {

/// A statement the caller declared (first word one of its keywords), split into words.
struct ModelStatement {
  std::vector<std::string> words;
  SourceLocation where;
};

struct ModelFile {
  struct StateEntry {
    StateSpec spec;
    std::shared_ptr<const TransitionFunction> rule;
  };
  struct AliasEntry {
    std::string alias;
    std::string target;
    SourceLocation where;
  };
  std::filesystem::path file;
  std::vector<StateEntry> states;
  std::vector<AliasEntry> aliases;
  std::vector<ModelStatement> extra;  ///< statements with the caller's keywords, in file order
};

/// Longest model file accepted (bytes).
inline constexpr std::uintmax_t kMaxModelFileBytes = 1 << 20;

/// Reads `file` and loads every state's rule base (load_five_transition). `extra_keywords` are the
/// first words the caller handles itself. Throws ethoarena::Error with file:line for unreadable
/// files, unknown statements, bad numbers, and FLL errors of the rule bases.
[[nodiscard]] ModelFile read_model_file(const std::filesystem::path& file,
                                        const std::vector<std::string_view>& extra_keywords = {});

/// Adds the aliases and the states of `model` to `a` (not compiled). Each state's rule base must
/// conclude the state itself (or an alias of it), so a file cannot silently drive the wrong state;
/// otherwise throws kValidation at the output variable's file:line.
void install(ModelFile model, Automaton& a);

}  // namespace ethoarena::automaton
