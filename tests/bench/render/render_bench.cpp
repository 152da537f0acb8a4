// Frames per second of the arena's renderer at 640×480: render alone, JPEG alone, render + JPEG
// (what the arena publishes), render + PNG level 1 (what --frames-out writes). Run:
// build-dist/bin/render_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <cmath>

#include "../../unit/render/test_scene.hpp"
#include "ethoarena/render/gl_context.hpp"
#include "ethoarena/render/jpeg.hpp"
#include "ethoarena/render/png.hpp"
#include "ethoarena/render/scene_renderer.hpp"

namespace {

using namespace ethoarena::render;

// A dog that moves between frames, so nothing is cached by accident.
Scene moving_scene(std::int64_t frame) {
  Scene s = testing::standard_scene();
  const double t = static_cast<double>(frame) * 0.05;
  s.dog->pose = {3.0 + 1.5 * std::cos(t), 2.5 + 1.2 * std::sin(t), t + 1.57};
  s.dog->tail_angle = 0.5 * std::sin(t * 8.0);
  s.dog->anxiety = 0.5 + 0.5 * std::sin(t * 0.3);
  return s;
}

void Render(benchmark::State& state) {
  const auto context = make_osmesa_context(640, 480);
  SceneRenderer renderer(*context);
  std::int64_t frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer.render(moving_scene(frame++)).rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frame), benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(renderer.last_triangle_count());
}

void EncodeJpeg(benchmark::State& state) {
  const auto context = make_osmesa_context(640, 480);
  SceneRenderer renderer(*context);
  const Image frame = renderer.render(moving_scene(0));
  JpegEncoder encoder(75);
  std::size_t bytes = 0;
  for (auto _ : state)
    bytes = encoder.encode(frame).size();
  state.counters["jpeg_bytes"] = static_cast<double>(bytes);
}

void RenderAndEncodeJpeg(benchmark::State& state) {
  const auto context = make_osmesa_context(640, 480);
  SceneRenderer renderer(*context);
  JpegEncoder encoder(75);
  std::int64_t frame = 0;
  std::size_t bytes = 0;
  for (auto _ : state)
    bytes = encoder.encode(renderer.render(moving_scene(frame++))).size();
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frame), benchmark::Counter::kIsRate);
  state.counters["jpeg_bytes"] = static_cast<double>(bytes);
}

void RenderAndEncodePng(benchmark::State& state) {
  const auto context = make_osmesa_context(640, 480);
  SceneRenderer renderer(*context);
  std::int64_t frame = 0;
  std::size_t bytes = 0;
  for (auto _ : state)
    bytes = encode_png(renderer.render(moving_scene(frame++)), 1).size();
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frame), benchmark::Counter::kIsRate);
  state.counters["png_bytes"] = static_cast<double>(bytes);
}

BENCHMARK(Render)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(EncodeJpeg)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RenderAndEncodeJpeg)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RenderAndEncodePng)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
