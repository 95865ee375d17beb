// Metrics against hand-derived values.
#include <cmath>

#include <gtest/gtest.h>

#include "common/metrics/comparison.h"
#include "common/metrics/rmse.h"
#include "common/util/error.h"

namespace duo {
namespace {

Image flat(int w, int h, float value, float objectid, float visibility) {
  Image img(w, h, {"R", "G", "B", "objectid", "visibility.sun"});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto p = img.pixel(x, y);
      p[0] = p[1] = p[2] = value;
      p[3] = objectid;
      p[4] = visibility;
    }
  return img;
}

TEST(Metrics, RmseAndPsnrOfAConstantOffset) {
  Image a = flat(4, 4, 0.2f, 1, 1), b = flat(4, 4, 0.3f, 1, 1);
  EXPECT_NEAR(rmse(a, b, {"R", "G", "B"}), 0.1, 1e-7);
  EXPECT_NEAR(psnr(a, b, {"R", "G", "B"}), 20.0, 1e-5);  // 20·log10(1/0.1)
  EXPECT_TRUE(std::isinf(psnr(a, a, {"R", "G", "B"})));
}

TEST(Metrics, PsnrClampsToTheUnitRangeButRmseDoesNot) {
  Image a = flat(2, 2, 1.0f, 1, 1), b = flat(2, 2, 3.0f, 1, 1);
  EXPECT_NEAR(rmse(a, b, {"R"}), 2.0, 1e-7);
  EXPECT_TRUE(std::isinf(psnr(a, b, {"R"})));  // both clamp to 1
}

TEST(Metrics, MaskRestrictsThePixels) {
  Image a = flat(2, 1, 0.0f, 1, 1), b = flat(2, 1, 0.0f, 1, 1);
  b.pixel(1, 0)[0] = 1.0f;
  EXPECT_NEAR(rmse(a, b, {"R"}), std::sqrt(0.5), 1e-7);
  EXPECT_NEAR(rmse(a, b, {"R"}, PixelMask{1, 0}), 0.0, 1e-12);
  EXPECT_NEAR(rmse(a, b, {"R"}, PixelMask{0, 1}), 1.0, 1e-12);
}

TEST(Metrics, ComparisonCountsAgreementAndVisibilityOnSameObjectPixels) {
  // 10×1: pixels 0–7 see object 1 in both; 8 is background in both; 9 differs.
  Image ref = flat(10, 1, 0.5f, 1, 1), test = flat(10, 1, 0.5f, 1, 1);
  ref.pixel(8, 0)[3] = test.pixel(8, 0)[3] = 0;
  test.pixel(9, 0)[3] = 2;
  test.pixel(0, 0)[4] = 0.0f;  // acne-like: ref lit, test shadowed
  test.pixel(1, 0)[4] = 0.4f;  // below 0.5 counts as shadowed
  test.pixel(2, 0)[4] = 0.5f;  // 0.5 counts as lit
  test.pixel(9, 0)[4] = 0.0f;  // not counted: different objects
  Comparison c = compare_images(ref, test);
  EXPECT_DOUBLE_EQ(c.objectid_agreement, 0.9);
  ASSERT_EQ(c.shadows.size(), 1u);
  EXPECT_EQ(c.shadows[0].light, "sun");
  EXPECT_EQ(c.shadows[0].pixels, 8u);
  EXPECT_DOUBLE_EQ(c.shadows[0].visibility_disagreement, 2.0 / 8.0);
}

TEST(Metrics, ComparisonRejectsSizeMismatch) {
  EXPECT_THROW(compare_images(flat(2, 2, 0, 1, 1), flat(2, 3, 0, 1, 1)), InputError);
}

}  // namespace
}  // namespace duo
