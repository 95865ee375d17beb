// Supersampling (--set aa=k): k × k samples at the stratum centres of each
// pixel, resolved on the GPU to the block mean in every channel and the
// object id most samples see; aa = 1 is exactly the unsupersampled render.
#include <array>
#include <vector>
#include <sstream>
#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "common/render/supersampling.h"
#include "common/scene/camera.h"
#include "common/scene/shapes.h"
#include "common/util/error.h"
#include "raster/raster_renderer.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

RenderResult render_with_aa(const Scene& scene, nlohmann::json aa) {
  Settings settings;
  settings.set("aa", std::move(aa));
  return render(scene, settings);
}

// Two flat emitters facing a 64² camera, their edges placed in film
// coordinates (pixels from the image's top-left corner) at fractions of a
// pixel chosen so each stratum centre, for k = 1 … 4, is covered or not by
// a clear margin (checked by Cards::margin):
//   card A (id 1) covers film x > 32.5625, y > 32.3125 (down and right of that corner);
//   card B (id 2) covers film x < 16.1875, y < 16.1875 (up and left of that corner).
// At k = 4 (centres at .125, .375, .625, .875) A's left column is half
// covered but not at the top-left stratum, its top row ¾ covered and not at
// the top-left; B's right column and bottom row are ¼ covered, at the top-left.
// Lit head-on by a directional light, so visibility is 1 wherever a card is.
struct Cards {
  static constexpr float ax = 32.5625f, ay = 32.3125f, bx = 16.1875f, by = 16.1875f;
  static constexpr glm::vec3 radiance_a{0.8f, 0.4f, 0.2f}, radiance_b{0.1f, 0.3f, 0.9f};
  Scene scene;

  Cards() {
    scene.camera = test::camera({0, 0, 4}, {0, 0, 0}, 64, 64, 45.0f);
    auto card = [&](float x0, float y0, float x1, float y1) {
      return make_quad({plane_point(x0, y0), plane_point(x0, y1), plane_point(x1, y1), plane_point(x1, y0)});
    };
    test::add_emitter(scene, card(ax, ay, 80.0f, 80.0f), radiance_a, "a");
    test::add_emitter(scene, card(-16.0f, -16.0f, bx, by), radiance_b, "b");
    scene.lights.push_back(test::directional("sun", {0, 0, -1}, glm::vec3(1.0f)));
    scene.environment.radiance = glm::vec3(0.0f);
  }

  // Where the primary ray through film (fx, fy) meets the cards' plane z = 0.
  glm::vec3 plane_point(float fx, float fy) const {
    const glm::vec3 d = primary_ray_direction(scene.camera, fx, fy);
    return scene.camera.position + d * (scene.camera.position.z / -d.z);
  }
  // The object id seen at film (fx, fy): 0 background.
  static int object_at(float fx, float fy) {
    if (fx > ax && fy > ay) return 1;
    if (fx < bx && fy < by) return 2;
    return 0;
  }
  // Distance in pixels from film (fx, fy) to the nearest card edge.
  static float margin(float fx, float fy) {
    return std::min({std::abs(fx - ax), std::abs(fy - ay), std::abs(fx - bx), std::abs(fy - by)});
  }
  // Stratum (sx, sy)'s centre of pixel (x, y) at aa = k, as the ray tracer places it.
  static glm::vec2 stratum_centre(int x, int y, int sx, int sy, int k) {
    return {float(x) + (float(sx) + 0.5f) / float(k), float(y) + (float(sy) + 0.5f) / float(k)};
  }
};

// What the resolve must give pixel (x, y) at aa = k: the strata's mean of
// beauty, normal.Z (1 on a card, which faces the camera; 0 on background),
// depth and visibility, and the strata's vote for the object id.
struct Expected {
  glm::vec3 beauty{0.0f};
  float coverage = 0.0f, depth = 0.0f, min_margin = 1e9f;
  int objectid = 0;
};

