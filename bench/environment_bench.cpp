// Cost of building the sky's sampling table (raytrace/environment_light.h):
// 1024 × 512 cells, four radiance evaluations each, once per render. Timed
// here rather than by a unit test; a table evaluated far more often than its
// header says (e.g. 4 × 4 points per cell) would show as a fourfold rise.
#include <benchmark/benchmark.h>

#include "common/scene/environment.h"
#include "raytrace/environment_light.h"

namespace duo::raytrace {
namespace {

void BM_SkySamplingTableBuild(benchmark::State& state) {
  Environment sky;
  sky.type = EnvironmentType::Sky;
  sky.sun_direction = glm::normalize(glm::vec3(0.45f, 0.57f, -0.69f));
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    const EnvironmentLight light(sky);
    benchmark::DoNotOptimize(light.active());
  }
  state.SetItemsProcessed(state.iterations() * kSkyWidth * kSkyHeight);
}
BENCHMARK(BM_SkySamplingTableBuild)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace duo::raytrace
