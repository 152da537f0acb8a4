#pragma once
// Random FIVE rule bases for property tests: uniform and arbitrary universes, triangle partitions,
// NaN (don't care) antecedents, singleton or VE consequents, optionally Inf scaling.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "ethoarena/five/rule_base.hpp"

namespace ethoarena::five::testing {

struct RandomSpec {
  std::size_t dims = 3;
  std::size_t rules = 20;
  bool uniform = true;
  bool consequent_ve = false;
  bool infinite = false;  ///< allow vertical flanks (Inf scaling)
  double nan_rate = 0.2;
  std::size_t points = 101;
};

inline Universe random_universe(std::mt19937_64& rng, bool uniform, std::size_t n) {
  std::uniform_real_distribution<double> lo(-10, 0);
  std::uniform_real_distribution<double> width(0.5, 20);
  const double a = lo(rng);
  const double b = a + width(rng);
  if (uniform) return Universe::linspace(a, b, n);
  std::uniform_real_distribution<double> gap(0.1, 1.0);
  std::vector<double> p{a};
  for (std::size_t i = 1; i < n; ++i)
    p.push_back(p.back() + gap(rng));
  return Universe::from_points(std::move(p));
}

inline VagueEnvironment random_ve(std::mt19937_64& rng, Universe u, bool infinite) {
  std::uniform_int_distribution<int> nsets(1, 5);
  std::uniform_real_distribution<double> pos(u.front(), u.back());
  std::uniform_real_distribution<double> slope(0.0, 3.0);
  std::bernoulli_distribution vertical(infinite ? 0.2 : 0.0);
  std::vector<ScalingPoint> psc;
  const int k = nsets(rng);
  for (int i = 0; i < k; ++i) {
    const double inf = std::numeric_limits<double>::infinity();
    psc.push_back({pos(rng), vertical(rng) ? inf : slope(rng), slope(rng)});
  }
  return VagueEnvironment::from_points(std::move(u), psc);
}

inline RuleBase random_rule_base(std::mt19937_64& rng, const RandomSpec& spec) {
  std::vector<VagueEnvironment> ves;
  for (std::size_t i = 0; i < spec.dims; ++i) {
    ves.push_back(random_ve(rng, random_universe(rng, spec.uniform, spec.points), spec.infinite));
  }
  std::optional<VagueEnvironment> cve;
  if (spec.consequent_ve) {
    cve = random_ve(rng, random_universe(rng, spec.uniform, spec.points), false);
  }
  RuleBase rb(ves, cve);
  std::bernoulli_distribution nan(spec.nan_rate);
  std::uniform_real_distribution<double> q(-100, 100);
  std::vector<double> a(spec.dims);
  for (std::size_t r = 0; r < spec.rules; ++r) {
    for (std::size_t i = 0; i < spec.dims; ++i) {
      const auto& u = ves[i].universe();
      std::uniform_real_distribution<double> x(u.front(), u.back());
      a[i] = nan(rng) ? std::numeric_limits<double>::quiet_NaN() : x(rng);
    }
    double b = q(rng);
    if (cve) {
      std::uniform_real_distribution<double> x(cve->universe().front(), cve->universe().back());
      b = x(rng);
    }
    rb.add_rule(a, b);
  }
  return rb;
}

/// An observation: random, NaN in some dimensions, or exactly a rule's antecedents.
inline std::vector<double> random_observation(std::mt19937_64& rng, const RuleBase& rb) {
  std::vector<double> x(rb.dims());
  std::uniform_int_distribution<int> kind(0, 5);
  const int k = kind(rng);
  if (k == 0 && !rb.empty()) {
    std::uniform_int_distribution<std::size_t> pick(0, rb.size() - 1);
    const auto a = rb.antecedents(pick(rng));
    x.assign(a.begin(), a.end());
    return x;
  }
  for (std::size_t i = 0; i < rb.dims(); ++i) {
    const auto& u = rb.antecedent_ve(i).universe();
    std::uniform_real_distribution<double> d(u.front(), u.back());
    x[i] = (k == 1 && i == 0) ? std::numeric_limits<double>::quiet_NaN() : d(rng);
    if (k == 2) {  // exact tie between two universe points
      std::uniform_int_distribution<std::size_t> j(0, u.size() - 2);
      const std::size_t jj = j(rng);
      x[i] = (u[jj] + u[jj + 1]) / 2;
    }
  }
  return x;
}

}  // namespace ethoarena::five::testing
