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

#include "common/image/channels.h"
#include "common/render/supersampling.h"
#include "common/scene/translate.h"
#include "common/util/error.h"
#include "common/util/resource_limits.h"
#include "raytrace/embree/device.h"
#include "raytrace/embree/scene_build.h"
#include "raytrace/integrators/integrator.h"
#include "raytrace/render_loop.h"

namespace duo::raytrace {
namespace {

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

RenderResult render(const Scene& world_scene, Settings& settings, const RenderOptions& options) {
  const Clock::time_point start = Clock::now();
  const Camera& camera = world_scene.camera;
  if (camera.width <= 0 || camera.height <= 0)
    throw InputError("raytrace: camera size " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                     " is not positive");
  if (options.threads < 0) throw InputError("raytrace: threads must be >= 0, got " + std::to_string(options.threads));
  const int aa = read_supersampling(settings);
  const auto seed = std::uint32_t(settings.get<std::int64_t>("seed", 0));
  const bool robust = settings.get<bool>("raytrace.robust", true);
  const OffsetRule offset = OffsetRule::from_settings(settings);
  // [raytrace.camera_relative] true: trace in the camera-relative frame
  // (common/scene/translate.h), where hit points and ray origins keep the
  // precision of the scene's size however far it is from the world origin;
  // false: in world coordinates, for comparison. Nothing written is a
  // position (depth is a distance), so the image is the same either way up
  // to that precision.
  const bool camera_relative = settings.get<bool>("raytrace.camera_relative", true);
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
    const channels::StandardLayout layout = channels::standard_layout(scene);
    const int variance_channel = result.image.find_channel("variance");
    const int per_stratum = integrator->samples_per_stratum();
    // In 64 bits: aa = 64 and spp = 2^20 would wrap an int to 0 samples (a black image).
    const std::int64_t requested = std::int64_t(aa) * aa * per_stratum;
    if (requested > kMaxSamplesPerPixel)
      throw InputError("raytrace: aa² × spp = " + std::to_string(aa) + "² × " + std::to_string(per_stratum) + " = " +
                       std::to_string(requested) + " samples per pixel, above the limit of " +
                       std::to_string(kMaxSamplesPerPixel));
    samples_per_pixel = int(requested);
    const bool single = samples_per_pixel == 1;  // no sums: the mean of one sample is that sample
    const PrimaryRays primary(scene.camera);  // in the frame: its origin is the moved camera
    std::vector<glm::vec2> stratum_centre;  // offset of each stratum's centre in its pixel
    stratum_centre.reserve(std::size_t(aa) * std::size_t(aa));
    for (int row = 0; row < aa; ++row)
      for (int column = 0; column < aa; ++column)
        stratum_centre.emplace_back((float(column) + 0.5f) / float(aa), (float(row) + 0.5f) / float(aa));

    pass = Clock::now();
    Progress progress(options.progress, tile_count(camera.width, camera.height), options.integrator);
    parallel_for_tiles(camera.width, camera.height, [&](const Tile& tile) {
      RayCount rays;
      std::uint64_t bad = 0;
      long long visibility_ns = 0;
      const std::size_t channel_count = names.size();
      const int tile_width = tile.x1 - tile.x0;
      const int pixels = tile_width * (tile.y1 - tile.y0);
      // The tile's per-pixel sums. Samples are added to their pixel in the
      // order of the single-pixel loop (stratum, then j), so the sums are the
      // same floats whichever batch a sample was traced in.
      struct PixelSum {
        double s1 = 0.0, s2 = 0.0;
        int kept = 0;
        ObjectIdVote objectid;
      };
      std::array<PixelSum, kTileSize * kTileSize> acc{};
      std::vector<float> sums(single ? 0 : std::size_t(pixels) * channel_count, 0.0f), sample(channel_count);
      // Camera rays are generated and traced kBatch at a time as one coherent
      // stream (the primary-visibility stage, timed), then each sample is shaded
      // from its hit.
      constexpr int kBatch = kTileSize * kTileSize;
      static_assert(kBatch <= embree::CoherentRays::kCapacity);
      embree::CoherentRays batch(scene.camera.position);
      // Where each queued sample belongs; a cursor walks the tile's samples in
      // order (pixel, stratum, j) by increments, without integer divisions.
      struct SampleKey {
        int x, y, index, pixel;  // index: stratum·per_stratum + j
      };
      std::array<SampleKey, kBatch> keys;
      int cx = tile.x0, cy = tile.y0, stratum = 0, j = 0, pixel = 0;
      const std::int64_t total = std::int64_t(pixels) * samples_per_pixel;  // up to 2^30: 64 bits
      for (std::int64_t first = 0; first < total; first += kBatch) {
        const int queued = int(std::min<std::int64_t>(kBatch, total - first));
        const Clock::time_point visibility_start = Clock::now();
        for (int i = 0; i < queued; ++i) {
          keys[std::size_t(i)] = {cx, cy, stratum * per_stratum + j, pixel};
          const glm::vec2 film = glm::vec2(float(cx), float(cy)) + stratum_centre[std::size_t(stratum)];
          batch.set_direction(i, primary.direction(film.x, film.y));
          if (++j < per_stratum) continue;
          j = 0;
          if (++stratum < aa * aa) continue;
          stratum = 0;
          ++pixel;
          if (++cx == tile.x1) cx = tile.x0, ++cy;
        }
        bvh.bvh.intersect(batch, queued);
        visibility_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - visibility_start).count();
        rays.primary += std::uint64_t(queued);
        // Every hit's triangle record is fetched before any is shaded, so the
        // cache misses overlap instead of stalling one sample each.
        std::array<embree::Hit, kBatch> hits;
        for (int i = 0; i < queued; ++i)
          if ((hits[std::size_t(i)] = batch.hit(i)).found()) {
            const char* record = reinterpret_cast<const char*>(
                &bvh.triangle(hits[std::size_t(i)].geometry, hits[std::size_t(i)].primitive));
            __builtin_prefetch(record);
            __builtin_prefetch(record + sizeof(HitTriangle) - 1);
          }
        for (int i = 0; i < queued; ++i) {
          const auto [x, y, index, p] = keys[std::size_t(i)];
          Rng rng(std::uint32_t(x), std::uint32_t(y), std::uint32_t(index), seed);
          // One sample per pixel: the integrator writes the image pixel itself.
          const std::span<float> target = single ? result.image.pixel(x, y) : std::span<float>(sample);
          std::fill(target.begin(), target.end(), 0.0f);
          integrator->sample(batch.ray(i), hits[std::size_t(i)], rng, target, rays);
          // Any NaN or infinity: an all-ones exponent. Integer ORs, so the loop vectorizes.
          std::uint32_t nonfinite_channels = 0;
          for (const float v : target) nonfinite_channels |= std::uint32_t((~std::bit_cast<std::uint32_t>(v) & 0x7F800000u) == 0u);
          if (nonfinite_channels) {
            ++bad;
            if (single) std::fill(target.begin(), target.end(), 0.0f);  // no sample kept: the pixel is 0
            continue;
          }
          if (single) continue;
          PixelSum& a = acc[std::size_t(p)];
          float* sum = sums.data() + std::size_t(p) * channel_count;
          ++a.kept;
          a.objectid.add(sample[layout.objectid]);
          for (std::size_t c = 0; c < channel_count; ++c) sum[c] += sample[c];
          const double grey = (double(sample[layout.beauty[0]]) + sample[layout.beauty[1]] + sample[layout.beauty[2]]) / 3.0;
          a.s1 += grey;
          a.s2 += grey * grey;
        }
      }
      for (int p = 0; p < pixels && !single; ++p) {
        const PixelSum& a = acc[std::size_t(p)];
        const float* sum = sums.data() + std::size_t(p) * channel_count;
        std::span<float> out = result.image.pixel(tile.x0 + p % tile_width, tile.y0 + p / tile_width);
        if (a.kept == 1)  // x / 1 is x exactly: the mean of one sample is that sample
          std::copy(sum, sum + channel_count, out.begin());
        else
          for (std::size_t c = 0; c < channel_count; ++c) out[c] = a.kept ? sum[c] / float(a.kept) : 0.0f;
        out[layout.objectid] = a.objectid.winner();
        if (variance_channel >= 0)
          out[variance_channel] =
              a.kept > 1 ? float(std::max(0.0, (a.s2 / a.kept - (a.s1 / a.kept) * (a.s1 / a.kept)) / (a.kept - 1)))
                         : 0.0f;
      }
      primary_rays.fetch_add(rays.primary, std::memory_order_relaxed);
      shadow_rays.fetch_add(rays.shadow, std::memory_order_relaxed);
      secondary_rays.fetch_add(rays.secondary, std::memory_order_relaxed);
      nonfinite.fetch_add(bad, std::memory_order_relaxed);
      primary_visibility_ns.fetch_add(visibility_ns, std::memory_order_relaxed);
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
