#include "ethoarena/friq/q_function.hpp"

#include <fmt/format.h>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/universe.hpp"
#include "ethoarena/five/vague_environment.hpp"
#include "ethoarena/friq/problem.hpp"

namespace ethoarena::friq {

namespace {

five::VagueEnvironment vague_environment_of(const Dimension& dim) {
  return five::VagueEnvironment::constant(five::Universe::from_points(dim.universe), dim.steepness);
}

}  // namespace

QModel make_q_model(const Problem& problem, const RuleBase& rules, QOptions options) {
  if (rules.antecedent_count() != problem.antecedent_count()) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("rule base has {} antecedents, {} needs {}", rules.antecedent_count(),
                            problem.name, problem.antecedent_count()));
  }
  std::vector<five::VagueEnvironment> states;
  for (const auto& dim : problem.states)
    states.push_back(vague_environment_of(dim));
  QModelOptions model_options;
  if (!options.cache) model_options.weight_cache_bytes = 0;
  QModel model(std::move(states), vague_environment_of(problem.action), problem.action.values,
               model_options);
  const std::size_t m = problem.state_count();
  for (std::size_t k = 0; k < rules.size(); ++k) {
    const auto a = rules.antecedents(k);
    model.add_rule(a.first(m), a[m], rules.q(k));
  }
  return model;
}

RuleBase rules_of(const QModel& model) {
  const std::size_t m = model.state_dims();
  RuleBase rules(m + 1);
  std::vector<double> row(m + 1);
  for (std::size_t k = 0; k < model.size(); ++k) {
    const auto s = model.state_of(k);
    std::copy(s.begin(), s.end(), row.begin());
    row[m] = model.action_of(k);
    rules.append(row, model.q(k));
  }
  return rules;
}

}  // namespace ethoarena::friq
