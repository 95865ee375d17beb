// Coplanar and near-coincident surfaces (scenes/coplanar.json, issue 7): the
// green film floats 1e-4 above the floor and the red and blue patches, seen
// from 5–8 units. Whether the camera's depth buffer resolves it is the
// z-fighting under study (raster/camera_depth.h):
//   - z-fighting pixels: pixels whose object id in the ray-traced reference is
//     the film, as are all 8 neighbours (silhouettes excluded), where the
//     rasterizer shows another surface, as a fraction of such pixels.
// Along the view axis the film is ~1e-4/sin 25° ≈ 2.4e-4 in front of what
// lies under it. A standard (near → 0) depth of near n steps by z²·2⁻²⁴/n in
// unorm24: 2.9 mm at z = 7 with n = 1e-3, 12 times the gap; reversed float32
// by about z·2⁻²⁴ (0.4 µm) for any near.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render_both.h"

namespace duo {
namespace {

struct DepthCase {
  const char* name;
  test::SettingList settings;
};

const std::vector<DepthCase>& cases() {
  static const std::vector<DepthCase> all = {
      {"float32 reversed, fitted (default)", {}},
      {"float32 reversed, near 1e-3 far 1e5",
       {{"raster.near", 1e-3}, {"raster.far", 1e5}}},
      {"unorm24 reversed, near 1e-3 far 1e5",
       {{"raster.depth_format", "unorm24"}, {"raster.near", 1e-3}, {"raster.far", 1e5}}},
      {"float32 standard, near 1e-3 far 1e5",
       {{"raster.reversed_z", false}, {"raster.near", 1e-3}, {"raster.far", 1e5}}},
      {"unorm24 standard, near 1e-3 far 1e5",
       {{"raster.depth_format", "unorm24"}, {"raster.reversed_z", false}, {"raster.near", 1e-3}, {"raster.far", 1e5}}},
      {"unorm24 standard, fitted",
       {{"raster.depth_format", "unorm24"}, {"raster.reversed_z", false}}},
  };
  return all;
}

struct Fighting {
  int judged = 0, wrong = 0;
  double rate() const { return judged ? double(wrong) / judged : 0.0; }
};

class Coplanar : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = test::bundled_scene("coplanar");
    film_ = 0;
    for (const TriangleMesh& m : scene_.meshes)
      if (m.name == "green_film") film_ = float(m.object_id);
    reference_ = test::render_raytrace(scene_).image;
    std::printf("coplanar: z-fighting pixels on the film (its interior in the reference)\n");
    for (const DepthCase& c : cases()) {
      images_.push_back(test::render_raster(scene_, c.settings).image);
      fighting_.push_back(fighting(images_.back()));
      std::printf("  %-40s %6.2f %%  (%d of %d)\n", c.name, 100 * fighting_.back().rate(), fighting_.back().wrong,
                  fighting_.back().judged);
    }
  }

  static Fighting fighting(const Image& raster) {
    const int id = reference_.channel("objectid"), rid = raster.channel("objectid");
    Fighting f;
    for (int y = 1; y + 1 < reference_.height(); ++y)
      for (int x = 1; x + 1 < reference_.width(); ++x) {
        bool inside = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) inside &= reference_.at(x + dx, y + dy, id) == film_;
        if (!inside) continue;
        ++f.judged;
        f.wrong += raster.at(x, y, rid) != film_;
      }
    return f;
  }

  static inline Scene scene_;
  static inline float film_ = 0;
  static inline Image reference_;
  static inline std::vector<Image> images_;
  static inline std::vector<Fighting> fighting_;
};

// Reversed float32 resolves the 1e-4 gap whatever the planes: tolerance zero
// (the gap is ~500 depth steps). Measured when written: 0 of 9,100 film
// pixels, fitted and with near 1e-3 / far 1e5.
TEST_F(Coplanar, ReversedFloat32RemovesZFighting) {
  ASSERT_GT(fighting_[0].judged, 5000);  // the film's interior (9,100 pixels): the scene still frames it
  EXPECT_EQ(fighting_[0].wrong, 0) << cases()[0].name;
  EXPECT_EQ(fighting_[1].wrong, 0) << cases()[1].name;
}

// With near 1e-3 / far 1e5 only the pair removes it: standard unorm24 steps
// by 12 gaps here; standard float32 is no better (its values crowd near 1,
// where float spacing is unorm24's 2⁻²⁴); reversed unorm24 is worse (the
// reversal's gain lives in float's exponent, which unorm lacks: Reed 2015).
// Measured when written: 60.7 %, 60.7 % and 94.8 % of film pixels show
// another surface (and 0 % for standard unorm24 with fitted planes, near
// ≈ 1). Bound: above 20 % for each.
TEST_F(Coplanar, WithATinyNearEverythingButReversedFloat32ZFights) {
  for (std::size_t i : {std::size_t(2), std::size_t(3), std::size_t(4)})
    EXPECT_GT(fighting_[i].rate(), 0.20) << cases()[i].name;
}

// No flicker: the same frame twice is the same image, bit for bit, in every
// channel, for the default and for the z-fighting configuration (draw order
// and the depth test decide every tie the same way each run).
TEST_F(Coplanar, RasterOutputIsDeterministicBetweenRuns) {
  for (std::size_t i : {std::size_t(0), std::size_t(4)}) {
    const Image again = test::render_raster(scene_, cases()[i].settings).image;
    ASSERT_EQ(again.data().size(), images_[i].data().size());
    EXPECT_EQ(std::memcmp(again.data().data(), images_[i].data().data(), again.data().size() * sizeof(float)), 0)
        << cases()[i].name;
  }
}

}  // namespace
}  // namespace duo
