// Cost of the shared shading formulas per evaluation (items = light samples).
#include <benchmark/benchmark.h>

#include "common/shading/shading.h"

namespace duo::shading {
namespace {

void BM_SpotLambert(benchmark::State& state) {
  Light spot{.name = "s", .type = LightType::Spot, .position = glm::vec3(0, 5, 0), .direction = glm::vec3(0, -1, 0),
             .intensity = glm::vec3(10.0f), .inner_deg = 20.0f, .outer_deg = 40.0f};
  const LightParams params = light_params(spot);
  glm::vec3 p(0.0f), sum(0.0f);
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    p.x += 1e-4f;
    sum += lambert_direct(glm::vec3(0.5f), glm::vec3(0, 1, 0), sample_light(params, p), 1.0f);
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SpotLambert);

}  // namespace
}  // namespace duo::shading
