// Benchmarks of the in-process home-care system: one simulated day (864 000 ticks of 0.1 s: the
// resident, the 10 Hz ultrasonic cycle and trilateration, the brain, the robot, the caregiver;
// target < 10 s) and its parts: one trilateration, one brain step.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "ethoarena/homecare/monitoring_run.hpp"

namespace {

using namespace ethoarena::homecare;

std::filesystem::path scenes() {
  return std::filesystem::path(ETHOARENA_SOURCE_DIR) / "scenes" / "homecare";
}

void BM_OneSimulatedDay(benchmark::State& state) {
  RunOptions o;
  o.scene_file = scenes() / "apartment.home";
  o.model_file = scenes() / "robot.model";
  o.days = 1;
  o.trace = false;
  for (auto _ : state) {
    MonitoringRun run(o);
    benchmark::DoNotOptimize(run.run());
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      kDay * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OneSimulatedDay)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_TrilaterationFrame(benchmark::State& state) {
  const Scene scene = load_scene(scenes() / "apartment.home");
  std::vector<Vec3> beacons;
  for (const auto& b : scene.apartment.beacons)
    beacons.push_back(b.at);
  UltrasonicSimulator sim(scene.apartment, {}, 1);
  std::vector<RangeFrame> frames;
  for (int k = 0; k < 1000; ++k)
    frames.push_back(sim.measure({3.0 + 0.001 * k, 2.0, 1.42}, 0.1 * k));
  Trilaterator tri = Trilaterator::for_apartment(scene.apartment);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tri.update(frames[i % frames.size()]));
    ++i;
  }
}
BENCHMARK(BM_TrilaterationFrame);

void BM_BrainStep(benchmark::State& state) {
  const Scene scene = load_scene(scenes() / "apartment.home");
  Brain brain = Brain::load(scenes() / "robot.model", scene.apartment);
  const Pose2 robot{5.9, 0.5, 0};
  double t = 12 * 3600.0;
  for (auto _ : state) {
    const Fix fix{t, {3.0, 2.0, 1.42}, 4, 0.01};
    benchmark::DoNotOptimize(brain.step(t, fix, robot, 0.1));
    t += 0.1;
  }
}
BENCHMARK(BM_BrainStep);

}  // namespace
