// Beauty metrics: identities, symmetry, hand-computed values, and agreement
// with independent implementations (OpenImageIO's ImageBufAlgo::compare, run
// here; scikit-image's structural_similarity, values recorded below).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <OpenImageIO/imagebufalgo.h>

#include "common/metrics/beauty_metrics.h"
#include "common/metrics/comparison.h"
#include "common/metrics/rmse.h"
#include "common/util/error.h"

namespace duo {
namespace {

Image rgb(int w, int h, const std::function<float(int, int, int)>& f) {
  Image img(w, h, {"R", "G", "B"});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = f(x, y, c);
  return img;
}
Image flat(int w, int h, float v) { return rgb(w, h, [v](int, int, int) { return v; }); }

// A deterministic pseudo-random value in [0, 1) per (x, y, c, seed).
float hash01(int x, int y, int c, unsigned seed) {
  unsigned s = unsigned(x) * 73856093u ^ unsigned(y) * 19349663u ^ unsigned(c) * 83492791u ^ seed * 2654435761u;
  s ^= s >> 13, s *= 0x5bd1e995u, s ^= s >> 15;
  return float(s >> 8) / float(1u << 24);
}

double metric(const std::string& name, const Image& r, const Image& t, const PixelMask& mask = {}) {
  for (const MetricDefinition& m : beauty_metrics())
    if (m.name == name) return m.compute({r, t, mask}).value;
  throw std::runtime_error("no metric " + name);
}

OIIO::ImageBufAlgo::CompareResults oiio_compare(const Image& a, const Image& b) {
  OIIO::ImageSpec spec(a.width(), a.height(), 3, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf ba(spec), bb(spec);
  ba.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, a.data().data());
  bb.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, b.data().data());
  return OIIO::ImageBufAlgo::compare(ba, bb, 1e-6f, 1e-6f);
}

// OpenImageIO is the independent implementation: same values on the same pixels,
// within double-accumulation rounding (1e-9 relative). Both LDR pairs and an HDR
// pair (PSNR's peak is then the largest value, not 1).
TEST(Metrics, AgreeWithOpenImageIOCompare) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const float scale = seed == 3 ? 6.0f : 1.0f;
    const Image a = rgb(37, 23, [&](int x, int y, int c) { return scale * hash01(x, y, c, seed); });
    const Image b = rgb(37, 23, [&](int x, int y, int c) { return scale * hash01(x, y, c, seed + 10); });
    const OIIO::ImageBufAlgo::CompareResults o = oiio_compare(a, b);
    SCOPED_TRACE(seed);
    EXPECT_NEAR(metric("mae", a, b), o.meanerror, 1e-9 * o.meanerror);
    EXPECT_NEAR(metric("rmse", a, b), o.rms_error, 1e-9 * o.rms_error);
    EXPECT_NEAR(metric("max_error", a, b), o.maxerror, 1e-6 * o.maxerror);
    EXPECT_NEAR(metric("psnr", a, b), o.PSNR, 1e-6 * std::abs(o.PSNR));
  }
}

TEST(Metrics, IdenticalImagesHaveNoError) {
  const Image a = rgb(20, 20, [](int x, int y, int c) { return hash01(x, y, c, 7); });
  for (const char* m : {"mae", "mse", "rmse", "max_error", "relmse", "smape"}) EXPECT_EQ(metric(m, a, a), 0.0) << m;
  EXPECT_TRUE(std::isinf(metric("psnr", a, a)));
  EXPECT_NEAR(metric("ssim", a, a), 1.0, 1e-12);
}

TEST(Metrics, SymmetricWhereTheFormulaIs) {
  const Image a = rgb(24, 16, [](int x, int y, int c) { return hash01(x, y, c, 4); });
  const Image b = rgb(24, 16, [](int x, int y, int c) { return hash01(x, y, c, 5); });
  for (const char* m : {"mae", "mse", "rmse", "max_error", "psnr", "smape", "ssim"})
    EXPECT_NEAR(metric(m, a, b), metric(m, b, a), 1e-12) << m;
  EXPECT_NE(metric("relmse", a, b), metric("relmse", b, a));  // relative to the reference: not symmetric
}

