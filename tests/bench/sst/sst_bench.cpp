// Benchmarks of the in-process Strange Situation Test: the whole 14-minute test (world, humans,
// dog model, observer; target < 0.5 s) and one automaton step of the dog model.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "ethoarena/sst/in_process_run.hpp"

namespace {

using namespace ethoarena::sst;

RunOptions options() {
  const std::filesystem::path scenes =
      std::filesystem::path(ETHOARENA_SOURCE_DIR) / "scenes" / "sst";
  RunOptions o;
  o.scenario = scenes / "standard.scenario";
  o.model = scenes / "dog.model";
  o.profile = Profile::load(scenes / "profiles" / "typical.profile");
  o.record = false;
  return o;
}

// The full test including loading (what `ethoarena sst run --inprocess` does before writing files).
void BM_FullTestInProcess(benchmark::State& state) {
  const RunOptions o = options();
  for (auto _ : state) {
    InProcessRun run(o);
    benchmark::DoNotOptimize(run.run());
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      840.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FullTestInProcess)->Unit(benchmark::kMillisecond);

// One dog-model step: symptom evaluation, the 15 FIVE state rule bases, fusion.
void BM_DogModelStep(benchmark::State& state) {
  const RunOptions o = options();
  DogModel dog = DogModel::load(o.model, o.profile, 1);
  World world;
  Snapshot view = world.snapshot();
  view.humans[0].in_room = true;
  view.humans[0].position = {1.0, 1.0};
  double t = 0;
  for (auto _ : state) {
    view.time = (t += 0.1);
    benchmark::DoNotOptimize(dog.step(view, 0.1));
  }
}
BENCHMARK(BM_DogModelStep)->Unit(benchmark::kMicrosecond);

// One automaton step alone (the 15 rule bases in evaluation order).
void BM_AutomatonStep(benchmark::State& state) {
  const RunOptions o = options();
  DogModel dog = DogModel::load(o.model, o.profile, 1);
  for (auto _ : state)
    dog.automaton().step(0.1);
}
BENCHMARK(BM_AutomatonStep)->Unit(benchmark::kMicrosecond);

// The physics world alone, one 0.1 s control step.
void BM_WorldStep(benchmark::State& state) {
  World world;
  DogCommand c;
  c.velocity = {0.5, 0.3};
  for (auto _ : state) {
    world.apply_dog(c);
    world.step(0.1);
    c.velocity = -c.velocity;
  }
}
BENCHMARK(BM_WorldStep)->Unit(benchmark::kMicrosecond);

}  // namespace
