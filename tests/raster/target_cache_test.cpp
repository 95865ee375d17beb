// Render targets are reused across frames (raster/gl/target_cache.h): a
// repeated frame takes back the previous frame's targets instead of making
// new ones, draws the same image into their stale contents, and targets no
// frame asks for again are deleted.
#include <algorithm>

#include <gtest/gtest.h>

#include "raster/gl/target_cache.h"
#include "raster/raster_renderer.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

using test::box_over_plane;
using test::render_raster;

Scene lit_box(int size) {
  Light sun{.name = "sun", .type = LightType::Directional};
  sun.direction = glm::normalize(glm::vec3(0.4f, -1.0f, 0.3f));
  sun.irradiance = glm::vec3(2.0f);
  return box_over_plane(sun, size);
}

TEST(RasterTargetCache, ARepeatedFrameMakesNoTargetAndDrawsTheSameImage) {
  const Scene scene = lit_box(96);
  const Image first = render_raster(scene).image;
  const gl::target_cache::Stats before = gl::target_cache::stats();
  const Image second = render_raster(scene).image;
  const gl::target_cache::Stats after = gl::target_cache::stats();
  // Every target of the second frame came from the first: none was made.
  EXPECT_EQ(after.created, before.created);
  EXPECT_GT(after.reused, before.reused);
  // Stale contents do not show: every pass clears or overwrites what it reads.
  ASSERT_EQ(first.data().size(), second.data().size());
  EXPECT_TRUE(std::equal(first.data().begin(), first.data().end(), second.data().begin()));
}

TEST(RasterTargetCache, TargetsNoLaterFrameTakesAreDeleted) {
  render_raster(lit_box(160));
  const std::uint64_t after_160 = gl::target_cache::stats().free_bytes;
  // Frames of another size: the first may still take the 160² targets, the
  // second deletes them (no frame after theirs took them), and from then on
  // the cache holds one 64² frame's targets, the same every frame.
  render_raster(lit_box(64));
  render_raster(lit_box(64));
  const std::uint64_t after_two_64 = gl::target_cache::stats().free_bytes;
  render_raster(lit_box(64));
  EXPECT_EQ(gl::target_cache::stats().free_bytes, after_two_64);
  // The shadow map does not depend on the image size; the image-sized
  // targets (five RGBA32F G-buffer attachments among them) do.
  const std::uint64_t gbuffer_drop = 5u * 16u * (160u * 160u - 64u * 64u);
  EXPECT_GE(after_160, after_two_64 + gbuffer_drop) << "free bytes " << after_two_64 << " after 64² frames, "
                                                    << after_160 << " after a 160² one";
  EXPECT_LE(after_160, gl::target_cache::kMaxFreeBytes);
}

}  // namespace
}  // namespace duo::raster
