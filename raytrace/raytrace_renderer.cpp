// The ray tracer's entry point: sizes the thread arena, builds the BVH, runs the
// chosen integrator over the frame's tiles, and reports where the time went.
//
// The pixel loop (the same for every integrator): aa×aa subpixel strata,
// samples_per_stratum() camera samples in each (sample index i = stratum·spp + j),
// each with its own Rng(x, y, i, seed), all at the stratum's centre
// (x + (sx + ½)/aa, y + (sy + ½)/aa): the ordered grid the rasterizer's aa=k
// supersampling renders, so the two agree at silhouettes (aa = 1: the pixel
// centre). No jitter: a reference that converged to the exact box-filtered pixel
// would differ from every raster image at edges by construction. A sample
// with a non-finite channel is counted and dropped; the pixel is the mean of the
// rest (box filter) in every channel except objectid, which the kept samples
// vote for (ObjectIdVote, common/render/supersampling.h). A "variance"
// channel, where the integrator has one, gets the
// variance of that mean of (R+G+B)/3: (Σx²/n − (Σx/n)²)/(n − 1).
// A tile's camera rays go to Embree 64 at a time as one coherent stream
// (Bvh::intersect on CoherentRays, the same hits as single rays); each sample is then
// shaded from its hit and added to its pixel in the order above.
#include "raytrace/raytrace_renderer.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "common/render/channels.h"
#include "common/render/supersampling.h"
#include "common/scene/translate.h"
#include "common/util/error.h"
#include "common/util/resource_limits.h"
#include "raytrace/embree/device.h"
#include "raytrace/embree/scene_build.h"
#include "raytrace/integrators/integrator.h"
#include "raytrace/render_loop.h"
#include "raytrace/tile_render.h"

namespace duo::raytrace {
namespace {

using Type = SettingSpec::Type;
const SettingSpec kSeed{.key = "seed", .type = Type::Integer, .fallback = 0, .lo = 0, .hi = 4294967295.0,
                        .doc = "the random streams are seeded from (pixel, sample index, seed)"};
const SettingSpec kRobust{.key = "raytrace.robust", .type = Type::Flag, .fallback = true,
                          .doc = "Embree's RTC_SCENE_FLAG_ROBUST: watertight traversal"};
// true: trace in the camera-relative frame (common/scene/translate.h), where
// hit points and ray origins keep the precision of the scene's size however
// far it is from the world origin; false: in world coordinates, for
// comparison. Nothing written is a position (depth is a distance), so the
// image is the same either way up to that precision.
const SettingSpec kCameraRelative{.key = "raytrace.camera_relative", .type = Type::Flag, .fallback = true,
                                  .doc = "trace in the camera-relative frame, which keeps precision far from the "
                                         "origin; false: world coordinates"};

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// "pathtrace:  42.0%  3 s elapsed, ETA 4 s" on stderr, rewritten in place every
// 0.5 s once the render has run 1 s, and only when stderr is a terminal.
class Progress {
 public:
  Progress(bool enabled, int total, std::string label) : total_(total), label_(std::move(label)) {
    if (enabled && total > 0 && ::isatty(STDERR_FILENO)) thread_ = std::thread([this] { run(); });
  }
  ~Progress() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  void tick() { finished_.fetch_add(1, std::memory_order_relaxed); }

