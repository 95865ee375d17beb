// The pixel → tile → frame loop (raytrace/render_loop.h).
#include "raytrace/render_loop.h"

#include <atomic>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#if defined(__SSE__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

namespace duo::raytrace {
namespace {

TEST(RenderLoop, TilesCoverEveryPixelExactlyOnce) {
  for (auto [w, h] : {std::pair{1, 1}, {8, 8}, {13, 7}, {9, 17}, {512, 512}}) {
    std::vector<int> covered(std::size_t(w) * h, 0);
    for (int i = 0; i < tile_count(w, h); ++i) {
      const Tile t = frame_tile(i, w, h);
      ASSERT_LT(t.x0, t.x1);
      ASSERT_LT(t.y0, t.y1);
      EXPECT_LE(t.x1 - t.x0, kTileSize);
      EXPECT_LE(t.y1 - t.y0, kTileSize);
      for (int y = t.y0; y < t.y1; ++y)
        for (int x = t.x0; x < t.x1; ++x) ++covered.at(std::size_t(y) * w + x);
    }
    for (int c : covered) ASSERT_EQ(c, 1) << w << "x" << h;
  }
}

TEST(RenderLoop, RunsEveryTileOnceWithFlushToZeroSet) {
  const int w = 100, h = 37;
  std::vector<std::atomic<int>> runs(std::size_t(tile_count(w, h)));
  std::atomic<int> without_ftz{0};
  tbb::task_arena arena(2);
  arena.execute([&] {
    parallel_for_tiles(w, h, [&](const Tile& t) {
      ++runs[std::size_t((t.y0 / kTileSize) * ((w + kTileSize - 1) / kTileSize) + t.x0 / kTileSize)];
#if defined(__SSE__)
      if (_MM_GET_FLUSH_ZERO_MODE() != _MM_FLUSH_ZERO_ON || _MM_GET_DENORMALS_ZERO_MODE() != _MM_DENORMALS_ZERO_ON)
        ++without_ftz;
#endif
    });
  });
  for (const std::atomic<int>& r : runs) EXPECT_EQ(r.load(), 1);
  EXPECT_EQ(without_ftz.load(), 0);
#if defined(__SSE__)
  // ...and the calling thread, which ran tiles too, has its mode back.
  EXPECT_EQ(_MM_GET_FLUSH_ZERO_MODE(), _MM_FLUSH_ZERO_OFF);
#endif
}

// Tiles start in a spread order, so the tiles done at any moment are a fair
// sample of the frame and the progress ETA does not read low after a cheap sky
// (row order finished the top half first). On one thread the start order is
// the order seen: of the first tenth of tiles, the top half of the frame must
// hold about half (row order: all), and every tile still runs once.
TEST(RenderLoop, TilesStartSpreadOverTheFrame) {
  const int w = 512, h = 512, n = tile_count(w, h);
  std::vector<Tile> order;
  tbb::task_arena arena(1);
  arena.execute([&] { parallel_for_tiles(w, h, [&](const Tile& t) { order.push_back(t); }); });
  ASSERT_EQ(int(order.size()), n);
  int top = 0;
  for (int i = 0; i < n / 10; ++i) top += order[std::size_t(i)].y0 < h / 2;
  EXPECT_GT(top, n / 10 * 4 / 10);
  EXPECT_LT(top, n / 10 * 6 / 10);
}

}  // namespace
}  // namespace duo::raytrace
