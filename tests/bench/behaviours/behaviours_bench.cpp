// Learning time of each SST behaviour component (docs/perf.md, "Learned behaviour components"): the
// whole construction of the committed rule base (300 episodes, seed 0, gradient update, newest
// rule updated), one run per iteration; and the 200-episode success evaluation.
#include <benchmark/benchmark.h>

#include "ethoarena/behaviours/registration.hpp"
#include "ethoarena/behaviours/success.hpp"
#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/registry.hpp"

namespace {

using namespace ethoarena;

friq::LearnerOptions options() {
  friq::LearnerOptions o;
  o.update = friq::UpdateForm::kGradient;
  o.exclude_newest_rule = false;
  return o;
}

void BM_Learn(benchmark::State& state, const char* id) {
  behaviours::register_sst_environments();
  const friq::Problem p = friq::make_problem(id);
  std::size_t rules = 0, steps = 0;
  for (auto _ : state) {
    friq::FriqLearner learner(p, options());
    const auto r = learner.construct();
    rules = r.rules.size();
    steps = r.total_steps;
    benchmark::DoNotOptimize(rules);
  }
  state.counters["rules"] = static_cast<double>(rules);
  state.counters["steps"] = static_cast<double>(steps);
}

void BM_Success200(benchmark::State& state, const char* id) {
  behaviours::register_sst_environments();
  const friq::Problem p = friq::make_problem(id);
  friq::FriqLearner learner(p, options());
  const friq::RuleBase rules = learner.construct().rules;
  double rate = 0;
  for (auto _ : state) {
    rate = behaviours::evaluate_success(p, rules, 200).rate();
    benchmark::DoNotOptimize(rate);
  }
  state.counters["success"] = rate;
}

}  // namespace

BENCHMARK_CAPTURE(BM_Learn, approach_owner, "sst-approach-owner")
    ->Unit(benchmark::kSecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_Learn, fetch_toy, "sst-fetch-toy")->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_Learn, wait_at_door, "sst-wait-at-door")
    ->Unit(benchmark::kSecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_Success200, approach_owner, "sst-approach-owner")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
