// Supersampling makes the two backends agree at silhouettes: the rasterizer
// at aa=4 renders the G-buffer at the centres of each pixel's 4 × 4 strata and
// box-filters them, the film points and filter of the ray tracer's aa=4, so
// pixels an edge crosses get the same fractional coverage from both.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/shapes.h"
#include "render_both.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"

namespace duo {
namespace {

// A box and a sphere on a ground square under a sun, seen obliquely so
// that box edges, the sphere's curved outline and the ground's far edge
// against the sky all cross pixels at every angle and coverage.
Scene silhouette_scene() {
  Scene scene;
  scene.source = "aa_silhouettes";
  scene.camera = test::camera({6, 4.5f, 8}, {0, 0.8f, 0}, 160, 120, 40.0f);
  test::add_mesh(scene, test::ground({0, 0, 0}, 4.0f), test::add_material(scene, test::diffuse(glm::vec3(0.7f))),
                 "ground");
  test::add_mesh(scene, test::translated(make_box(glm::vec3(1.2f)), {-0.8f, 1.0f, 0.3f}),
                 test::add_material(scene, test::diffuse({0.6f, 0.2f, 0.1f})), "box");
  test::add_mesh(scene, test::translated(make_sphere(0.8f, 4), {1.0f, 0.8f, -0.6f}),
                 test::add_material(scene, test::diffuse({0.1f, 0.3f, 0.7f})), "sphere");
  scene.lights.push_back(test::directional("sun", {0.4f, -1.0f, -0.3f}, glm::vec3(2.5f)));
  scene.environment.radiance = glm::vec3(0.6f, 0.7f, 0.9f);
  return scene;
}

RenderResult raytrace_at(const Scene& scene, int aa) {
  Settings settings;
  settings.set("aa", aa);
  return raytrace::render(scene, settings);
}

// Silhouette pixels: the reference's 3 × 3 neighbourhood holds more than one
// object id.
std::vector<char> silhouette_pixels(const Image& reference) {
  const int id = reference.channel("objectid");
  const int w = reference.width(), h = reference.height();
  std::vector<char> silhouette(std::size_t(w) * std::size_t(h), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (reference.at(std::clamp(x + dx, 0, w - 1), std::clamp(y + dy, 0, h - 1), id) != reference.at(x, y, id))
            silhouette[std::size_t(y) * std::size_t(w) + std::size_t(x)] = 1;
  return silhouette;
}

struct Agreement {
  int pixels = 0;
  int disagreeing = 0;   // beauty off by more than kRounding in some channel
  int other_object = 0;  // objectid differs
  double mean = 0.0;     // mean over the pixels of the largest channel error
  double fraction() const { return pixels ? double(disagreeing) / pixels : 0.0; }
};

// The shading contract's float rounding between GPU and CPU (the Cornell box
// test's bound where both see the same object and shadow: measured 2.6e-6).
constexpr float kRounding = 1e-4f;

Agreement agreement(const Image& reference, const Image& test, const std::vector<char>& judged) {
  const int id = reference.channel("objectid");
  Agreement a;
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      if (!judged[std::size_t(y) * std::size_t(reference.width()) + std::size_t(x)]) continue;
      float e = 0.0f;
      for (int c = 0; c < 3; ++c) e = std::max(e, std::abs(reference.at(x, y, c) - test.at(x, y, c)));
      ++a.pixels;
      a.disagreeing += e > kRounding;
      a.other_object += reference.at(x, y, id) != test.at(x, y, id);
      a.mean += e;
    }
  if (a.pixels > 0) a.mean /= a.pixels;
  return a;
}

class AaSilhouette : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Scene scene = silhouette_scene();
    reference_ = new RenderResult(raytrace_at(scene, 4));
    raster_ = new RenderResult(test::render_raster(scene, {{"aa", 4}}));
    aliased_ = new RenderResult(test::render_raster(scene, {{"aa", 1}}));
    const RenderResult msaa = test::render_raster(scene, {{"msaa", 4}});
    const RenderResult centre_reference = raytrace_at(scene, 1);
    const std::vector<char> silhouettes = silhouette_pixels(reference_->image);
    supersampled_ = agreement(reference_->image, raster_->image, silhouettes);
    aliased_agreement_ = agreement(reference_->image, aliased_->image, silhouettes);
    centre_ = agreement(centre_reference.image, aliased_->image, silhouettes);
    msaa_ = agreement(reference_->image, msaa.image, silhouettes);
    for (const auto& [name, a] :
         {std::pair{"aa=4 both", supersampled_}, std::pair{"raster aa=1 vs reference aa=4", aliased_agreement_},
          std::pair{"aa=1 both", centre_}, std::pair{"raster msaa=4 vs reference aa=4", msaa_}})
      std::printf(
          "aa silhouettes, %s: %d pixels, beauty beyond %.0e on %d (%.2f %%), mean error %.2e; "
          "objectid differs on %d\n",
          name, a.pixels, double(kRounding), a.disagreeing, 100 * a.fraction(), a.mean, a.other_object);
  }
  static void TearDownTestSuite() {
    delete aliased_;
    delete raster_;
    delete reference_;
  }
  void TearDown() override {
    test::save_if_failed(reference_->image, "aa_silhouette_raytrace");
    test::save_if_failed(raster_->image, "aa_silhouette_raster");
  }

