#include "ethoarena/five/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "conclusion.hpp"

namespace ethoarena::five::reference {

std::vector<double> rule_distances(const RuleBase& rb, std::span<const double> x, Alignment how) {
  rb.check_observation(x);
  std::vector<double> rd(rb.size());
  std::vector<double> d(rb.dims());
  for (std::size_t k = 0; k < rb.size(); ++k) {
    const auto a = rb.antecedents(k);
    for (std::size_t i = 0; i < rb.dims(); ++i)
      d[i] = rb.antecedent_ve(i).distance(a[i], x[i], how);
    rd[k] = detail::combine_dimension_distances(d);
  }
  return rd;
}

std::vector<double> weights_from_distances(std::span<const double> rd, double lambda) {
  std::vector<double> w(rd.size());
  detail::weights_from_distances(rd, lambda, w);
  return w;
}

double conclude(const RuleBase& rb, std::span<const double> x, Alignment how) {
  const auto rd = rule_distances(rb, x, how);
  return detail::conclude_from_distances(rb, rd);
}

std::vector<double> weights(const RuleBase& rb, std::span<const double> x, Alignment how) {
  const auto rd = rule_distances(rb, x, how);
  return weights_from_distances(rd, rb.lambda());
}

}  // namespace ethoarena::five::reference
