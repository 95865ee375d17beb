#include "bench/integrator_throughput.h"

#include <chrono>
#include <filesystem>
#include <thread>

#include "bench/tutorial_pathtracer.h"
#include "common/scene/scene_loader.h"
#include "common/scene/shapes.h"
#include "raytrace/raytrace_renderer.h"

namespace duo::bench {
namespace {

double ceiling(const std::vector<RayThroughput>& ceilings, const std::string& name) {
  for (const RayThroughput& t : ceilings)
    if (t.name == name) return t.mrays_per_s.median;
  return 0.0;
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

std::vector<IntegratorThroughput> integrator_throughput(const Scene& scene, const std::vector<RayThroughput>& ceilings,
                                                        int spp, int runs) {
  struct Pass {
    const char* name;
    const char* integrator;
    std::vector<std::pair<std::string, nlohmann::json>> settings;
    bool lights;
    const char* ceiling;
    bool visibility_stage = false;
  };
  const std::vector<Pass> passes = {
      {"primary visibility", "raytrace", {}, false, "primary rtcIntersect1M (64-ray streams)", true},
      {"whitted", "raytrace", {}, true, "primary rtcIntersect1"},
      {"ao", "ao", {{"spp", spp}}, true, "incoherent occlusion rtcOccluded1"},
      {"pathtrace", "pathtrace", {{"spp", spp}, {"pathtrace.max_depth", 4}}, true, "incoherent closest hit rtcIntersect1"},
  };
  std::vector<IntegratorThroughput> out;
  for (const Pass& p : passes) {
    Scene s = scene;
    if (!p.lights) s.lights.clear();
    std::vector<double> mrays, msamples;
    const int repeats = p.visibility_stage ? std::max(runs, kShortRuns) : runs;  // as the primary ceilings
    for (int r = 0; r < repeats; ++r) {
      Settings settings;
      for (const auto& [k, v] : p.settings) settings.set(k, v);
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
      mrays.push_back(rays / (trace_ms * 1e3));
      msamples.push_back(samples / (trace_ms * 1e3));
    }
    IntegratorThroughput t{p.name, run_stats(std::move(mrays)), run_stats(std::move(msamples)), p.ceiling, 0.0};
    t.ratio = t.mrays_per_s.median / ceiling(ceilings, p.ceiling);
    out.push_back(std::move(t));
  }
  return out;
}

std::optional<TutorialComparison> compare_with_tutorial(const Scene& scene, int spp, int max_path_length) {
  // One light both path tracers sample the same way: spots become points (the
  // tutorial has no spots) and emitters black, in our scene and in the OBJ the
  // tutorial reads (no Ke), so neither spends rays on emissive geometry.
  Scene lit = scene;
  for (Light& l : lit.lights)
    if (l.type == LightType::Spot) l.type = LightType::Point;
  for (Material& m : lit.materials)
    if (m.type == MaterialType::Emissive)
      m = Material{.name = m.name, .type = MaterialType::Diffuse, .albedo = glm::vec3(0.0f)};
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
  TutorialComparison c{.spp_low = spp, .spp_high = 4 * spp, .max_path_length = max_path_length,
                       .pixels = scene.camera.width * scene.camera.height, .command = {}};
  const auto low = time_embree_tutorial(lit, c.spp_low, max_path_length, threads, dir);
  if (!low) return std::nullopt;
  const auto high = time_embree_tutorial(lit, c.spp_high, max_path_length, threads, dir);
  c.tutorial_low_s = low->seconds;
  c.tutorial_high_s = high->seconds;
  c.command = high->command;
  c.ours_low_s = ours(c.spp_low);
  c.ours_high_s = ours(c.spp_high);
  return c;
}

}  // namespace duo::bench
