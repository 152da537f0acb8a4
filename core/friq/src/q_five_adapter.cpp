// QBackend::kFive: the learner's QApproximator on core/five's five::QModel.
#include <fmt/format.h>

#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/problem.hpp"
#include "ethoarena/friq/q_function.hpp"

#ifdef ETHOARENA_FRIQ_HAS_FIVE
#include "ethoarena/five/q_model.hpp"
#include "ethoarena/five/universe.hpp"
#include "ethoarena/five/vague_environment.hpp"
#endif

namespace ethoarena::friq {

#ifdef ETHOARENA_FRIQ_HAS_FIVE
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
    const auto k = model_.find_rule(antecedents.first(states_), antecedents[states_]);
    return k ? *k : model_.size();
  }
  void append(std::span<const double> antecedents, double q) override {
    model_.add_rule(antecedents.first(states_), antecedents[states_], q);
  }
  double evaluate(std::span<const double> state, std::size_t action) override {
    return model_.evaluate(state, actions_.at(action));
  }
  double evaluate_point(std::span<const double> point) override {
    return model_.evaluate(point.first(states_), point[states_]);
  }
  std::size_t best_action(std::span<const double> state, double& value) override {
    values_.resize(actions_.size());
    model_.action_values(state, values_);
    std::size_t best = 0;
    double best_value = std::nan("");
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
    model_.weights(state, actions_.at(action), out);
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
  five::QModel model_;
  std::size_t states_;
  std::vector<double> actions_;
  std::vector<double> values_;
};

}  // namespace

std::unique_ptr<QApproximator> make_five_model(const Problem& problem, const RuleBase& rules,
                                               bool cache) {
  return std::make_unique<FiveModel>(problem, rules, cache);
}
#else
std::unique_ptr<QApproximator> make_five_model(const Problem&, const RuleBase&, bool) {
  throw Error(ErrorCategory::kValidation,
              "the FIVE backend needs core/five (ethoarena_five) in this build");
}
#endif

}  // namespace ethoarena::friq
