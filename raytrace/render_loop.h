#pragma once
// The frame loop, in the three layers of Embree's tutorials: pixel → 8×8 tile →
// frame. Tiles run in parallel on the calling thread's TBB task arena (the
// renderer sizes it). Every pixel is written by exactly one call that depends on
// nothing but (x, y), so the image is identical for any thread count and any
// schedule.
#include <functional>

namespace duo::raytrace {

inline constexpr int kTileSize = 8;  // pixels; a tile's rays are coherent and share BVH nodes

struct Tile {
  int x0, y0, x1, y1;  // the pixels [x0, x1) × [y0, y1)
};

int tile_count(int width, int height);
// Tile `index` of the frame in row-major order; edge tiles are clipped to the image.
Tile frame_tile(int index, int width, int height);

// Calls render_tile once for every tile, concurrently, in a spread order (not
// row by row: see render_loop.cpp), and returns when all are done. render_tile runs with flush-to-zero and denormals-are-zero set.
// A cancelled render (common/util/cancellation.h) skips the tiles left and throws Cancelled.
void parallel_for_tiles(int width, int height, const std::function<void(const Tile&)>& render_tile);

}  // namespace duo::raytrace
