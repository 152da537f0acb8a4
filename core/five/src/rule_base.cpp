#include "ethoarena/five/rule_base.hpp"

#include <cmath>

#include "ethoarena/common/error.hpp"
#include "fmt/format.h"

namespace ethoarena::five {

RuleBase::RuleBase(std::vector<VagueEnvironment> antecedents,
                   std::optional<VagueEnvironment> consequent)
    : antecedents_(std::move(antecedents)), consequent_(std::move(consequent)) {
  if (antecedents_.empty()) {
    throw Error(ErrorCategory::kValidation, "rule base: at least one antecedent dimension needed");
  }
}

void RuleBase::check_rule(std::span<const double> a, double b) const {
  if (a.size() != dims()) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("rule has {} antecedents, the rule base {}", a.size(), dims()));
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isnan(a[i]) && !antecedents_[i].universe().contains(a[i])) {
      throw Error(
          ErrorCategory::kNumeric,
          fmt::format("antecedent {} = {} is outside its universe [{}, {}]", i + 1, a[i],
                      antecedents_[i].universe().front(), antecedents_[i].universe().back()));
    }
  }
  if (consequent_) {
    if (!consequent_->universe().contains(b)) {
      throw Error(ErrorCategory::kNumeric,
                  fmt::format("consequent {} is outside its universe [{}, {}]", b,
                              consequent_->universe().front(), consequent_->universe().back()));
    }
  } else if (!std::isfinite(b)) {
    throw Error(ErrorCategory::kNumeric, fmt::format("consequent {} is not finite", b));
  }
}

std::size_t RuleBase::add_rule(std::span<const double> antecedents, double consequent) {
  check_rule(antecedents, consequent);
  values_.insert(values_.end(), antecedents.begin(), antecedents.end());
  consequents_.push_back(consequent);
  return consequents_.size() - 1;
}

void RuleBase::set_consequent(std::size_t k, double consequent) {
  if (k >= size()) throw Error(ErrorCategory::kValidation, fmt::format("no rule {}", k));
  check_rule(antecedents(k), consequent);
  consequents_[k] = consequent;
}

void RuleBase::remove_rule(std::size_t k) {
  if (k >= size()) throw Error(ErrorCategory::kValidation, fmt::format("no rule {}", k));
  const auto first = values_.begin() + static_cast<std::ptrdiff_t>(k * dims());
  values_.erase(first, first + static_cast<std::ptrdiff_t>(dims()));
  consequents_.erase(consequents_.begin() + static_cast<std::ptrdiff_t>(k));
}

void RuleBase::set_lambda(double lambda) {
  if (!(lambda > 0) || !std::isfinite(lambda)) {
    throw Error(ErrorCategory::kValidation, fmt::format("lambda must be > 0 (got {})", lambda));
  }
  lambda_ = lambda;
}

void RuleBase::check_observation(std::span<const double> x) const {
  if (x.size() != dims()) {
    throw Error(
        ErrorCategory::kValidation,
        fmt::format("observation has {} values, the rule base {} antecedents", x.size(), dims()));
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::isnan(x[i])) continue;
    if (!antecedents_[i].universe().contains(x[i])) {
      throw Error(
          ErrorCategory::kNumeric,
          fmt::format("observation {} = {} is outside its universe [{}, {}]", i + 1, x[i],
                      antecedents_[i].universe().front(), antecedents_[i].universe().back()));
    }
  }
}

}  // namespace ethoarena::five
