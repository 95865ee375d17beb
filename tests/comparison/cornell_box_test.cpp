// The walking skeleton's comparison: the Cornell box (measured geometry) lit
// by a spot in place of its area light (test::spot_lit_cornell_box), so both
// backends evaluate the one shading contract for the same hard light,
// rasterized and ray traced at 512². The area-lit box: emitters_test.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "common/render/channels.h"
#include "common/image/image_io.h"
#include "common/metrics/comparison.h"
#include "common/metrics/pixel_mask.h"
#include "common/metrics/rmse.h"
#include "render_both.h"
#include "tests/support/scene_builders.h"

namespace duo {
namespace {

class CornellBox : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(test::spot_lit_cornell_box(test::bundled_scene("cornell-box")));
    raster_ = new RenderResult(test::render_raster(*scene_));
    reference_ = new RenderResult(test::render_raytrace(*scene_));
    comparison_ = new Comparison(compare_images(reference_->image, raster_->image));
    const ShadowArtefacts& s = comparison_->shadows.at(0);
    std::printf("cornell-box: objectid agreement %.4f %%, beauty RMSE %.5f, FLIP %.5f; shadow: %zu facing pixels, "
                "acne %.4f %%, leak %.4f %%, boundary mean %.2f px, Hausdorff %.1f px\n",
                100 * *comparison_->objectid_agreement, comparison_->beauty_value("rmse"),
                comparison_->beauty_value("flip"), s.facing_pixels, 100 * s.acne_rate, 100 * s.leak_rate,
                s.boundary_mean_px.value_or(-1), s.boundary_hausdorff_px.value_or(-1));
  }
  static void TearDownTestSuite() {
    delete comparison_;
    delete reference_;
    delete raster_;
    delete scene_;
  }
  // Leaves both images behind for a person to look at when an assertion fails.
  void TearDown() override {
    if (!HasFailure()) return;
    const auto dir = std::filesystem::temp_directory_path();
    write_image(raster_->image, dir / "cornell_box_raster.exr");
    write_image(reference_->image, dir / "cornell_box_raytrace.exr");
    std::printf("images written to %s/cornell_box_{raster,raytrace}.exr\n", dir.c_str());
  }

  static inline Scene* scene_ = nullptr;
  static inline RenderResult* raster_ = nullptr;
  static inline RenderResult* reference_ = nullptr;
  static inline Comparison* comparison_ = nullptr;
};

// The same projection in both backends: only pixels whose centre falls within
// float rounding of a silhouette edge may disagree. Measured: 99.9996 % (one pixel).
TEST_F(CornellBox, ObjectIdsAgreeOnAtLeast99_5Percent) {
  EXPECT_GE(comparison_->objectid_agreement.value(), 0.995);
}

// Where both backends see the same object and agree on the shadow test, they
// evaluate the one shading contract (common/shading/shading.glsl) on the same
// inputs, so only float rounding (GPU vs CPU, interpolated positions and normals)
// separates them. A modelling mismatch, such as a different cone falloff, normal or
// ambient term, would show as ≥ 1e-3. Bound 1e-4 per channel; measured: max
// 2.6e-6, RMSE 1.4e-7 over 244,223 pixels.
TEST_F(CornellBox, WhereVisibilityAgreesTheBeautyAgreesToRounding) {
  const Image& ref = reference_->image;
  const Image& test = raster_->image;
  PixelMask agree = same_object_mask(ref, test);
  const std::string vis = channels::visibility(scene_->lights.at(0).name);
  const int vr = ref.channel(vis), vt = test.channel(vis);
  double max_error = 0.0;
  for (int y = 0; y < ref.height(); ++y)
    for (int x = 0; x < ref.width(); ++x) {
      auto& flag = agree[std::size_t(y) * ref.width() + x];
      flag = flag && (ref.at(x, y, vr) >= 0.5f) == (test.at(x, y, vt) >= 0.5f);
      if (!flag) continue;
      for (int c = 0; c < 3; ++c) max_error = std::max(max_error, double(std::abs(ref.at(x, y, c) - test.at(x, y, c))));
    }
  EXPECT_GT(mask_count(agree), std::size_t(0.9 * ref.width() * ref.height()));
  EXPECT_LT(max_error, 1e-4);
  EXPECT_LT(rmse(ref, test, channels::beauty, agree), 1e-4);
}

// A hard shadow map quantises the shadow test to its texels; at 2048² the spot's
// texels are about one pixel wide on the floor, so the map can move a shadow edge
// by about a pixel and flip at most the reference's pixels along its shadow
// boundaries: 1,125 lit boundary pixels, 0.83 % of the 136,091 pixels facing the
// light. Bound 0.83 % for acne + leak; measured 0.098 % (acne 0.083 %, most of it
// on the tall block's face lit at 2.7°; leak 0.015 %).
TEST_F(CornellBox, ShadowMapDisagreesOnlyAlongShadowEdges) {
  ASSERT_EQ(comparison_->shadows.size(), 1u);
  const ShadowArtefacts& s = comparison_->shadows[0];
  EXPECT_LT(s.acne_rate + s.leak_rate, 0.0083);
}

