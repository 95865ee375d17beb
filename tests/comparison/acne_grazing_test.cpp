// Shadow acne under a sun 5° above the horizon (scenes/acne-grazing.json): the
// artefact analysis must see the acne an unbiased shadow map makes, and see the
// default slope-scaled bias remove it.
#include <cstdio>

#include <gtest/gtest.h>

#include "common/metrics/comparison.h"
#include "render_both.h"

namespace duo {
namespace {

class AcneGrazing : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Scene scene = test::bundled_scene("acne-grazing");
    const RenderResult reference = test::render_raytrace(scene);
    const RenderResult biased = test::render_raster(scene);
    const RenderResult unbiased =
        test::render_raster(scene, {{"shadow.polygon_offset_factor", 0}, {"shadow.polygon_offset_units", 0}});
    const RenderResult pcf = test::render_raster(scene, {{"shadow.filter", "pcf"}, {"shadow.pcf_size", 5}});
    default_bias_ = new ShadowArtefacts(compare_images(reference.image, biased.image).shadows.at(0));
    no_bias_ = new ShadowArtefacts(compare_images(reference.image, unbiased.image).shadows.at(0));
    pcf_ = new ShadowArtefacts(compare_images(reference.image, pcf.image).shadows.at(0));
    for (const ShadowArtefacts* s : {default_bias_, no_bias_})
      std::printf("acne-grazing (%s): %zu facing pixels, acne %.3f %%, leak %.3f %%, floor-bin acne %.3f %%\n",
                  s == no_bias_ ? "no bias" : "default bias", s->facing_pixels, 100 * s->acne_rate,
                  100 * s->leak_rate, 100 * s->by_ndotl[0].acne_rate);
    // The reference's own shadow boundary pixels among the facing pixels.
    reference_boundary_fraction_ = double(no_bias_->by_boundary_distance[0].pixels) / double(no_bias_->facing_pixels);
    std::printf("acne-grazing: reference boundary pixels %.3f %% of facing pixels\n", 100 * reference_boundary_fraction_);
  }
  static void TearDownTestSuite() {
    delete default_bias_;
    delete no_bias_;
    delete pcf_;
  }
  static inline ShadowArtefacts* default_bias_ = nullptr;
  static inline ShadowArtefacts* no_bias_ = nullptr;
  static inline ShadowArtefacts* pcf_ = nullptr;
  static inline double reference_boundary_fraction_ = 0.0;
};

// Without bias each receiver texel compares its depth with its own surface's
// depth quantised over a texel, which at 5° varies by tan 85° ≈ 11 texel widths
// across it: about half the floor shadows itself. Bound: over a quarter of the
// facing pixels, and as much on the floor alone (N·L = sin 5° ≈ 0.09, the first
// bin). Measured: 46.3 % overall, 46.1 % on the floor (depth rounding makes even
// the casters' faces that squarely face the sun self-shadow about half the time).
TEST_F(AcneGrazing, UnbiasedMapShowsAcneOnTheGrazingFloor) {
  EXPECT_GT(no_bias_->acne_rate, 0.25);
  EXPECT_GT(no_bias_->by_ndotl[0].acne_rate, 0.25);
}

// With the default bias (slope factor 2, 4 depth steps) what is left is the
// hard map's texel quantisation along shadow edges: edge error, and no acne or
// leak 3+ px from the reference's boundary, nor partial acne (lit_deficit).
// Bounds: acne + leak below the reference's boundary pixels (counted at run
// time: 1.8 % of facing pixels), lit_deficit ≤ 0.005 (issue 19). Measured:
// acne 0, leak 0, lit_deficit 0, edge error 0.97 % of the edge band.
TEST_F(AcneGrazing, DefaultBiasLeavesOnlyEdgeQuantisation) {
  EXPECT_GT(reference_boundary_fraction_, 0.0);
  EXPECT_LT(default_bias_->acne_rate + default_bias_->leak_rate, reference_boundary_fraction_);
  EXPECT_LT(default_bias_->acne_rate, no_bias_->acne_rate / 100);
  EXPECT_LE(*default_bias_->lit_deficit, 0.005);
}

// PCF 5×5 averages 25 depth tests around the texel, some of them into the
// floor's own texels at the 5° grazing slope, so it dims most of the fully lit
// floor a little without turning it dark: acne_rate (at 0.5) misses it and
// lit_deficit sees it. Bound (issue 19): lit_deficit ≥ 0.03. Measured when
// written: 0.100, acne 0 %.
TEST_F(AcneGrazing, PcfDimsTheLitFloorWhichOnlyTheLitDeficitSees) {
  std::printf("acne-grazing (pcf 5x5): acne %.3f %%, lit deficit %.4f\n", 100 * pcf_->acne_rate, *pcf_->lit_deficit);
  EXPECT_GE(*pcf_->lit_deficit, 0.03);
  EXPECT_LT(pcf_->acne_rate, 0.01);
}

}  // namespace
}  // namespace duo