TEST(Metrics, HandComputedValues) {
  const Image r = flat(8, 8, 0.5f), t = flat(8, 8, 0.6f);
  const double d = double(0.6f) - double(0.5f);
  EXPECT_NEAR(metric("mae", r, t), d, 1e-12);
  EXPECT_NEAR(metric("mse", r, t), d * d, 1e-12);
  EXPECT_NEAR(metric("rmse", r, t), d, 1e-12);
  EXPECT_NEAR(metric("psnr", r, t), 20.0 * std::log10(1.0 / d), 1e-9);  // peak 1: values in [0, 1]
  EXPECT_NEAR(metric("relmse", r, t), d * d / (0.25 + 0.01), 1e-12);
  EXPECT_NEAR(metric("smape", r, t), d / (0.6 + 0.5 + 0.01), 1e-7);  // |t| is 0.6f, not 0.6, in the denominator
  // Uniform images: no variance, so SSIM = (2 μr μt + C1) / (μr² + μt² + C1).
  const double c1 = 1e-4, mr = 0.5, mt = double(0.6f);
  EXPECT_NEAR(metric("ssim", r, t), (2 * mr * mt + c1) / (mr * mr + mt * mt + c1), 1e-9);
}

// scikit-image 0.19.3 (Debian python3-skimage), the same pixels generated in
// numpy: structural_similarity(ref, test, data_range=1, gaussian_weights=True,
// sigma=1.5, use_sample_covariance=False) gave 0.918920122 (texture pair) and
// 0.885196569 (edge pair). Tolerance 1e-6: float32 pixels, double arithmetic.
TEST(Metrics, SsimMatchesScikitImage) {
  const Image ref = rgb(64, 48, [](int x, int y, int) {
    return float(0.5 + 0.4 * std::sin(0.37 * x) * std::cos(0.21 * y));
  });
  const Image test = rgb(64, 48, [&](int x, int y, int c) {
    return float(double(ref.at(x, y, c)) * 0.8 + 0.1 * ((x * 7 + y * 13) % 11) / 10.0);
  });
  EXPECT_NEAR(metric("ssim", ref, test), 0.918920122, 1e-6);
  const Image edge_r = rgb(64, 48, [](int x, int, int) { return x >= 30 ? 0.9f : 0.1f; });
  const Image edge_t = rgb(64, 48, [](int x, int, int) { return x >= 31 ? 0.9f : 0.1f; });
  EXPECT_NEAR(metric("ssim", edge_r, edge_t), 0.885196569, 1e-6);
}

TEST(Metrics, MaskRestrictsThePixels) {
  Image a = flat(2, 1, 0.0f), b = flat(2, 1, 0.0f);
  for (int c = 0; c < 3; ++c) b.at(1, 0, c) = 1.0f;
  EXPECT_NEAR(metric("rmse", a, b), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(metric("rmse", a, b, PixelMask{1, 0}), 0.0, 1e-12);
  EXPECT_NEAR(metric("rmse", a, b, PixelMask{0, 1}), 1.0, 1e-12);
  EXPECT_NEAR(metric("max_error", a, b, PixelMask{1, 0}), 0.0, 1e-12);
}

Image with_ids(Image img, const std::vector<float>& ids) {
  Image out(img.width(), img.height(), {"R", "G", "B", "objectid"});
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = img.at(x, y, c);
      out.at(x, y, 3) = ids[std::size_t(y) * img.width() + x];
    }
  return out;
}

