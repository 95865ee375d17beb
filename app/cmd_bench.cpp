// duorender bench [SCENE] [--json OUT] [--quick]: what the project's passes cost,
// side by side in one run: Embree's raw ray throughput on the bench scene's own
// rays (the ceilings the ray tracer is judged against), and every beauty metric
// on a 1920×1080 pair (megapixels/s).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "bench/embree_ceilings.h"
#include "common/scene/scene_loader.h"
#include "common/scene/shapes.h"
#include "common/metrics/beauty_metrics.h"
#include "common/util/atomic_file.h"

namespace duo::app {
namespace {

struct BenchArgs {
  std::string scene = "scenes/cornell-box.json";
  std::string json;
  bool quick = false;
};

// A deterministic 1920×1080 render-like pair: smooth shading plus an edge, and
// the same with noise and a shifted edge, so FLIP's feature filters have work.
std::pair<Image, Image> bench_pair() {
  Image a(1920, 1080, {"R", "G", "B"}), b = a;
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

// The scene plus an 81,920-triangle sphere in the middle of its bounds, so the
// BVH has depth to traverse (FACTS.md §2's ceilings are for 0.26–4 M triangles).
Scene bench_scene(const std::string& path) {
  Scene scene = load_scene(path);
  const Bounds3 b = scene.bounds();
  TriangleMesh sphere = make_sphere(0.2f * glm::length(b.extent()), 6);
  for (glm::vec3& p : sphere.positions) p += b.center();
  sphere.name = "bench_sphere";
  sphere.object_id = std::uint32_t(scene.meshes.size() + 1);
  scene.meshes.push_back(std::move(sphere));
  return scene;
}

int run_bench(const BenchArgs& args) {
  const int repeats = args.quick ? 3 : 7;
  nlohmann::json out = nlohmann::json::object();

  const Scene scene = bench_scene(args.scene);
  std::printf("Embree ceilings: %s + sphere, %zu triangles, %dx%d, %d runs\n", args.scene.c_str(),
              scene.triangle_count(), scene.camera.width, scene.camera.height, repeats);
  std::printf("%-42s %10s %10s %10s\n", "rays", "Mrays/s", "min", "max");
  for (const bench::RayThroughput& t : bench::embree_ceilings(scene, repeats)) {
    std::printf("%-42s %10.2f %10.2f %10.2f\n", t.name.c_str(), t.mrays_per_s, t.min, t.max);
    out["embree_ceilings"][t.name] = {{"mrays_per_s", t.mrays_per_s}, {"min", t.min}, {"max", t.max}};
  }
  out["embree_ceilings"]["scene"] = args.scene;
  out["embree_ceilings"]["triangles"] = scene.triangle_count();

  const auto [reference, test] = bench_pair();
  const PixelMask all;
  std::printf("%-10s %10s %10s %10s %12s   (1920x1080, %d runs)\n", "metric", "median ms", "min ms", "max ms",
              "Mpixels/s", repeats);
  for (const MetricDefinition& m : beauty_metrics()) {
    std::vector<double> ms;
    for (int r = 0; r < repeats; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const MetricResult result = m.compute({reference, test, all});
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      if (!(result.value == result.value)) return 3;  // keeps the work observable
    }
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2], mpixels = 1920.0 * 1080.0 / (median * 1e3);
    std::printf("%-10s %10.2f %10.2f %10.2f %12.1f\n", m.name.c_str(), median, ms.front(), ms.back(), mpixels);
    out["metrics"][m.name] = {{"median_ms", median}, {"min_ms", ms.front()}, {"max_ms", ms.back()},
                              {"megapixels_per_s", mpixels}, {"runs", repeats}};
  }
  if (!args.json.empty()) write_text_atomically(args.json, out.dump(2) + "\n");
  return 0;
}

}  // namespace

Subcommand add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Measure what the project's passes cost, side by side in one run");
  cmd->add_option("scene", args->scene, "Bench scene (a sphere of 81,920 triangles is added)")->capture_default_str();
  cmd->add_option("--json", args->json, "Write the figures as JSON");
  cmd->add_flag("--quick", args->quick, "Fewer repeats");
  return {cmd, [args] { return run_bench(*args); }};
}

}  // namespace duo::app
