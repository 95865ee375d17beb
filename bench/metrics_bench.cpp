// Throughput of the image comparison at 1920×1080 (items = pixels).
#include <benchmark/benchmark.h>

#include "common/metrics/comparison.h"

namespace duo {
namespace {

Image noise_image(unsigned seed) {
  Image img(1920, 1080, {"R", "G", "B", "objectid", "visibility.sun"});
  unsigned state = seed;
  for (float& v : img.data()) {
    state = state * 1664525u + 1013904223u;
    v = float(state >> 8) / float(1u << 24);
  }
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) img.at(x, y, 3) = float(1 + (x / 64) % 3);
  return img;
}

void BM_CompareImages(benchmark::State& state) {
  const Image a = noise_image(1), b = noise_image(2);
  for (auto _ : state) benchmark::DoNotOptimize(compare_images(a, b));
  state.SetItemsProcessed(state.iterations() * std::int64_t(a.width()) * a.height());
}
BENCHMARK(BM_CompareImages)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace duo