TEST(Comparison, DefaultMaskIsSameObjectAndCountsAgreement) {
  // 10×1: pixels 0–7 see object 1 in both; 8 is background in both; 9 differs.
  std::vector<float> ids_r(10, 1.0f), ids_t(10, 1.0f);
  ids_r[8] = ids_t[8] = 0;
  ids_t[9] = 2;
  Image r = with_ids(flat(10, 1, 0.5f), ids_r), t = with_ids(flat(10, 1, 0.5f), ids_t);
  for (int c = 0; c < 3; ++c) t.at(9, 0, c) = 5.0f;  // only on the excluded pixel
  const Comparison cmp = compare_images(r, t);
  EXPECT_DOUBLE_EQ(*cmp.objectid_agreement, 0.9);
  EXPECT_EQ(cmp.mask.pixels_compared, 8u);
  EXPECT_EQ(cmp.mask.pixels_excluded, 2u);
  EXPECT_EQ(cmp.beauty_value("max_error"), 0.0);
  EXPECT_GT(compare_images(r, t, {MaskSpec::parse("all")}).beauty_value("max_error"), 4.0);
  EXPECT_EQ(compare_images(r, t, {MaskSpec::parse("object=1")}).mask.pixels_compared, 8u);
  EXPECT_THROW(compare_images(r, t, {MaskSpec::parse("object=2")}), InputError);  // only in the test: no pixel
}

TEST(Comparison, MetricSelectionComputesOnlyWhatItNames) {
  Image r = rgb(24, 16, [](int x, int y, int c) { return 0.02f * float(x + y + c); });
  Image t = rgb(24, 16, [](int x, int y, int c) { return 0.02f * float(x + y + c) + (x > 12 ? 0.1f : 0.0f); });
  const Comparison every = compare_images(r, t);
  CompareOptions options;
  options.metrics = MetricSelection::parse("flip,mae");
  const Comparison two = compare_images(r, t, options);
  ASSERT_EQ(two.beauty.size(), 2u);
  // The same values as in the full comparison, in the table's order.
  EXPECT_EQ(two.beauty[0].first, "mae");
  EXPECT_EQ(two.beauty_value("mae"), every.beauty_value("mae"));
  EXPECT_EQ(two.beauty_value("flip"), every.beauty_value("flip"));
  EXPECT_EQ(two.flip_map, every.flip_map);
  EXPECT_THROW(two.beauty_value("hdrflip"), InputError);
  options.metrics = MetricSelection::parse("hdrflip");
  const Comparison hdr = compare_images(r, t, options);
  EXPECT_TRUE(hdr.flip_map.empty());
  EXPECT_TRUE(hdr.abs_error_map.empty());
  EXPECT_EQ(hdr.beauty_value("hdrflip"), every.beauty_value("hdrflip"));
  EXPECT_EQ(MetricSelection::parse("all").names.size(), 0u);  // everything
  try {
    MetricSelection::parse("flip,acne");
    FAIL() << "an unknown name is accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'acne'"), std::string::npos) << what;
    EXPECT_NE(what.find("hdrflip"), std::string::npos) << what;  // the valid names are listed
  }
}

TEST(Comparison, NonFinitePixelsAreCountedAndExcluded) {
  Image r = flat(4, 4, 0.5f), t = flat(4, 4, 0.5f);
  t.at(1, 1, 0) = std::numeric_limits<float>::quiet_NaN();
  r.at(2, 3, 2) = std::numeric_limits<float>::infinity();
  t.at(3, 3, 1) = 0.7f;
  const Comparison c = compare_images(r, t);
  EXPECT_EQ(c.mask.nonfinite_pixels, 2u);
  EXPECT_EQ(c.mask.pixels_compared, 14u);
  EXPECT_NEAR(c.beauty_value("mae"), (double(0.7f) - 0.5) / (14 * 3), 1e-9);
  for (const auto& [name, value] : c.beauty) EXPECT_TRUE(std::isfinite(value) || name == "psnr") << name;
}

TEST(Comparison, RejectsSizeMismatchMissingChannelsAndEmptyMasks) {
  EXPECT_THROW(compare_images(flat(2, 2, 0), flat(2, 3, 0)), SizeMismatchError);
  EXPECT_THROW(compare_images(Image(2, 2, {"Y"}), flat(2, 2, 0)), InputError);
  Image r = with_ids(flat(2, 1, 0.5f), {1, 1}), t = with_ids(flat(2, 1, 0.5f), {1, 1});
  EXPECT_THROW(compare_images(r, t, {MaskSpec::parse("object=3")}), InputError);
  EXPECT_THROW(MaskSpec::parse("object=x"), InputError);
}

}  // namespace
}  // namespace duo
