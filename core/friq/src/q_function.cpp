// The learner's QApproximator on core/five's five::QModel.
#include "ethoarena/friq/q_function.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "ethoarena/five/q_model.hpp"
#include "ethoarena/five/universe.hpp"
#include "ethoarena/five/vague_environment.hpp"
#include "ethoarena/friq/problem.hpp"

namespace ethoarena::friq {

namespace {

five::VagueEnvironment vague_environment_of(const Dimension& dim) {
  return five::VagueEnvironment::constant(five::Universe::from_points(dim.universe), dim.steepness);
}

five::QModel make_model(const Problem& problem, bool cache) {
  std::vector<five::VagueEnvironment> states;
  for (const auto& dim : problem.states)
    states.push_back(vague_environment_of(dim));
  five::QModelOptions options;
  if (!cache) options.weight_cache_bytes = 0;
  return five::QModel(std::move(states), vague_environment_of(problem.action),
                      problem.action.values, options);
}

class FiveModel final : public QApproximator {
 public:
  FiveModel(const Problem& problem, const RuleBase& rules, bool cache)
      : model_(make_model(problem, cache)),
        states_(problem.state_count()),
        actions_(problem.action.values) {
    for (std::size_t k = 0; k < rules.size(); ++k)
      append(rules.antecedents(k), rules.q(k));
  }

  std::size_t size() const override { return model_.size(); }
  double q(std::size_t k) const override { return model_.q(k); }
  void set_q(std::size_t k, double q) override { model_.set_q(k, q); }
  std::size_t find(std::span<const double> antecedents) const override {
    check_point(antecedents);
    const auto k = model_.find_rule(antecedents.first(states_), antecedents[states_]);
    return k ? *k : model_.size();
  }
  void append(std::span<const double> antecedents, double q) override {
    check_point(antecedents);
    model_.add_rule(antecedents.first(states_), antecedents[states_], q);
  }
  double evaluate(std::span<const double> state, std::size_t action) override {
    return model_.evaluate(state, action_value(action));
  }
  double evaluate_point(std::span<const double> point) override {
    check_point(point);
    return model_.evaluate(point.first(states_), point[states_]);
  }
  std::size_t best_action(std::span<const double> state, double& value) override {
    values_.resize(actions_.size());
    model_.action_values(state, values_);
    std::size_t best = 0;
    double best_value = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t v = 0; v < values_.size(); ++v) {
      if (!std::isnan(values_[v]) && (std::isnan(best_value) || values_[v] > best_value)) {
        best_value = values_[v];
        best = v;
      }
    }
    value = best_value;
    return best;
  }
  void weights(std::span<const double> state, std::size_t action,
               std::vector<double>& out) override {
    out.resize(model_.size());
    model_.weights(state, action_value(action), out);
  }
  void significant_weights(std::span<const double> state, std::size_t action, double threshold,
                           std::vector<std::pair<std::size_t, double>>& out) override {
    model_.significant_weights(state, action_value(action), threshold, out);
  }
  RuleBase rules() const override {
    RuleBase rules(states_ + 1);
    std::vector<double> row(states_ + 1);
    for (std::size_t k = 0; k < model_.size(); ++k) {
      const auto s = model_.state_of(k);
      std::copy(s.begin(), s.end(), row.begin());
      row[states_] = model_.action_of(k);
      rules.append(row, model_.q(k));
    }
    return rules;
  }

 private:
  double action_value(std::size_t action) const {
    if (action >= actions_.size()) {
      throw Error(
          ErrorCategory::kValidation,
          fmt::format("action index {} out of range ({} actions)", action, actions_.size()));
    }
    return actions_[action];
  }
  void check_point(std::span<const double> point) const {
    if (point.size() != states_ + 1) {
      throw Error(ErrorCategory::kValidation,
                  fmt::format("point has {} values, the model {}", point.size(), states_ + 1));
    }
  }

  five::QModel model_;
  std::size_t states_;
  std::vector<double> actions_;
  std::vector<double> values_;
};

}  // namespace

std::unique_ptr<QApproximator> make_q_model(const Problem& problem, const RuleBase& rules,
                                            QOptions options) {
  if (rules.antecedent_count() != problem.antecedent_count()) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("rule base has {} antecedents, {} needs {}", rules.antecedent_count(),
                            problem.name, problem.antecedent_count()));
  }
  return std::make_unique<FiveModel>(problem, rules, options.cache);
}

}  // namespace ethoarena::friq
