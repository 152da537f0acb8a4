#pragma once
/// @file
/// A learned FRIQ rule base as a behaviour component the automaton loads (docs/friq.md, "Learned
/// behaviour components"). FRIQ's rules are Q rules, "IF s1 is S1 … AND a is A THEN Q = q"; a
/// behaviour component concludes a level from the state. The conversion: every point of the state
/// grid (the product of the dimensions' grid values) gets a policy rule whose consequent is the
/// greedy action of the (reduced) rule base there; then, rule by rule, an antecedent the policy
/// does not depend on becomes "don't care" (rules it then covers are merged into it), and every
/// rule the others already imply is dropped — each step kept only if the FIVE conclusion of the
/// result still lies nearest to the greedy level at every grid point. What remains is short and
/// agrees with the learned policy at every grid point. The FLL's inputs are the state
/// dimensions (named as the automaton's variables), each grid value a Triangle term named by the
/// grid's linguistic label (cores at the grid values, feet at the neighbours), with FRIQ's
/// universe and constant scaling as `#five:` settings so that FIVE measures distances exactly as
/// the learner did; the output is the action dimension with one Constant term per level. FIVE
/// interpolates between the policy rules, so the level varies smoothly between them.

#include <filesystem>
#include <string>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/five/linguistic.hpp"
#include "ethoarena/friq/problem.hpp"
#include "ethoarena/friq/rule_base.hpp"

namespace ethoarena::behaviours {

/// Largest state grid policy_rule_base converts (points = product of the grid sizes).
inline constexpr std::size_t kMaxPolicyPoints = 4096;

/// The policy rule base of `rules` for `problem` (see the file comment). Throws ethoarena::Error
/// (kValidation) for an empty rule base or a grid of more than kMaxPolicyPoints points.
[[nodiscard]] five::LinguisticRuleBase policy_rule_base(const friq::Problem& problem,
                                                        const friq::RuleBase& rules);
/// The policy as readable rules, one a line:
/// `IF OwnerToDogDistance is Far AND … THEN DogGoesToOwner is Full`.
[[nodiscard]] std::string readable_rules(const five::LinguisticRuleBase& policy);
/// The FLL text: a comment header naming the source, then five::to_fll.
[[nodiscard]] std::string policy_fll(const five::LinguisticRuleBase& policy,
                                     const std::string& source);
/// The principle of operation as an SVG picture: the component's level (the FLL's conclusion)
/// over the last two state dimensions, one panel per grid value of the first (a policy with two
/// inputs has one panel), the policy rules marked with their level's label. Needs 2 or 3 inputs
/// (kValidation otherwise).
[[nodiscard]] std::string policy_svg(const five::LinguisticRuleBase& policy);

/// The registered problem whose antecedent names (state dimensions then the action) are the
/// columns of `header` (the first line of a rulebase.csv without its `q`). Throws
/// ethoarena::Error (kValidation) naming the columns when none or several match.
[[nodiscard]] friq::Problem problem_for_columns(const std::string& header);
/// The first line of `path` (at most 4 KiB read; kIo when unreadable).
[[nodiscard]] std::string first_line(const std::filesystem::path& path);

}  // namespace ethoarena::behaviours