Expected expected(const Cards& cards, int x, int y, int k) {
  Expected e;
  ObjectIdVote vote;
  for (int sy = 0; sy < k; ++sy)
    for (int sx = 0; sx < k; ++sx) {
      const glm::vec2 f = Cards::stratum_centre(x, y, sx, sy, k);
      e.min_margin = std::min(e.min_margin, Cards::margin(f.x, f.y));
      const int id = Cards::object_at(f.x, f.y);
      vote.add(float(id));
      if (id == 0) continue;
      e.beauty += id == 1 ? Cards::radiance_a : Cards::radiance_b;
      e.coverage += 1.0f;
      e.depth += glm::length(cards.plane_point(f.x, f.y) - cards.scene.camera.position);
    }
  const float n = float(k * k);
  e.beauty /= n, e.coverage /= n, e.depth /= n;
  e.objectid = int(vote.winner());
  return e;
}

// Every pixel of the image against Expected. Coverage is exact: every
// stratum centre lies ≥ 1/64 pixel from an edge (asserted), far beyond GL's
// vertex snapping (llvmpipe's 8 subpixel bits: ≤ 1/512 of a supersampled
// pixel). So the only error is float rounding of k² ≤ 16 additions and one
// division, < 16 · 2⁻²⁴ ≈ 1e-6 of values ≤ 1; the depth bound is the
// rendered depth's own 1e-5 relative (render_test.cpp's DepthNormalAndIdOfKnownGeometry).
void expect_resolved(const Cards& cards, const Image& image, int k) {
  const int objectid = image.channel("objectid"), depth = image.channel("depth");
  const int normal_z = image.channel("normal.Z"), visibility = image.channel("visibility.sun");
  int wrong = 0;
  std::string first_wrong;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const Expected e = expected(cards, x, y, k);
      ASSERT_GE(e.min_margin, 1.0f / 64.0f) << "the scene's edges should keep clear of the strata at aa=" << k;
      auto near = [](float got, float want, float tolerance) { return std::abs(got - want) <= tolerance; };
      bool ok = near(image.at(x, y, normal_z), e.coverage, 1e-6f) &&
                near(image.at(x, y, visibility), e.coverage, 1e-6f) &&
                near(image.at(x, y, depth), e.depth, 1e-5f * e.depth + 1e-6f) &&
                image.at(x, y, objectid) == float(e.objectid);
      for (int c = 0; c < 3; ++c) ok = ok && near(image.at(x, y, c), e.beauty[c], 1e-6f);
      if (!ok && wrong++ == 0)
        first_wrong =
            "pixel " + std::to_string(x) + "," + std::to_string(y) + ": R " + std::to_string(image.at(x, y, 0)) +
            " (want " + std::to_string(e.beauty.r) + "), coverage " + std::to_string(image.at(x, y, normal_z)) +
            " / visibility " + std::to_string(image.at(x, y, visibility)) + " (want " + std::to_string(e.coverage) +
            "), depth " + std::to_string(image.at(x, y, depth)) + " (want " + std::to_string(e.depth) + "), objectid " +
            std::to_string(image.at(x, y, objectid)) + " (want " + std::to_string(e.objectid) + ")";
    }
  EXPECT_EQ(wrong, 0) << "aa=" << k << ", first: " << first_wrong;
}

TEST(RasterSupersampling, EdgePixelsAverageTheirStrata) {
  const Cards cards;
  for (int k : {2, 3, 4}) {
    const Image image = render_with_aa(cards.scene, k).image;
    ASSERT_EQ(image.width(), 64);
    ASSERT_EQ(image.height(), 64);
    expect_resolved(cards, image, k);
    test::save_if_failed(image, "supersampling_aa" + std::to_string(k));
    if (::testing::Test::HasFailure()) return;
  }
  // The fractions the scene was built for, spelled out at aa = 4.
  const Image image = render_with_aa(cards.scene, 4).image;
  EXPECT_NEAR(image.at(32, 40, 0), 0.5f * Cards::radiance_a.r, 1e-6f) << "A's left column: half covered";
  EXPECT_NEAR(image.at(40, 32, 0), 0.75f * Cards::radiance_a.r, 1e-6f) << "A's top row: 3/4 covered";
  EXPECT_NEAR(image.at(32, 32, 0), 0.375f * Cards::radiance_a.r, 1e-6f) << "A's corner: 6 of 16";
  EXPECT_NEAR(image.at(16, 8, 2), 0.25f * Cards::radiance_b.b, 1e-6f) << "B's right column: 1/4 covered";
}

