#include "raytrace/render_loop.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/util/cancellation.h"
#include "raytrace/float_mode.h"

namespace duo::raytrace {
namespace {

int tiles_across(int width) { return (width + kTileSize - 1) / kTileSize; }

// The order tiles start in: the k-th is k·stride mod n, the stride the odd
// number nearest n/φ made coprime to n, so the order is a permutation that
// spreads consecutive starts over the frame (a golden-ratio sequence). Tiles
// done so far are then a fair sample of the frame's cost, and the progress ETA
// holds from the first seconds (row order finishes a cheap sky first).
struct SpreadOrder {
  explicit SpreadOrder(int n) : n(n), stride(std::max<std::int64_t>(1, std::int64_t(double(n) * 0.6180339887498949)) | 1) {
    while (std::gcd(stride, std::int64_t(n)) != 1) stride += 2;
  }
  int operator()(int k) const { return int(std::int64_t(k) * stride % n); }
  std::int64_t n, stride;
};

}  // namespace

int tile_count(int width, int height) {
  return tiles_across(width) * ((height + kTileSize - 1) / kTileSize);
}

Tile frame_tile(int index, int width, int height) {
  const int x0 = (index % tiles_across(width)) * kTileSize;
  const int y0 = (index / tiles_across(width)) * kTileSize;
  return {x0, y0, std::min(x0 + kTileSize, width), std::min(y0 + kTileSize, height)};
}

void parallel_for_tiles(int width, int height, const std::function<void(const Tile&)>& render_tile) {
  // Grain of one tile: tiles cost very different amounts (background against
  // lit, shadowed geometry), so TBB's auto partitioner may split down to single
  // tiles to keep every thread busy.
  const SpreadOrder order(tile_count(width, height));
  tbb::parallel_for(tbb::blocked_range<int>(0, int(order.n), 1),
                    [&](const tbb::blocked_range<int>& range) {
                      ScopedFlushDenormals flush;  // per task, restored after: TBB workers are shared
                      for (int i = range.begin(); i != range.end(); ++i)
                        if (!cancel_requested()) render_tile(frame_tile(order(i), width, height));
                    });
  throw_if_cancelled();  // the tiles left were skipped: no image
}

}  // namespace duo::raytrace
