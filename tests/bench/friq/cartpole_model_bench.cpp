// Benchmarks of the FRIQ cart-pole model (moved from five_bench with friq::QModel; same names, same
// inputs, so results compare with earlier five_bench runs): greedy best action on the full
// 2268-rule grid (reference path, QModel cold / per-rule rows / baseline kernel / cached), and
// FIVE's reference path and Reasoner on the reference 182-rule base. Part of friq_bench.
#include <benchmark/benchmark.h>

#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../five/bench_inputs.hpp"
#include "ethoarena/five/bench.hpp"
#include "ethoarena/five/reasoner.hpp"
#include "ethoarena/five/reference.hpp"
#include "ethoarena/five/rule_table.hpp"
#include "ethoarena/friq/presets.hpp"

namespace five = ethoarena::five;
namespace friq = ethoarena::friq;
namespace presets = ethoarena::friq::presets;

namespace {

using five::bench_inputs::Loop;
using five::bench_inputs::Observations;

// The consequents of the benchmark table (`ethoarena five bench`): uniform in [-1000, 1000).
std::vector<double> RandomQ(std::size_t n, unsigned seed) {
  return five::bench::random_q(n, seed);
}

const std::vector<double> kState = {0, -1, -0.1571, -1};

void BestActionReference(benchmark::State& st) {
  const auto rb = presets::cartpole_full_grid_rule_base(RandomQ(2268, 1));
  const auto acts = presets::cartpole_actions();
  for (auto _ : st) {
    std::size_t best = 0;
    double bq = -std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < acts.size(); ++v) {
      const double x[] = {kState[0], kState[1], kState[2], kState[3], acts[v]};
      const double y = five::reference::conclude(rb, x);
      if (y > bq) {
        bq = y;
        best = v;
      }
    }
    benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(BestActionReference)->Unit(benchmark::kMicrosecond)->Iterations(3);

// Best action on the full grid without the weight cache; `o` picks the path measured.
void RunBestActionCold(benchmark::State& st, friq::QModelOptions o) {
  o.weight_cache_bytes = 0;
  const auto q = presets::cartpole_full_grid(RandomQ(2268, 1), o);
  for (auto _ : st)
    benchmark::DoNotOptimize(q.best_action(kState));
}

void BestActionQModelCold(benchmark::State& st) {
  RunBestActionCold(st, {});
}
BENCHMARK(BestActionQModelCold)->Unit(benchmark::kMicrosecond);

void BestActionQModelColdPerRuleRows(benchmark::State& st) {
  friq::QModelOptions o;
  o.group_weights = false;
  RunBestActionCold(st, o);
}
BENCHMARK(BestActionQModelColdPerRuleRows)->Unit(benchmark::kMicrosecond);

void BestActionQModelColdBaselineKernel(benchmark::State& st) {
  friq::QModelOptions o;
  o.kernel = five::Kernel::kBaseline;
  RunBestActionCold(st, o);
}
BENCHMARK(BestActionQModelColdBaselineKernel)->Unit(benchmark::kMicrosecond);

void BestActionQModelCachedState(benchmark::State& st) {
  const auto q = presets::cartpole_full_grid(RandomQ(2268, 1));
  for (auto _ : st)
    benchmark::DoNotOptimize(q.best_action(kState));
}
BENCHMARK(BestActionQModelCachedState)->Unit(benchmark::kMicrosecond);

// The FRIQ learning case: the state repeats but a q changes between calls (weights stay cached,
// the 21 weighted sums are recomputed).
void BestActionQModelCachedWeightsQChanged(benchmark::State& st) {
  auto q = presets::cartpole_full_grid(RandomQ(2268, 1));
  double v = 0;
  for (auto _ : st) {
    q.set_q(17, v += 1e-3);
    benchmark::DoNotOptimize(q.best_action(kState));
  }
}
BENCHMARK(BestActionQModelCachedWeightsQChanged)->Unit(benchmark::kMicrosecond);

// The 182-rule base of the reference FRIQ run (tests/data/five), 5 antecedents.
five::RuleBase Cartpole182() {
  const auto t = five::load_rule_table(std::string(ETHOARENA_TEST_DATA_DIR) +
                                       "/five/cartpole_58ep_rulebase.txt");
  auto ves = presets::cartpole_state_ves();
  ves.push_back(presets::cartpole_action_ve());
  five::RuleBase rb(ves);
  five::add_rules(rb, t);
  return rb;
}

void Conclusion182x5Reference(benchmark::State& st) {
  const auto rb = Cartpole182();
  Loop(st, Observations(rb, 64), [&](const auto& x) { return five::reference::conclude(rb, x); });
}
BENCHMARK(Conclusion182x5Reference);
void Conclusion182x5Reasoner(benchmark::State& st) {
  const auto rb = Cartpole182();
  const five::Reasoner r(rb);
  Loop(st, Observations(rb, 64), [&](const auto& x) { return r.conclude(x); });
}
BENCHMARK(Conclusion182x5Reasoner);
}  // namespace
