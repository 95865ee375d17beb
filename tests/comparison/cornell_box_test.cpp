// The walking skeleton's comparison: the Cornell box (measured geometry, a spot
// light standing in for the area light) rasterized and ray traced at 512².
#include <cstdio>

#include <gtest/gtest.h>

#include "common/image/image_io.h"
#include "common/metrics/comparison.h"
#include "common/scene/scene_loader.h"
#include "raster/raster_renderer.h"
#include "raytrace/raytrace_renderer.h"

namespace duo {
namespace {

class CornellBox : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(load_scene(std::filesystem::path(DUO_SCENES_DIR) / "cornell-box.json"));
    Settings raster_settings, raytrace_settings;
    raster_ = new RenderResult(raster::render(*scene_, raster_settings));
    reference_ = new RenderResult(raytrace::render(*scene_, raytrace_settings));
    comparison_ = new Comparison(compare_images(reference_->image, raster_->image));
    std::printf("cornell-box: objectid agreement %.4f %%, beauty RMSE %.5f, PSNR %.2f dB, "
                "visibility disagreement %.4f %%\n",
                100 * comparison_->objectid_agreement, comparison_->beauty_rmse, comparison_->beauty_psnr,
                100 * comparison_->shadows.at(0).visibility_disagreement);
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
// float rounding of a silhouette edge may disagree. The box's silhouettes cross
// about 6·512 pixels of 512² (≈ 1.2 %), and almost all of those agree.
TEST_F(CornellBox, ObjectIdsAgreeOnAtLeast99_5Percent) {
  EXPECT_GE(comparison_->objectid_agreement, 0.995);
}

TEST_F(CornellBox, BeautyRmseIsWithinTheShadowMapBound) {
  EXPECT_LT(comparison_->beauty_rmse, BOUND_TO_MEASURE);
}

}  // namespace
}  // namespace duo