// Every other pixel agrees to rounding (above), so the RMSE over the 244,357
// same-object pixels comes from the pixels whose visibility flips, each off by at
// most the light's direct radiance there; the brightest is the floor under the
// spot, (0.725/π)·10⁶/547.5² ≈ 0.77. With at most the 1,125 boundary pixels
// flipped (0.46 %), RMSE ≤ sqrt(0.0046·0.77²) ≈ 0.052. Measured: 0.0070.
TEST_F(CornellBox, BeautyRmseIsWithinTheShadowEdgeBound) {
  EXPECT_LT(comparison_->beauty_value("rmse"), 0.052);
}

// The Cornell box as shipped, with its area light: the ray tracer's shadows
// are soft (16 samples of the light per pixel), the rasterizer's hard, from
// the light's centroid (its stand-in: scenes/README.md). Most of what the
// stand-in gets wrong (acne, leak) is the penumbrae it cannot draw: pixels in
// the reference's penumbra (0 < visibility < 1) or within 2 pixels of it (16
// samples can read 0 or 1 at a penumbra's fringe). The rest is shadow-map
// acne, the artefact the scene exercises: measured when written, 950 of 979
// disagreeing pixels in penumbrae (acne 0.47 %, leak 0.067 % of 181,268
// facing pixels), and 29 (0.016 %) outside, a row of acne along the top edge
// of the tall block's front face (the spot-lit box has it too). Bounds: at
// least 90 % in penumbrae, at most 0.05 % of the facing pixels outside.
class CornellBoxAreaLight : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Scene scene = test::bundled_scene("cornell-box");
    raster_ = new RenderResult(test::render_raster(scene));
    reference_ = new RenderResult(test::render_raytrace(scene));
    comparison_ = new Comparison(compare_images(reference_->image, raster_->image));
  }
  static void TearDownTestSuite() {
    delete comparison_;
    delete reference_;
    delete raster_;
  }
  static inline RenderResult* raster_ = nullptr;
  static inline RenderResult* reference_ = nullptr;
  static inline Comparison* comparison_ = nullptr;
};

TEST_F(CornellBoxAreaLight, TheHardStandInDisagreesMostlyInPenumbrae) {
  const RenderResult& reference = *reference_;
  const Comparison& c = *comparison_;
  ASSERT_EQ(c.shadows.size(), 1u);
  const ShadowArtefacts& s = c.shadows[0];
  const Image& ref = reference.image;
  const int w = ref.width(), h = ref.height(), v = ref.channel("visibility.ceiling");
  auto penumbra_near = [&](int x, int y) {
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int u = std::clamp(x + dx, 0, w - 1), t = std::clamp(y + dy, 0, h - 1);
        const float value = ref.at(u, t, v);
        if (value > 0.0f && value < 1.0f) return true;
      }
    return false;
  };
  std::size_t disagree = 0, outside = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (s.classes[std::size_t(y) * w + x] != 0) {
        ++disagree;
        outside += penumbra_near(x, y) ? 0 : 1;
      }
  std::printf("cornell-box (area light): acne %.3f %%, leak %.3f %% of %zu facing pixels; %zu of %zu disagreeing "
              "pixels outside the penumbrae\n",
              100 * s.acne_rate, 100 * s.leak_rate, s.facing_pixels, outside, disagree);
  EXPECT_GT(disagree, 100u) << "the hard stand-in must miss some penumbra: the check could fail";
  EXPECT_GE(double(disagree - outside), 0.9 * double(disagree));
  EXPECT_LE(double(outside), 5e-4 * double(s.facing_pixels));
}

// The demo's shadow edges (issue 19): where the two images put the shadow
// edges, with speckles and thin rows of acne cleaned away (the row along the
// tall block's front face is acne_rate's). Bounds: p50 ≤ 1.5 px, p95 ≤ 3 px.
// Measured when written: p50 0, p95 3.0 (the hard stand-in's corners against
// the soft reference's 0.5 contour), Hausdorff 154.5 px (the acne row).
TEST_F(CornellBoxAreaLight, ShadowEdgesAgreeWithinAFewPixels) {
  const ShadowArtefacts& s = comparison_->shadows.at(0);
  std::printf("cornell-box (area light): boundary p50 %.1f px, p95 %.1f px, Hausdorff %.1f px\n", *s.boundary_p50_px,
              *s.boundary_p95_px, *s.boundary_hausdorff_px);
  EXPECT_LE(*s.boundary_p50_px, 1.5);
  EXPECT_LE(*s.boundary_p95_px, 3.0);
}

}  // namespace
}  // namespace duo
