// The ray tracer's entry point: sizes the thread arena, builds the BVH, runs the
// integrator over the frame's tiles, and reports where the time went.
//
// Settings: none are read yet (the direct integrator has no parameters).
#include "raytrace/raytrace_renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <optional>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "common/image/channels.h"
#include "common/util/error.h"
#include "raytrace/embree/device.h"
#include "raytrace/embree/scene_build.h"
#include "raytrace/integrators/direct.h"
#include "raytrace/render_loop.h"

namespace duo::raytrace {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

RenderResult render(const Scene& scene, Settings& settings, const RenderOptions& options) {
  const Clock::time_point start = Clock::now();
  settings.require_all_used();  // the direct integrator reads none, so any setting is a typo
  const Camera& camera = scene.camera;
  if (camera.width <= 0 || camera.height <= 0)
    throw InputError("raytrace: camera size " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                     " is not positive");
  if (options.threads < 0) throw InputError("raytrace: threads must be >= 0, got " + std::to_string(options.threads));

  RenderResult result;
  result.image = Image(camera.width, camera.height, channels::standard(scene));

  // Everything runs inside one arena of the requested size: the tile loop and
  // Embree's TBB-parallel BVH build both take their threads from it. TBB caps
  // its workers at the core count; asking for more (to test that the image does
  // not depend on scheduling) needs a process-wide global_control, held only
  // for this call and only when needed.
  std::optional<tbb::global_control> allow_more_threads;
  if (options.threads > int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)))
    allow_more_threads.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(options.threads));
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  std::string integrator_name;
  std::atomic<std::uint64_t> primary_rays{0}, shadow_rays{0};
  std::string version;
  arena.execute([&] {
    embree::Device device;
    version = device.version();

    Clock::time_point pass = Clock::now();
    const SceneBvh bvh = build_scene_bvh(device, scene);
    result.passes.push_back({"bvh_build", ms_since(pass)});

    const DirectIntegrator integrator(scene, bvh);
    integrator_name = integrator.to_string();
    pass = Clock::now();
    parallel_for_tiles(camera.width, camera.height, [&](const Tile& tile) {
      RayCount rays;
      for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x) integrator.render_pixel(x, y, result.image.pixel(x, y), rays);
      primary_rays.fetch_add(rays.primary, std::memory_order_relaxed);
      shadow_rays.fetch_add(rays.shadow, std::memory_order_relaxed);
    });
    result.passes.push_back({"trace", ms_since(pass)});
    device.check("tracing");
  });

  // What actually ran: an arena can be larger than a global_control elsewhere allows.
  const int threads = std::min(arena.max_concurrency(),
                               int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
  result.device = "Embree " + version + ", " + std::to_string(threads) + (threads == 1 ? " thread" : " threads");
  result.image.metadata["raytrace.integrator"] = integrator_name;
  result.image.metadata["raytrace.primary_rays"] = std::to_string(primary_rays.load());
  result.image.metadata["raytrace.shadow_rays"] = std::to_string(shadow_rays.load());
  result.total_ms = ms_since(start);
  return result;
}

}  // namespace duo::raytrace
