// Planar projected shadows (shadow.technique=planar) on scenes/acne-grazing.json,
// whose single floor is the receiver: against the ray tracer's visibility the
// floor agrees except along the shadows' outlines, while every shadow the
// casters throw on each other (or a caster on itself) is missed: the
// technique's blind spot, measured as leak on the non-floor pixels.
#include <cstdio>

#include <gtest/gtest.h>

#include "common/metrics/comparison.h"
#include "render_both.h"

namespace duo {
namespace {

struct Split {
  std::size_t floor = 0, floor_wrong = 0;     // analysed floor pixels; flips (acne, leak, edge error) among them
  std::size_t others = 0, others_leak = 0, others_acne = 0;  // flips the reference shadows / lights, edge band included
};

Split split_by_floor(const Image& reference, const Image& image, const ShadowArtefacts& s, float floor_id) {
  Split out;
  const int id = image.channel("objectid"), vis = reference.channel("visibility.sun");
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const std::uint8_t c = s.classes[std::size_t(y) * std::size_t(image.width()) + std::size_t(x)];
      if (image.at(x, y, id) == floor_id) {
        ++out.floor;
        out.floor_wrong += c != 0;
      } else if (image.at(x, y, id) != 0.0f) {
        ++out.others;
        const bool lit = reference.at(x, y, vis) >= 0.5f;
        out.others_leak += c != 0 && !lit;
        out.others_acne += c != 0 && lit;
      }
    }
  return out;
}

// Measured (480×320, llvmpipe): floor acne+leak 0.005 % of the floor's
// 106770 pixels (outline pixels, where the two backends' edges round
// differently), bound 0.1 %, well under the shadow map's edge-quantisation
// bound of acne_grazing_test.cpp (the reference's boundary pixels, 1.8 %);
// caster pixels: leak 10 of 8038 (the casters' shadows on each other are
// missed), bound > 0; acne 0 (planar never shadows a caster).
TEST(PlanarShadows, AgreeOnTheFloorAndLeakOnTheCasters) {
  const Scene scene = test::bundled_scene("acne-grazing");
  const RenderResult reference = test::render_raytrace(scene);
  const RenderResult planar = test::render_raster(scene, {{"shadow.technique", "planar"}});
  const ShadowArtefacts s = compare_images(reference.image, planar.image).shadows.at(0);
  const Split split = split_by_floor(reference.image, planar.image, s, 1.0f);  // the floor is the first shape
  std::printf("planar on acne-grazing: floor %zu px, wrong %.3f %%; casters %zu px, leak %zu, acne %zu\n",
              split.floor, 100.0 * double(split.floor_wrong) / double(split.floor), split.others,
              split.others_leak, split.others_acne);
  ASSERT_GT(split.floor, 10000u);
  EXPECT_LT(double(split.floor_wrong), 0.001 * double(split.floor));
  EXPECT_GT(split.others_leak, 0u);
  EXPECT_EQ(split.others_acne, 0u);
}

}  // namespace
}  // namespace duo
