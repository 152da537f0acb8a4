#pragma once
/// @file
/// Builds FRIQ's action-value model Q(s, a) (friq::QModel, q_model.hpp) for a Problem: one
/// constant-scaling VE per state dimension and the action, the problem's action list; and reads
/// its rules back in the learner's form.

#include "ethoarena/friq/q_model.hpp"
#include "ethoarena/friq/rule_base.hpp"

namespace ethoarena::friq {

struct Problem;

struct QOptions {
  bool cache = true;  ///< QModel's per-state weight cache (results are identical without it)
};

/// A QModel of `rules` for `problem`. Throws ethoarena::Error (kValidation) when the rule
/// base has the wrong number of antecedents, (kNumeric) for an antecedent outside its universe.
[[nodiscard]] QModel make_q_model(const Problem& problem, const RuleBase& rules,
                                  QOptions options = {});
/// The model's rules (antecedents then q, rule order kept).
[[nodiscard]] RuleBase rules_of(const QModel& model);

}  // namespace ethoarena::friq
