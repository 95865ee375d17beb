// Throughput of the image comparison at 1920×1080 (items = pixels).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "common/metrics/comparison.h"
#include "common/metrics/flip.h"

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
  for (auto _ : state) benchmark::DoNotOptimize(compare_images(a, b));  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
  state.SetItemsProcessed(state.iterations() * std::int64_t(a.width()) * a.height());
}
BENCHMARK(BM_CompareImages)->Unit(benchmark::kMillisecond);

void BM_LdrFlip1080p(benchmark::State& state) {
  const Image a = noise_image(1), b = noise_image(2);
  for (auto _ : state) benchmark::DoNotOptimize(ldr_flip_map(a, b));  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
  state.SetItemsProcessed(state.iterations() * std::int64_t(a.width()) * a.height());
}
BENCHMARK(BM_LdrFlip1080p)->Unit(benchmark::kMillisecond);

// HDR-FLIP costs one LDR-FLIP per exposure: the noise here spans 8 stops
// left to right (2^(8x/width)), and the label says how many exposures that gives.
void BM_HdrFlip1080p(benchmark::State& state) {
  Image a = noise_image(1), b = noise_image(2);
  for (Image* img : {&a, &b})
    for (int y = 0; y < img->height(); ++y)
      for (int x = 0; x < img->width(); ++x)
        for (int c = 0; c < 3; ++c) img->at(x, y, c) *= float(std::exp2(8.0 * x / img->width()));
  for (auto _ : state) benchmark::DoNotOptimize(hdr_flip_map(a, b));  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
  state.SetItemsProcessed(state.iterations() * std::int64_t(a.width()) * a.height());
  state.SetLabel(std::to_string(flip_exposures(a).count) + " exposures");
}
BENCHMARK(BM_HdrFlip1080p)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace duo
