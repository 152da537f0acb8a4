#pragma once
/// @file
/// FRIQ hyperparameters by name, from the command line (`ethoarena friq train --alpha 0.2 …`) or
/// a problem file. A problem file has one `key value` (or `key = value`) per line; `#` starts a
/// comment. Keys (docs/friq.md, "Hyperparameters"):
///   alpha, gamma                      learning rate and discount
///   epsilon, epsilon_decay, epsilon_min   exploration: start, factor per episode, floor
///   pos_boundary, neg_boundary        insert a rule when Qdiff > pos or < neg
///   final_tolerance                   stop criterion: max |q change| in an episode below this
///   reward_threshold                  stop / reduction: total reward above this
///   max_steps                         episode limit (TimeLimit)
///   max_episodes                      episode cap of a construction run
///   bootstrap_terminal                true (the reference) or false (target r on termination)
///   initial_q                         q of the initial corner rules (the reference: 0)
///   seed, weight_threshold, update (reference | gradient)
/// Errors throw ethoarena::Error: kValidation naming the key and the accepted values; from a file
/// kParse/kValidation with file:line:col.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/problem.hpp"

namespace ethoarena::friq {

/// The accepted keys, in the order above.
[[nodiscard]] const std::vector<std::string>& hyperparameter_names();

/// Sets one hyperparameter. `epsilon` sets both options.epsilon (what runs) and
/// parameters.epsilon. Throws ethoarena::Error (kValidation) for an unknown key or a bad value.
void set_hyperparameter(LearningParameters& parameters, LearnerOptions& options,
                        std::string_view key, std::string_view value);

/// Applies every line of a problem file (read with a 1 MiB limit). Errors name file:line:col.
void load_hyperparameters(const std::filesystem::path& file, LearningParameters& parameters,
                          LearnerOptions& options);
/// As load_hyperparameters, from text; `file` names the source in errors.
void parse_hyperparameters(std::string_view text, std::string_view file,
                           LearningParameters& parameters, LearnerOptions& options);

}  // namespace ethoarena::friq
