#include "raytrace/render_loop.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "raytrace/float_mode.h"

namespace duo::raytrace {
namespace {

int tiles_across(int width) { return (width + kTileSize - 1) / kTileSize; }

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
  tbb::parallel_for(tbb::blocked_range<int>(0, tile_count(width, height), 1),
                    [&](const tbb::blocked_range<int>& range) {
                      ScopedFlushDenormals flush;  // per task, restored after: TBB workers are shared
                      for (int i = range.begin(); i != range.end(); ++i)
                        render_tile(frame_tile(i, width, height));
                    });
}

}  // namespace duo::raytrace
