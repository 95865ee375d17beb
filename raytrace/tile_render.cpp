#include "raytrace/tile_render.h"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>

#include "common/render/supersampling.h"
#include "common/util/cancellation.h"

namespace duo::raytrace {
namespace {

using Clock = std::chrono::steady_clock;

// A pixel's running sums. Samples are added to their pixel in the order of
// the single-pixel loop (stratum, then j), so the sums are the same floats
// whichever batch a sample was traced in.
struct PixelSum {
  double s1 = 0.0, s2 = 0.0;  // Σ grey, Σ grey² of the kept samples' beauty
  int kept = 0;
  ObjectIdVote objectid;
};

// Where a queued sample belongs.
struct SampleKey {
  int x, y, index, pixel;  // index: stratum·per_stratum + j; pixel: within the tile
};

constexpr int kBatch = kTileSize * kTileSize;
static_assert(kBatch <= embree::CoherentRays::kCapacity);

// One camera sample shaded from its hit into `target`; false when a channel
// is NaN or infinite (the sample is then not kept).
bool shade_sample(const FrameSampling& f, const embree::CoherentRays& batch, int i, const embree::Hit& hit,
                  const SampleKey& key, std::span<float> target, RayCount& rays) {
  Rng rng(std::uint32_t(key.x), std::uint32_t(key.y), std::uint32_t(key.index), f.seed);
  std::fill(target.begin(), target.end(), 0.0f);
  f.integrator.sample(batch.ray(i), hit, rng, target, rays);
  // Any NaN or infinity: an all-ones exponent. Integer ORs, so the loop vectorizes.
  std::uint32_t nonfinite_channels = 0;
  for (const float v : target) nonfinite_channels |= std::uint32_t((~std::bit_cast<std::uint32_t>(v) & 0x7F800000u) == 0u);
  return nonfinite_channels == 0;
}

// A pixel's value from its sums: the kept samples' mean, the voted object id
// and, where the integrator has the channel, the variance of the mean's grey.
void resolve_pixel(const FrameSampling& f, const PixelSum& a, const float* sum, std::span<float> out) {
  const std::size_t channel_count = out.size();
  if (a.kept == 1)  // x / 1 is x exactly: the mean of one sample is that sample
    std::copy(sum, sum + channel_count, out.begin());
  else
    for (std::size_t c = 0; c < channel_count; ++c) out[c] = a.kept ? sum[c] / float(a.kept) : 0.0f;
  out[f.layout.objectid] = a.objectid.winner();
  if (f.variance_channel >= 0)
    out[f.variance_channel] =
        a.kept > 1 ? float(std::max(0.0, (a.s2 / a.kept - (a.s1 / a.kept) * (a.s1 / a.kept)) / (a.kept - 1))) : 0.0f;
}

}  // namespace

std::vector<glm::vec2> stratum_centres(int aa) {
  std::vector<glm::vec2> centres;
  centres.reserve(std::size_t(aa) * std::size_t(aa));
  for (int row = 0; row < aa; ++row)
    for (int column = 0; column < aa; ++column)
      centres.emplace_back((float(column) + 0.5f) / float(aa), (float(row) + 0.5f) / float(aa));
  return centres;
}

void render_tile(const FrameSampling& f, const Tile& tile, Image& image, TileCounts& counts) {
  const bool single = f.samples_per_pixel == 1;  // no sums: the mean of one sample is that sample
  const std::size_t channel_count = std::size_t(image.channel_count());
  const int tile_width = tile.x1 - tile.x0;
  const int pixels = tile_width * (tile.y1 - tile.y0);
  std::array<PixelSum, kTileSize * kTileSize> acc{};
  std::vector<float> sums(single ? 0 : std::size_t(pixels) * channel_count, 0.0f), sample(channel_count);
  // Camera rays are generated and traced kBatch at a time as one coherent
  // stream (the primary-visibility stage, timed), then each sample is shaded
  // from its hit. A cursor walks the tile's samples in order (pixel, stratum,
  // j) by increments, without integer divisions.
  embree::CoherentRays batch(f.scene.camera.position);
  std::array<SampleKey, kBatch> keys;
  int cx = tile.x0, cy = tile.y0, stratum = 0, j = 0, pixel = 0;
  const std::int64_t total = std::int64_t(pixels) * f.samples_per_pixel;  // up to 2^30: 64 bits
  for (std::int64_t first = 0; first < total; first += kBatch) {
    if (cancel_requested()) return;  // the render loop then throws: a tile left half-done is never seen
    const int queued = int(std::min<std::int64_t>(kBatch, total - first));
    const Clock::time_point visibility_start = Clock::now();
    for (int i = 0; i < queued; ++i) {
      keys[std::size_t(i)] = {cx, cy, stratum * f.per_stratum + j, pixel};
      const glm::vec2 film = glm::vec2(float(cx), float(cy)) + f.stratum_centre[std::size_t(stratum)];
      batch.set_direction(i, f.primary.direction(film.x, film.y));
      if (++j < f.per_stratum) continue;
      j = 0;
      if (++stratum < f.aa * f.aa) continue;
      stratum = 0;
      ++pixel;
      if (++cx == tile.x1) cx = tile.x0, ++cy;
    }
    f.bvh.bvh.intersect(batch, queued);
    counts.visibility_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - visibility_start).count();
    counts.rays.primary += std::uint64_t(queued);
    // Every hit's triangle record is fetched before any is shaded, so the
    // cache misses overlap instead of stalling one sample each.
    std::array<embree::Hit, kBatch> hits;
    for (int i = 0; i < queued; ++i)
      if ((hits[std::size_t(i)] = batch.hit(i)).found()) {
        const char* record = reinterpret_cast<const char*>(
            &f.bvh.triangle(hits[std::size_t(i)].geometry, hits[std::size_t(i)].primitive));
        __builtin_prefetch(record);
        __builtin_prefetch(record + sizeof(HitTriangle) - 1);
      }
    for (int i = 0; i < queued; ++i) {
      const SampleKey& key = keys[std::size_t(i)];
      // One sample per pixel: the integrator writes the image pixel itself.
      const std::span<float> target = single ? image.pixel(key.x, key.y) : std::span<float>(sample);
      if (!shade_sample(f, batch, i, hits[std::size_t(i)], key, target, counts.rays)) {
        ++counts.nonfinite;
        if (single) std::fill(target.begin(), target.end(), 0.0f);  // no sample kept: the pixel is 0
        continue;
      }
      if (single) continue;
      PixelSum& a = acc[std::size_t(key.pixel)];
      float* sum = sums.data() + std::size_t(key.pixel) * channel_count;
      ++a.kept;
      a.objectid.add(sample[f.layout.objectid]);
      for (std::size_t c = 0; c < channel_count; ++c) sum[c] += sample[c];
      const double grey =
          (double(sample[f.layout.beauty[0]]) + sample[f.layout.beauty[1]] + sample[f.layout.beauty[2]]) / 3.0;
      a.s1 += grey;
      a.s2 += grey * grey;
    }
  }
  for (int p = 0; p < pixels && !single; ++p)
    resolve_pixel(f, acc[std::size_t(p)], sums.data() + std::size_t(p) * channel_count,
                  image.pixel(tile.x0 + p % tile_width, tile.y0 + p / tile_width));
}

}  // namespace duo::raytrace
