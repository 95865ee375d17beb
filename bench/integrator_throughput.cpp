#include "bench/integrator_throughput.h"

#include <chrono>
#include <filesystem>
#include <thread>

#include "bench/tutorial_pathtracer.h"
#include "common/scene/area_light.h"
#include "common/scene/scene_loader.h"
#include "common/scene/shapes.h"
#include "raytrace/raytrace_renderer.h"

namespace duo::bench {
namespace {

const RayThroughput* find_ceiling(const std::vector<RayThroughput>& ceilings, const std::string& name) {
  for (const RayThroughput& t : ceilings)
    if (t.name == name) return &t;
  return nullptr;
}

// The fastest of the packet and stream primary ceilings in this run: whichever
// way of batching camera rays Embree serves best on this machine is the bar.
std::string best_coherent_primary(const std::vector<RayThroughput>& ceilings) {
  const RayThroughput* best = nullptr;
  for (const RayThroughput& t : ceilings)
    if (t.name.starts_with("primary ") && t.name != "primary rtcIntersect1" &&
        (!best || t.mrays_per_s.median > best->mrays_per_s.median))
      best = &t;
  return best ? best->name : std::string();
}

double metadata_number(const Image& image, const char* key) {
  auto it = image.metadata.find(key);
  return it == image.metadata.end() ? 0.0 : std::stod(it->second);
}

}  // namespace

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

RayBench ray_bench(const Scene& scene, int spp, int runs) {
  struct Pass {
    const char* name;
    const char* integrator;
    std::vector<std::pair<std::string, nlohmann::json>> settings;
    bool lights;
    const char* ceiling;  // null: the best coherent primary ceiling
    bool visibility_stage = false;
  };
  const std::vector<Pass> passes = {
      {"primary visibility", "raytrace", {}, false, nullptr, true},
      {"whitted", "raytrace", {}, true, "primary rtcIntersect1"},
      {"ao", "ao", {{"spp", spp}}, true, "incoherent occlusion rtcOccluded1"},
      {"pathtrace", "pathtrace", {{"spp", spp}, {"pathtrace.max_depth", 4}}, true, "incoherent closest hit rtcIntersect1"},
  };
  std::vector<std::vector<double>> mrays(passes.size()), msamples(passes.size());
  const auto run_passes = [&](int round) {
    for (std::size_t k = 0; k < passes.size(); ++k) {
      const Pass& p = passes[k];
      const int repeats = p.visibility_stage ? std::max(runs, kShortRuns) : runs;  // as the primary ceilings
      if (round >= repeats) continue;
      Scene s = scene;
      if (!p.lights) {  // no light: the emitters go too (every emitter is a light)
        remove_area_lights(s);
        s.lights.clear();
      }
      Settings settings;
      for (const auto& [key, value] : p.settings) settings.set(key, value);
      const RenderResult result = raytrace::render(s, settings, {.integrator = p.integrator, .progress = false});
      // Primary visibility: the renderer's own timing of camera-ray generation and
      // closest hits (thread-ms / threads), shading excluded; the others: the whole trace.
      const double trace_ms = p.visibility_stage ? metadata_number(result.image, "raytrace.primary_visibility_thread_ms") /
                                                       metadata_number(result.image, "raytrace.threads")
                                                 : result.passes.back().ms;
      const double rays = p.visibility_stage ? metadata_number(result.image, "raytrace.primary_rays")
                                             : metadata_number(result.image, "raytrace.primary_rays") +
                          metadata_number(result.image, "raytrace.shadow_rays") +
                          metadata_number(result.image, "raytrace.secondary_rays");
      const double samples = double(s.camera.width) * s.camera.height *
                             std::max(1.0, metadata_number(result.image, "raytrace.samples_per_pixel"));
      mrays[k].push_back(rays / (trace_ms * 1e3));
      msamples[k].push_back(samples / (trace_ms * 1e3));
    }
  };
  RayBench bench{embree_ceilings(scene, runs, run_passes), {}};
  for (std::size_t k = 0; k < passes.size(); ++k) {
    const Pass& p = passes[k];
    const std::string ceiling = p.ceiling ? p.ceiling : best_coherent_primary(bench.ceilings);
    IntegratorThroughput t{p.name, run_stats(mrays[k]), run_stats(msamples[k]), ceiling, 0.0};
    // Each run against the ceiling's run of the same round.
    if (const RayThroughput* bar = find_ceiling(bench.ceilings, ceiling)) {
      std::vector<double> ratios;
      // One clock for both sides: the visibility stage's thread clock against the ceiling's.
      const std::vector<double>& bar_runs = p.visibility_stage ? bar->thread_clock_runs : bar->runs;
      for (std::size_t r = 0; r < mrays[k].size() && r < bar_runs.size(); ++r) ratios.push_back(mrays[k][r] / bar_runs[r]);
      t.ratio = run_stats(std::move(ratios)).median;
    }
    bench.passes.push_back(std::move(t));
  }
  return bench;
}

std::optional<TutorialComparison> compare_with_tutorial(const Scene& scene, int spp, int max_path_length, int repeats) {
  // Lights both path tracers sample the same way (the tutorial has no spots
  // and no area lights): spots become points, and an area light a point at its
  // centroid of its on-axis intensity L·A, its emitting mesh dropped, in our
  // scene and in the OBJ the tutorial reads, so neither spends rays on emitters.
  Scene lit = scene;
  for (const Light& area : remove_area_lights(lit))
    lit.lights.push_back(
        Light{.name = area.name, .type = LightType::Point, .position = area.position, .intensity = area.radiance * area.area});
  for (Light& l : lit.lights)
    if (l.type == LightType::Spot) l.type = LightType::Point;
  const auto ours = [&](int samples) {
    const auto start = std::chrono::steady_clock::now();
    Settings settings;
    settings.set("spp", samples);
    settings.set("pathtrace.max_depth", max_path_length);
    settings.set("pathtrace.rr_depth", max_path_length);
    settings.set("raytrace.robust", false);  // the tutorial's traversal: Embree's default, not watertight
    raytrace::render(lit, settings, {.integrator = "pathtrace", .progress = false});
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const auto dir = std::filesystem::temp_directory_path() / "duorender-bench";
  const int threads = int(std::thread::hardware_concurrency());
  TutorialComparison c;
  c.spp_low = spp, c.spp_high = 4 * spp, c.max_path_length = max_path_length, c.repeats = repeats;
  const double extra_samples = double(c.spp_high - c.spp_low) * scene.camera.width * scene.camera.height;
  std::vector<double> ours_rate, tutorial_rate, ratio;
  for (int r = 0; r < repeats; ++r) {
    const auto low = time_embree_tutorial(lit, c.spp_low, max_path_length, threads, dir);
    if (!low) return std::nullopt;
    const double ours_low = ours(c.spp_low);
    const auto high = time_embree_tutorial(lit, c.spp_high, max_path_length, threads, dir);
    if (!high) return std::nullopt;
    c.ours_high_s = ours(c.spp_high);
    c.tutorial_high_s = high->seconds;
    c.command = high->command;
    ours_rate.push_back(extra_samples / (c.ours_high_s - ours_low) * 1e-6);
    tutorial_rate.push_back(extra_samples / (high->seconds - low->seconds) * 1e-6);
    ratio.push_back(ours_rate.back() / tutorial_rate.back());
  }
  c.ours_msamples_per_s = run_stats(ours_rate);
  c.tutorial_msamples_per_s = run_stats(tutorial_rate);
  c.ratio = run_stats(ratio);
  return c;
}

}  // namespace duo::bench