TEST(RasterSupersampling, WithoutItEdgePixelsAreAllOrNothing) {
  const Cards cards;
  const Image image = render_with_aa(cards.scene, 1).image;
  expect_resolved(cards, image, 1);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const glm::vec3 beauty(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
      ASSERT_TRUE(beauty == glm::vec3(0.0f) || beauty == Cards::radiance_a || beauty == Cards::radiance_b)
          << "pixel " << x << "," << y << " is neither background nor a card";
    }
  test::save_if_failed(image, "supersampling_aa1");
}

TEST(RasterSupersampling, ObjectIdIsTheObjectMostStrataSee) {
  // At aa = 4 the stratum centres are at ⅛, ⅜, ⅝, ⅞ of the pixel. Each pixel
  // here is told apart from a resolve that took the top-left stratum (the
  // rule before the vote) or broke a tie the other way.
  const Image image = render_with_aa(Cards().scene, 4).image;
  const int objectid = image.channel("objectid");
  EXPECT_EQ(image.at(16, 8, objectid), 0.0f) << "B's right column: 4 of 16 strata on B, the top-left among them";
  EXPECT_EQ(image.at(8, 16, objectid), 0.0f) << "B's bottom row: 4 of 16 strata on B";
  EXPECT_EQ(image.at(16, 16, objectid), 0.0f) << "B's corner: only the top-left stratum is on B";
  EXPECT_EQ(image.at(32, 40, objectid), 0.0f) << "A's left column: 8 of 16 on A, a tie the background sees first";
  EXPECT_EQ(image.at(40, 32, objectid), 1.0f) << "A's top row: 12 of 16 on A, the top-left not";
  EXPECT_EQ(image.at(33, 33, objectid), 1.0f) << "inside A";
  test::save_if_failed(image, "supersampling_objectid");
}

// msaa=4 resolves each pixel from the driver's 4 sample positions (read
// back from the raster.msaa_positions metadata, GL's pixel coordinates: y up
// from the pixel's bottom). On the flat emitting cards every sample's beauty
// is its card's radiance, so each pixel must be the mean over the samples the
// cards cover, and its object id the samples' vote in the resolve's order
// (the 2 × 2 block's rows from the top). Every position of the standard
// pattern lies ≥ 1/16 pixel from the cards' edges.
TEST(RasterSupersampling, MsaaFourAveragesTheDriversSamplePositions) {
  const Cards cards;
  const RenderResult r = test::render_raster(cards.scene, {{"msaa", 4}});
  const Image& image = r.image;
  ASSERT_EQ(image.width(), 64);
  std::vector<glm::vec2> positions;
  std::istringstream text(image.metadata.at("raster.msaa_positions"));
  char open = 0, comma = 0, close = 0;
  glm::vec2 p;
  while (text >> open >> p.x >> comma >> p.y >> close) positions.push_back(p);
  ASSERT_EQ(positions.size(), 4u) << image.metadata.at("raster.msaa_positions");
  std::sort(positions.begin(), positions.end(), [](glm::vec2 a, glm::vec2 b) {
    return std::pair(a.y < 0.5f, a.x >= 0.5f) < std::pair(b.y < 0.5f, b.x >= 0.5f);  // top row first, left first
  });
  const int objectid = image.channel("objectid"), normal_z = image.channel("normal.Z");
  int wrong = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      glm::vec3 beauty(0.0f);
      float coverage = 0.0f;
      ObjectIdVote vote;
      for (const glm::vec2 q : positions) {
        const float fx = float(x) + q.x, fy = float(y) + 1.0f - q.y;
        ASSERT_GE(Cards::margin(fx, fy), 1.0f / 16.0f) << "sample " << q.x << "," << q.y << " too near an edge";
        const int id = Cards::object_at(fx, fy);
        vote.add(float(id));
        if (id == 0) continue;
        beauty += (id == 1 ? Cards::radiance_a : Cards::radiance_b) * 0.25f;
        coverage += 0.25f;
      }
      bool ok = std::abs(image.at(x, y, normal_z) - coverage) <= 1e-6f && image.at(x, y, objectid) == vote.winner();
      for (int c = 0; c < 3; ++c) ok = ok && std::abs(image.at(x, y, c) - beauty[c]) <= 1e-6f;
      wrong += !ok;
    }
  EXPECT_EQ(wrong, 0);
  // Quarters where the pattern was built for them: A's left column covers the
  // two samples right of x + ½, its top row the three below y + 0.3125 from the top.
  EXPECT_NEAR(image.at(32, 40, 0), 0.5f * Cards::radiance_a.r, 1e-6f);
  EXPECT_NEAR(image.at(40, 32, 0), 0.75f * Cards::radiance_a.r, 1e-6f);
  test::save_if_failed(image, "supersampling_msaa4");
}

