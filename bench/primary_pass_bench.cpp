// The ray tracer's primary-visibility pass (Whitted with no lights: camera rays,
// visible-point channels, environment on a miss) on the bench scene, so a
// profiler sees the pass without process start-up or image writing around it.
// items = camera rays.
#include <benchmark/benchmark.h>

#include "bench/integrator_throughput.h"
#include "common/scene/area_light.h"
#include "raytrace/raytrace_renderer.h"

namespace duo::bench {
namespace {

void BM_PrimaryVisibilityPass(benchmark::State& state) {
  Scene scene = bench_scene(DUO_SOURCE_DIR "/scenes/cornell-box.json");
  remove_area_lights(scene);  // no light, and so no emitter
  scene.lights.clear();
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    Settings settings;
    const RenderResult result = raytrace::render(scene, settings, {.integrator = "raytrace", .progress = false});
    benchmark::DoNotOptimize(result.image.pixel(0, 0)[0]);
  }
  state.SetItemsProcessed(state.iterations() * scene.camera.width * scene.camera.height);
}
BENCHMARK(BM_PrimaryVisibilityPass)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace duo::bench