 private:
  void run() {
    const Clock::time_point start = Clock::now();
    bool printed = false;
    std::unique_lock lock(mutex_);
    while (!wake_.wait_for(lock, std::chrono::milliseconds(500), [this] { return done_; })) {
      const double s = ms_since(start) / 1000.0;
      if (s < 1.0) continue;
      const double fraction = double(finished_.load(std::memory_order_relaxed)) / total_;
      const double eta = fraction > 0.0 ? s * (1.0 - fraction) / fraction : 0.0;
      std::fprintf(stderr, "\r%s: %5.1f%%  %.0f s elapsed, ETA %.0f s   ", label_.c_str(), 100.0 * fraction, s, eta);
      printed = true;
    }
    if (printed) std::fprintf(stderr, "\r%60s\r", "");
  }
  const int total_;
  const std::string label_;
  std::atomic<int> finished_{0};
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
};

}  // namespace

std::vector<SettingSpec> renderer_settings() {
  return {supersampling_setting(), kSeed, OffsetRule::setting(), kRobust, kCameraRelative};
}

std::vector<SettingGroup> setting_groups(const std::string& integrator) {
  std::vector<SettingGroup> groups = {{"raytrace", "every integrator", renderer_settings()}};
  for (const IntegratorEntry& e : integrators())
    if (integrator.empty() || integrator == e.name) groups.push_back({e.name, e.summary, e.settings()});
  return groups;
}

RenderResult render(const Scene& world_scene, Settings& settings, const RenderOptions& options) {
  const Clock::time_point start = Clock::now();
  const Camera& camera = world_scene.camera;
  if (camera.width <= 0 || camera.height <= 0)
    throw InputError("raytrace: camera size " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                     " is not positive");
  if (options.threads < 0) throw InputError("raytrace: threads must be >= 0, got " + std::to_string(options.threads));
  const int aa = read_supersampling(settings);
  const auto seed = read_setting(settings, kSeed).get<std::uint32_t>();
  const bool robust = read_setting(settings, kRobust).get<bool>();
  const OffsetRule offset = OffsetRule::from_settings(settings);
  const bool camera_relative = read_setting(settings, kCameraRelative).get<bool>();
  // The estimate, before any allocation: the image (its standard channels and
  // a few more), per-triangle hit records (~120 bytes) and Embree's BVH with
  // its triangle copies (~100 bytes per triangle).
  const std::uint64_t pixels = std::uint64_t(camera.width) * std::uint64_t(camera.height);
  // A scene moved to the camera's frame is a copy (~40 bytes per triangle more).
  const std::uint64_t triangles = world_scene.triangle_count();
  require_triangles("raytrace: the scene", triangles);
  require_memory("raytrace: a " + std::to_string(camera.width) + "x" + std::to_string(camera.height) + " image of " +
                     std::to_string(triangles) + " triangles",
                 pixels * 4 * (channels::standard(world_scene).size() + 8) + triangles * 260);
  const CameraRelativeScene frame(world_scene, camera_relative);
  const Scene& scene = frame.scene();

  RenderResult result;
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
  std::atomic<std::uint64_t> primary_rays{0}, shadow_rays{0}, secondary_rays{0}, nonfinite{0};
  std::atomic<long long> primary_visibility_ns{0};  // summed over threads
  std::uint64_t degenerate = 0;
  int samples_per_pixel = 0;
  std::string version;
  arena.execute([&] {
    embree::Device device;
    version = device.version();

    Clock::time_point pass = Clock::now();
    const SceneBvh bvh = build_scene_bvh(device, scene, robust);
    degenerate = bvh.degenerate_triangles;
    result.passes.push_back({"bvh_build", ms_since(pass)});

    const std::unique_ptr<Integrator> integrator =
        make_integrator(options.integrator, IntegratorInputs{scene, bvh, offset}, settings);
    settings.require_all_used();  // every technique has read its settings: the rest are typos
    integrator_name = integrator->to_string();
    std::vector<std::string> names = channels::standard(scene);
    for (const std::string& extra : integrator->extra_channels()) names.push_back(extra);
    result.image = Image(camera.width, camera.height, names);
    const int per_stratum = integrator->samples_per_stratum();
    // In 64 bits: aa = 64 and spp = 2^20 would wrap an int to 0 samples (a black image).
    const std::int64_t requested = std::int64_t(aa) * aa * per_stratum;
    if (requested > kMaxSamplesPerPixel)
      throw InputError("raytrace: aa² × spp = " + std::to_string(aa) + "² × " + std::to_string(per_stratum) + " = " +
                       std::to_string(requested) + " samples per pixel, above the limit of " +
                       std::to_string(kMaxSamplesPerPixel));
    samples_per_pixel = int(requested);
    const PrimaryRays primary(scene.camera);  // in the frame: its origin is the moved camera
    const FrameSampling sampling{.scene = scene,
                                 .bvh = bvh,
                                 .integrator = *integrator,
                                 .primary = primary,
                                 .layout = channels::standard_layout(scene),
                                 .aa = aa,
                                 .per_stratum = per_stratum,
                                 .samples_per_pixel = samples_per_pixel,
                                 .seed = seed,
                                 .variance_channel = result.image.find_channel("variance"),
                                 .stratum_centre = stratum_centres(aa)};

    pass = Clock::now();
    Progress progress(options.progress, tile_count(camera.width, camera.height), options.integrator);
    parallel_for_tiles(camera.width, camera.height, [&](const Tile& tile) {
      TileCounts counts;
      render_tile(sampling, tile, result.image, counts);
      primary_rays.fetch_add(counts.rays.primary, std::memory_order_relaxed);
      shadow_rays.fetch_add(counts.rays.shadow, std::memory_order_relaxed);
      secondary_rays.fetch_add(counts.rays.secondary, std::memory_order_relaxed);
      nonfinite.fetch_add(counts.nonfinite, std::memory_order_relaxed);
      primary_visibility_ns.fetch_add(counts.visibility_ns, std::memory_order_relaxed);
      progress.tick();
    });
    result.passes.push_back({"trace", ms_since(pass)});
    device.check("tracing");
  });

  // What actually ran: an arena can be larger than a global_control elsewhere allows.
  const int threads = std::min(arena.max_concurrency(),
                               int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
  result.device = "Embree " + version + ", " + std::to_string(threads) + (threads == 1 ? " thread" : " threads");
  auto& meta = result.image.metadata;
  meta["raytrace.integrator"] = integrator_name;
  meta["raytrace.primary_rays"] = std::to_string(primary_rays.load());
  // The primary-visibility stage (camera-ray generation and closest hits), in
  // thread-milliseconds: divided by the thread count, the wall time it would take alone.
  meta["raytrace.primary_visibility_thread_ms"] = std::to_string(double(primary_visibility_ns.load()) * 1e-6);
  meta["raytrace.threads"] = std::to_string(threads);
  meta["raytrace.shadow_rays"] = std::to_string(shadow_rays.load());
  meta["raytrace.secondary_rays"] = std::to_string(secondary_rays.load());
  meta["raytrace.samples_per_pixel"] = std::to_string(samples_per_pixel);
  meta["raytrace.degenerate_triangles"] = std::to_string(degenerate);
  meta["raytrace.nonfinite_samples"] = std::to_string(nonfinite.load());
  result.total_ms = ms_since(start);
  return result;
}

}  // namespace duo::raytrace