  static inline RenderResult* reference_ = nullptr;
  static inline RenderResult* raster_ = nullptr;
  static inline RenderResult* aliased_ = nullptr;
  static inline Agreement supersampled_, aliased_agreement_, centre_, msaa_;
};

// Same film points, same filter, same shading contract: a silhouette pixel
// can differ beyond rounding only through a single sample, worth 1/16 of a
// contrast, that the backends decide differently: one within float rounding
// (~1e-6 pixel) of an edge, which GL's rasterizer and Embree may place on
// either side, or one that the shadow map and the shadow ray disagree on (the
// shadow tests' subject; 1/16 of the sun's term is 0.031 here). Both are rare:
// bound under 1 % of the silhouette pixels, for the beauty and the object id
// (both vote the same way). Measured: beauty 4 of 1077 (0.37 %: samples on
// the ground's far edge and shadow-map samples by the box), object id 0.
TEST_F(AaSilhouette, SupersampledBackendsAgreeToASampleAtSilhouettes) {
  ASSERT_GT(supersampled_.pixels, 500) << "the scene should have silhouettes";
  EXPECT_LT(supersampled_.fraction(), 0.01);
  EXPECT_LT(supersampled_.other_object, supersampled_.pixels / 100);
}

// Against the same reference, the unsupersampled raster gives each silhouette
// pixel all or none of an object where the reference has the covered
// fraction: wrong by up to the contrast across the edge on every pixel an
// edge crosses, about half the silhouette pixels, where the supersampled pair
// differs on under 1 % (above). Bound: at least 20× fewer pixels beyond
// rounding and 20× less mean error with aa=4. Measured: 42.5 % of pixels and
// mean 0.047 at aa=1 against 0.37 % and 7.6e-5 at aa=4 (115× and 600×).
TEST_F(AaSilhouette, SupersamplingAgreesFarBetterThanAaOne) {
  EXPECT_GT(aliased_agreement_.fraction(), 0.2) << "the silhouette pixels should be ones an edge crosses";
  EXPECT_LT(supersampled_.fraction(), aliased_agreement_.fraction() / 20);
  EXPECT_LT(supersampled_.mean, aliased_agreement_.mean / 20);
}

// With aa = 1 both backends sample the pixel centre, so they agree at
// silhouettes for the same reason as the supersampled pair, one sample per
// pixel (both aliased alike). Bound: under 1 % of the silhouette pixels.
// Measured: 2 of 1077 (0.19 %, centres within rounding of the ground's far edge).
TEST_F(AaSilhouette, AtAaOneBothBackendsSampleThePixelCentre) { EXPECT_LT(centre_.fraction(), 0.01); }

// MSAA 4× resolves coverage at 4 sample positions (the driver's rotated grid,
// not the reference's 4 × 4 strata), so an edge pixel's coverage is quantised
// to quarters where the reference's is to sixteenths: closer to it than one
// sample per pixel, not as close as the same strata. Bound: mean silhouette
// error under half of aa=1's, and above the matched aa=4's. Measured: see the
// printed line (mean 0.0142 against 0.0465 at aa=1 and 7.6e-5 at aa=4 when written).
TEST_F(AaSilhouette, MsaaFourHalvesTheSilhouetteErrorOfOneSample) {
  ASSERT_GT(msaa_.pixels, 500);
  EXPECT_LT(msaa_.mean, aliased_agreement_.mean / 2);
  EXPECT_GT(msaa_.mean, supersampled_.mean);
}

// The beauty's alpha (A) is coverage: the fraction of the pixel's samples that
// see geometry, k/16 at aa = 4 in both backends, 1 inside shapes and 0 on the
// sky. Same strata, so the backends give the same fraction except where one
// sample lies within rounding of an edge (as the beauty above). Bound: equal on
// all but 1 % of the silhouette pixels, and fractional (0 < A < 1) on some of
// them (edges against the sky). Measured: see the printed line.
TEST_F(AaSilhouette, AlphaIsTheCoveredFractionInBothBackends) {
  const Image& ref = reference_->image;
  const Image& test = raster_->image;
  const int a = ref.channel("A"), id = ref.channel("objectid");
  ASSERT_EQ(test.channel("A"), a);
  const std::vector<char> silhouettes = silhouette_pixels(ref);
  int judged = 0, differing = 0, fractional = 0;
  for (int y = 0; y < ref.height(); ++y)
    for (int x = 0; x < ref.width(); ++x) {
      const float r = ref.at(x, y, a), t = test.at(x, y, a);
      ASSERT_EQ(r * 16.0f, std::round(r * 16.0f)) << "(" << x << ", " << y << ")";  // a count of sixteenths
      if (r == 0.0f) {  // no sample: the sky
        EXPECT_EQ(ref.at(x, y, id), 0.0f) << "(" << x << ", " << y << ")";
      }
      if (!silhouettes[std::size_t(y) * std::size_t(ref.width()) + std::size_t(x)]) continue;
      ++judged;
      differing += r != t;
      fractional += r > 0.0f && r < 1.0f;
    }
  std::printf("aa silhouettes, alpha: %d pixels, differs on %d, fractional on %d\n", judged, differing, fractional);
  EXPECT_LT(differing, judged / 100);
  EXPECT_GT(fractional, 20);
}

}  // namespace
}  // namespace duo
