// scenes/point-lamp.json: a point light's cube shadow map and Blinn-Phong
// highlights, rasterized and ray traced at the scene's 480 × 320. Both
// backends shade phong with one formula (common/shading/shading.glsl), so
// away from shadow edges they agree to rounding; the cube map's six faces may
// move a shadow edge by a texel (≈ 2 mm at the floor, a sixth of a pixel), so
// acne and leak stay on the reference's shadow boundary, seams included.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "common/render/channels.h"
#include "common/metrics/comparison.h"
#include "common/metrics/pixel_mask.h"
#include "render_both.h"

namespace duo {
namespace {

class PointLamp : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(test::bundled_scene("point-lamp"));
    raster_ = new RenderResult(test::render_raster(*scene_));
    reference_ = new RenderResult(test::render_raytrace(*scene_));
    comparison_ = new Comparison(compare_images(reference_->image, raster_->image));
  }
  static void TearDownTestSuite() {
    delete comparison_;
    delete reference_;
    delete raster_;
    delete scene_;
  }
  static inline Scene* scene_ = nullptr;
  static inline RenderResult* raster_ = nullptr;
  static inline RenderResult* reference_ = nullptr;
  static inline Comparison* comparison_ = nullptr;
};

// Same projection: measured 100 % (153,600 pixels). Bound 99.5 %, as the Cornell box's.
TEST_F(PointLamp, ObjectIdsAgree) { EXPECT_GE(comparison_->objectid_agreement.value(), 0.995); }

// Where both see the same object and agree on the shadow test, the phong
// highlights and diffuse terms are the same formulas on the same inputs, up
// to float rounding of the reconstructed point and normal, which the exponent
// (up to 120 here) amplifies: bound 1e-3 relative (plus 1e-5 absolute for
// black). Measured when written: max relative error 6.1e-5.
TEST_F(PointLamp, WhereVisibilityAgreesPhongAgreesToRounding) {
  const Image& ref = reference_->image;
  const Image& test = raster_->image;
  const PixelMask same = same_object_mask(ref, test);
  const int vr = ref.channel(channels::visibility("bulb")), vt = test.channel(channels::visibility("bulb"));
  double worst = 0.0;
  std::size_t compared = 0;
  for (int y = 0; y < ref.height(); ++y)
    for (int x = 0; x < ref.width(); ++x) {
      if (!same[std::size_t(y) * ref.width() + x] || (ref.at(x, y, vr) >= 0.5f) != (test.at(x, y, vt) >= 0.5f)) continue;
      ++compared;
      for (int c = 0; c < 3; ++c) {
        const double r = ref.at(x, y, c), t = test.at(x, y, c);
        worst = std::max(worst, std::abs(t - r) / (std::abs(r) + 1e-2));
      }
    }
  std::printf("point-lamp: %zu agreeing pixels, max relative beauty error %.3g\n", compared, worst);
  EXPECT_GT(compared, std::size_t(0.9 * ref.width() * ref.height()));
  EXPECT_LT(worst, 1e-3);
}

// Acne and leak only on the reference's shadow boundary (the bins of
// shadow_artefacts.h by distance to it): none 1 pixel or more away, and at
// most 0.1 % of the facing pixels in all. Measured when written: acne
// 0.003 %, leak 0.004 % of 145,371, all within a pixel of the boundary.
TEST_F(PointLamp, CubeShadowMapDisagreesOnlyOnShadowEdges) {
  ASSERT_EQ(comparison_->shadows.size(), 1u);
  const ShadowArtefacts& s = comparison_->shadows[0];
  std::printf("point-lamp: acne %.4f %%, leak %.4f %% of %zu facing pixels\n", 100 * s.acne_rate, 100 * s.leak_rate,
              s.facing_pixels);
  EXPECT_GT(s.facing_pixels, 100000u);
  EXPECT_LT(s.acne_rate + s.leak_rate, 0.001);
  for (const ArtefactBin& bin : s.by_boundary_distance)
    if (bin.lower >= 1.0) {
      EXPECT_EQ(bin.acne_rate, 0.0) << bin.lower << "–" << bin.upper << " px from the boundary";
      EXPECT_EQ(bin.leak_rate, 0.0) << bin.lower << "–" << bin.upper << " px from the boundary";
    }
}

}  // namespace
}  // namespace duo
