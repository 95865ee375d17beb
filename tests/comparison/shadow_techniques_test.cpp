// The rasterizer's shadow techniques against ray-traced visibility on the
// grazing-sun scene (scenes/acne-grazing.json: the floor is lit at 85° from
// its normal): what each bias method removes and leaves, what map resolution
// buys at shadow boundaries, and which filter reproduces a soft sun's penumbrae.
// Each bound says why it is what it is and what was measured when it was written.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/metrics/comparison.h"
#include "render_both.h"

namespace duo {
namespace {

using SettingList = std::vector<std::pair<std::string, nlohmann::json>>;

ShadowArtefacts sun_artefacts(const RenderResult& reference, const Scene& scene, const SettingList& settings,
                              const char* label) {
  const ShadowArtefacts s = compare_images(reference.image, test::render_raster(scene, settings).image).shadows.at(0);
  std::printf("%-28s acne %7.3f %%  leak %7.3f %%  visibility RMSE %.4f  boundary %.2f px\n", label,
              100 * s.acne_rate, 100 * s.leak_rate, s.visibility_rmse, s.boundary_mean_px.value_or(-1.0));
  return s;
}

class ShadowTechniques : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(test::bundled_scene("acne-grazing"));
    reference_ = new RenderResult(test::render_raytrace(*scene_));
    no_bias_ = new ShadowArtefacts(sun_artefacts(*reference_, *scene_, {{"shadow.bias", "none"}}, "none"));
  }
  static void TearDownTestSuite() {
    delete no_bias_;
    delete reference_;
    delete scene_;
  }
  static inline Scene* scene_ = nullptr;
  static inline RenderResult* reference_ = nullptr;
  static inline ShadowArtefacts* no_bias_ = nullptr;  // shadow.bias=none, which two tests judge against
};

// No bias at all: every receiver compares its depth with its own surface's
// depth, quantised over a texel that spans tan 85° ≈ 11 texels of depth slope:
// the floor shadows itself about half the time. Bound: over a quarter of the
// light-facing pixels. Measured when written: 46.3 %.
TEST_F(ShadowTechniques, NoBiasShowsHeavyAcne) {
  EXPECT_GT(no_bias_->acne_rate, 0.25);
}

// Slope-scaled polygon offset plus normal offset: the slope term covers the
// depth a tilted texel gains, the normal offset moves the lookup off the
// surface. Left: texel quantisation along the casters' shadow edges, so
// acne + leak stay below the reference's own boundary pixels (1.8 % of the
// facing pixels, counted at run time) and acne below 1 % of the unbiased rate.
// Measured when written (480×320, 2048² map): acne 0.050 %, leak 0.320 % (the
// normal offset's peter-panning: slope alone leaks 0.042 %).
TEST_F(ShadowTechniques, SlopeAndNormalOffsetRemoveAcneWithoutLeaking) {
  const ShadowArtefacts& none = *no_bias_;
  const ShadowArtefacts both =
      sun_artefacts(*reference_, *scene_, {{"shadow.bias", "slope+normal_offset"}}, "slope+normal_offset");
  const double boundary = double(none.by_boundary_distance[0].pixels) / double(none.facing_pixels);
  EXPECT_GT(boundary, 0.0);
  EXPECT_LT(both.acne_rate + both.leak_rate, boundary);
  EXPECT_LT(both.acne_rate, none.acne_rate / 100);
}

// A finer map puts the hard shadow's edge closer to the true one: the mean
// distance between the two boundaries falls at every doubling from 256² to
// 4096². Measured when written: 0.53, 0.25, 0.19, 0.17, 0.15 px (and acne +
// leak 0.62, 0.19, 0.10, 0.06, 0.03 %).
TEST_F(ShadowTechniques, FinerMapsBringTheShadowBoundaryCloser) {
  double previous = 1e30;
  for (const int resolution : {256, 512, 1024, 2048, 4096}) {
    const std::string label = "resolution " + std::to_string(resolution);
    const ShadowArtefacts s =
        sun_artefacts(*reference_, *scene_, {{"shadow.resolution", resolution}}, label.c_str());
    ASSERT_TRUE(s.boundary_mean_px.has_value()) << label;
    EXPECT_LT(*s.boundary_mean_px, previous) << label;
    previous = *s.boundary_mean_px;
  }
}

// A soft sun (1.5° angular radius): the ray tracer's visibility is the
// unoccluded fraction of 64 sampled directions, with penumbrae that widen with
// the distance from the caster. PCSS sizes its filter from the same angular
// radius; fixed 3×3 PCF blurs every edge by one texel. PCSS's visibility RMSE
// against the reference must be below PCF's by a clear margin (0.8×). PCSS
// runs with the receiver-plane bias: its blocker search reaches texels far
// from the receiver's own, and on a floor lit at 85° a flat bias lets the
// floor find itself as a blocker (with slope bias alone PCSS measured 0.045,
// worse than PCF). Measured when written: PCF 0.0394, PCSS 0.0209.
TEST_F(ShadowTechniques, PcssMatchesSoftShadowsBetterThanPcf) {
  Scene soft = *scene_;
  soft.lights.at(0).angular_radius_deg = 1.5f;
  const RenderResult reference = test::render_raytrace(soft, {{"raytrace.light_samples", 64}});
  const ShadowArtefacts pcf = sun_artefacts(reference, soft, {{"shadow.filter", "pcf"}, {"shadow.pcf_size", 3}}, "pcf 3x3");
  const ShadowArtefacts pcss = sun_artefacts(
      reference, soft, {{"shadow.filter", "pcss"}, {"shadow.bias", "slope+receiver_plane"}}, "pcss + receiver plane");
  EXPECT_LT(pcss.visibility_rmse, 0.8 * pcf.visibility_rmse);
}

}  // namespace
}  // namespace duo
