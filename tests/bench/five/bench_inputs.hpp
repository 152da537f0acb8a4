#pragma once
// Inputs shared by five_bench and friq_bench's cart-pole rows: random observations inside a rule
// base's universes (fixed seed 42) and a benchmark loop that cycles through them.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include "ethoarena/five/rule_base.hpp"

namespace ethoarena::five::bench_inputs {

inline std::vector<std::vector<double>> Observations(const RuleBase& rb, std::size_t n) {
  std::mt19937_64 rng(42);
  std::vector<std::vector<double>> xs(n, std::vector<double>(rb.dims()));
  for (auto& x : xs) {
    for (std::size_t i = 0; i < rb.dims(); ++i) {
      const auto& u = rb.antecedent_ve(i).universe();
      x[i] = std::uniform_real_distribution<double>(u.front(), u.back())(rng);
    }
  }
  return xs;
}

template <class F>
inline void Loop(benchmark::State& st, const std::vector<std::vector<double>>& xs, F&& f) {
  std::size_t i = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(f(xs[i++ % xs.size()]));
}

}  // namespace ethoarena::five::bench_inputs
