#include "bench/metric_throughput.h"

#include <chrono>

#include "common/metrics/beauty_metrics.h"

namespace duo::bench {
namespace {

constexpr int kWidth = 1920, kHeight = 1080;

std::pair<Image, Image> bench_pair() {
  Image a(kWidth, kHeight, {"R", "G", "B"}), b = a;
  unsigned state = 12345u;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int c = 0; c < 3; ++c) {
        state = state * 1664525u + 1013904223u;
        const float base = 0.2f + 0.5f * float(x) / a.width() + 0.1f * float(c) + (x > 960 ? 0.2f : 0.0f);
        a.at(x, y, c) = base;
        b.at(x, y, c) = base + 0.05f * (float(state >> 8) / float(1u << 24) - 0.5f) + (x == 961 ? -0.2f : 0.0f);
      }
  return {std::move(a), std::move(b)};
}

}  // namespace

std::vector<MetricThroughput> metric_throughput(int runs) {
  const auto [reference, test] = bench_pair();
  const PixelMask all;
  std::vector<MetricThroughput> out;
  for (const MetricDefinition& m : beauty_metrics()) {
    std::vector<double> ms;
    double sink = 0.0;  // keeps the work observable
    for (int r = 0; r < runs; ++r) {
      const auto start = std::chrono::steady_clock::now();
      sink += m.compute({reference, test, all}).value;
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    const RunStats stats = run_stats(std::move(ms));
    out.push_back({m.name + (sink == sink ? "" : " (NaN)"), stats, double(kWidth) * kHeight / (stats.median * 1e3)});
  }
  return out;
}

}  // namespace duo::bench
