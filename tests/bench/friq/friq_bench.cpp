// FRIQ-learning speed: the full 58-episode cart-pole construction (33,002 steps) on core/five's
// QModel with its per-state weight cache and without it, plus one greedy best-action selection on
// the 182-rule base (cold and cached) and one reduction. Run: build/bin/friq_bench (see
// docs/perf.md).
#include <benchmark/benchmark.h>

#include <limits>

#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/reduction.hpp"

namespace {

using namespace ethoarena::friq;

void construct(benchmark::State& state, QOptions q) {
  const Problem problem = make_problem("cartpole");
  std::size_t steps = 0;
  for (auto _ : state) {
    LearnerOptions options;
    options.q = q;
    FriqLearner learner(problem, options);
    const ConstructionResult result = learner.construct();
    if (result.episodes.size() != 58 || result.rules.size() != 182) {
      state.SkipWithError("construction did not reproduce the reference (58 episodes, 182 rules)");
      return;
    }
    steps += result.total_steps;
    benchmark::DoNotOptimize(result.rules);
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void BM_Construction58Cached(benchmark::State& state) {
  construct(state, {.cache = true});
}
void BM_Construction58Uncached(benchmark::State& state) {
  construct(state, {.cache = false});
}

const RuleBase& base182() {
  static const RuleBase rules = [] {
    FriqLearner learner(make_problem("cartpole"));
    return learner.construct().rules;
  }();
  return rules;
}

void best_action(benchmark::State& state, bool cache) {
  const Problem problem = make_problem("cartpole");
  const auto model = make_q_model(problem, base182(), {.cache = cache});
  const std::vector<double> s{1.0, 0.0, -0.0524, -1.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.best_action(s));
  }
}
void BM_BestActionUncached182(benchmark::State& state) {
  best_action(state, false);
}
void BM_BestActionCached182(benchmark::State& state) {
  best_action(state, true);
}

void BM_ReductionStrictMinQ(benchmark::State& state) {
  const Problem problem = make_problem("cartpole");
  for (auto _ : state) {
    MinAbsQStrategy strategy;
    const ReductionResult r = reduce_rule_base(problem, base182(), strategy, {});
    benchmark::DoNotOptimize(r.rules);
  }
}

BENCHMARK(BM_Construction58Cached)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Construction58Uncached)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_BestActionUncached182)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BestActionCached182)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReductionStrictMinQ)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