TEST(RasterSupersampling, MsaaTakesOneOrFourAndNotWithAa) {
  const Cards cards;
  EXPECT_THROW(test::render_raster(cards.scene, {{"msaa", 2}}), InputError);
  EXPECT_THROW(test::render_raster(cards.scene, {{"msaa", 4}, {"aa", 2}}), InputError);
  EXPECT_EQ(test::render_raster(cards.scene, {{"msaa", 1}}).image.metadata.count("raster.msaa_positions"), 0u);
}

TEST(RasterSupersampling, AaOneIsBitIdenticalToNoSetting) {
  // Shadows, silhouettes and background: every channel bit for bit, and the
  // same passes (no resolve).
  const Scene scene = test::box_over_plane(test::directional("sun", {0.3f, -1.0f, 0.2f}, glm::vec3(2.0f)), 96);
  Settings none;
  const RenderResult plain = render(scene, none);
  const RenderResult one = render_with_aa(scene, 1);
  ASSERT_EQ(plain.image.channels(), one.image.channels());
  ASSERT_EQ(plain.image.data().size(), one.image.data().size());
  std::size_t different = 0;
  for (std::size_t i = 0; i < plain.image.data().size(); ++i)
    different +=
        std::bit_cast<std::uint32_t>(plain.image.data()[i]) != std::bit_cast<std::uint32_t>(one.image.data()[i]);
  EXPECT_EQ(different, 0u);
  ASSERT_EQ(plain.passes.size(), one.passes.size());
  for (std::size_t i = 0; i < plain.passes.size(); ++i) EXPECT_EQ(plain.passes[i].name, one.passes[i].name);
  EXPECT_EQ(one.image.metadata.at("raster.aa"), "1x1: pixel centre");
}

TEST(RasterSupersampling, ResolveIsItsOwnPass) {
  const RenderResult r = render_with_aa(Cards().scene, 4);
  std::vector<std::string> names;
  for (const PassTime& p : r.passes) names.push_back(p.name);
  // The cards are emitters, so area lights with shadow maps of their own (common/scene/area_light.h).
  EXPECT_EQ(names, (std::vector<std::string>{"gbuffer", "shadow.a", "shadow.b", "shadow.sun", "lighting_setup", "lighting",
                                              "resolve", "readback"}));
  EXPECT_EQ(r.image.metadata.at("raster.aa"), "4x4 stratum centres, box filter");
}

TEST(RasterSupersampling, OutOfRangeAaIsInputError) {
  const Scene scene = Cards().scene;
  for (const nlohmann::json& value :
       {nlohmann::json(0), nlohmann::json(65), nlohmann::json(-4), nlohmann::json(2.5), nlohmann::json("four")}) {
    try {
      render_with_aa(scene, value);
      FAIL() << "aa=" << value.dump() << " should be rejected";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--set aa"), std::string::npos) << e.what();
    }
  }
}

TEST(RasterSupersampling, RenderSizeBeyondTheGlLimitIsInputError) {
  // 64 × 1024 = 65536 exceeds any GL's limit (llvmpipe's is 16384, current desktop GPUs' 32768).
  Scene scene = Cards().scene;
  scene.camera.width = scene.camera.height = 1024;
  try {
    render_with_aa(scene, 64);
    FAIL() << "a 65536² frame should be rejected";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set aa=64"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("65536x65536"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace duo::raster
