#pragma once
/// @file
/// FRIQ's action-value model Q(s, a) is core/five's five::QModel, used directly (no wrapper
/// interface; docs/friq.md, "The Q model", says why it lives in core/five). This header builds it
/// for a Problem (one constant-scaling VE per state dimension and the action, the problem's
/// action list) and reads its rules back in the learner's form.

#include "ethoarena/five/q_model.hpp"
#include "ethoarena/friq/rule_base.hpp"

namespace ethoarena::friq {

struct Problem;

struct QOptions {
  bool cache = true;  ///< QModel's per-state weight cache (results are identical without it)
};

/// A five::QModel of `rules` for `problem`. Throws ethoarena::Error (kValidation) when the rule
/// base has the wrong number of antecedents, (kNumeric) for an antecedent outside its universe.
[[nodiscard]] five::QModel make_q_model(const Problem& problem, const RuleBase& rules,
                                        QOptions options = {});
/// The model's rules (antecedents then q, rule order kept).
[[nodiscard]] RuleBase rules_of(const five::QModel& model);

}  // namespace ethoarena::friq
