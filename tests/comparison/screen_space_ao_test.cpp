// Screen-space AO (ao.technique=ssao | gtao; raster/ao/screen_space_ao.h)
// against the ray tracer's `ao` (raytrace/integrators/ao.cpp) with the same
// ao.radius, over the pixels both see the same object in: GTAO's horizon
// integral beats SSAO's volume estimate at an equal tap count, and neither
// sees an occluder outside the frame, which the ray tracer does.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "common/metrics/ao_artefacts.h"
#include "common/metrics/pixel_mask.h"
#include "render_both.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"

namespace duo {
namespace {

using SettingList = std::vector<std::pair<std::string, nlohmann::json>>;

constexpr float kRadius = 0.5f;  // world units: the creases' occlusion spans ~10 pixels at 128²
constexpr int kSize = 128;       // pixels: small, so both backends render in well under a second
constexpr int kReferenceSpp = 256;  // AO rays per pixel: noise σ ≤ 0.5/√256 = 0.03 per pixel

// A 0.8-unit box on a 4 × 4 floor in front of a corner of two walls, seen
// from above and in front: contact creases, a box-on-floor crease, the
// corner's three-way crease, and open floor.
Scene box_in_corner() {
  Scene s;
  const std::uint32_t grey = test::add_material(s, test::diffuse(glm::vec3(0.6f)));
  test::add_mesh(s, test::ground({0, 0, 0}, 2.0f), grey, "floor");
  test::add_mesh(s, make_quad({glm::vec3(-2, 0, -2), glm::vec3(2, 0, -2), glm::vec3(2, 2, -2), glm::vec3(-2, 2, -2)}),
                 grey, "back");
  test::add_mesh(s, make_quad({glm::vec3(-2, 0, 2), glm::vec3(-2, 0, -2), glm::vec3(-2, 2, -2), glm::vec3(-2, 2, 2)}),
                 grey, "left");
  test::add_mesh(s, test::translated(make_box(glm::vec3(0.8f)), {-0.4f, 0.4f, -0.4f}), grey, "box");
  s.camera = test::camera({2.2f, 2.6f, 3.2f}, {-0.6f, 0.3f, -0.6f}, kSize, kSize, 50.0f);
  return s;
}

SettingList ao_settings(const std::string& technique, int samples, SettingList more = {}) {
  more.insert(more.begin(), {{"ao.technique", technique}, {"ao.radius", kRadius}, {"ao.samples", samples}});
  return more;
}

// The ray tracer's ao integrator (render_both.h's helper runs Whitted).
RenderResult reference_ao(const Scene& scene) {
  Settings s;
  s.set("ao.radius", kRadius);
  s.set("spp", kReferenceSpp);
  return raytrace::render(scene, s, {.integrator = "ao", .progress = false});
}

AoErrors ao_errors(const Image& reference, const Image& test) {
  return analyse_ao(reference, test, same_object_mask(reference, test)).value();
}

double pass_ms(const RenderResult& r, const std::string& name) {
  for (const PassTime& p : r.passes)
    if (p.name == name) return p.ms;
  return -1.0;
}

// The ao channel's mean over the pixels `mask` selects.
double mean_ao(const Image& image, const PixelMask& mask) {
  const int c = image.channel("ao");
  double sum = 0.0;
  std::size_t n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (mask[std::size_t(y) * std::size_t(image.width()) + std::size_t(x)]) sum += image.at(x, y, c), ++n;
  return sum / double(n);
}

// Measured (128², llvmpipe, ao.radius 0.5, blur radius 2, reference 256
// spp), RMSE over the 14 201 same-object pixels:
//   taps   8: ssao 0.093, gtao 0.047    16: 0.093, 0.033    32: 0.093, 0.029
// (no AO at all, 1 everywhere: 0.14). SSAO's error is its bias (+0.036: it
// counts occluded volume, not occluded cosine-weighted directions), so more
// taps do not lower it; GTAO integrates the ray tracer's quantity and its
// error is noise and the blur. Bounds: GTAO below 0.8 × SSAO at every count
// (measured ratio ≤ 0.5), below 0.05 at 16 taps (measured with a sign slip
// in the normal's slice angle: 0.49; with the slice frame's up mirrored:
// 0.42); SSAO below "no AO" (0.122).
TEST(ScreenSpaceAo, GtaoBeatsSsaoAtEqualSampleCount) {
  const Scene scene = box_in_corner();
  const RenderResult reference = reference_ao(scene);
  Image none = reference.image;  // the reference with ao = 1 everywhere: no occlusion
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) none.at(x, y, none.channel("ao")) = 1.0f;
  const double no_ao = ao_errors(reference.image, none).rmse;
  for (int taps : {8, 16, 32}) {
    const RenderResult ssao = test::render_raster(scene, ao_settings("ssao", taps));
    const RenderResult gtao = test::render_raster(scene, ao_settings("gtao", taps));
    const AoErrors s = ao_errors(reference.image, ssao.image), g = ao_errors(reference.image, gtao.image);
    std::printf("%d taps: ssao rmse %.4f bias %+.4f (%.2f + %.2f ms), gtao rmse %.4f bias %+.4f (%.2f + %.2f ms), "
                "%zu px; no AO %.4f\n",
                taps, s.rmse, s.bias, pass_ms(ssao, "ssao"), pass_ms(ssao, "ao_blur"), g.rmse, g.bias,
                pass_ms(gtao, "gtao"), pass_ms(gtao, "ao_blur"), g.pixels, no_ao);
    ASSERT_GT(g.pixels, std::size_t(kSize * kSize / 2));
    EXPECT_LT(g.rmse, 0.8 * s.rmse) << taps << " taps";
    EXPECT_LT(s.rmse, no_ao) << taps << " taps";
    if (taps == 16) {
      EXPECT_LT(g.rmse, 0.05);
    }
    EXPECT_GE(pass_ms(gtao, "gtao"), 0.0);  // each pass is timed under its name
    EXPECT_GE(pass_ms(gtao, "ao_blur"), 0.0);
    EXPECT_GE(pass_ms(ssao, "ssao"), 0.0);
    if (taps != 16) continue;
    for (const auto& [image, name] : {std::pair{&reference.image, "reference"}, {&ssao.image, "ssao"}, {&gtao.image, "gtao"}}) {
      test::maybe_write(*image, std::string("screen_space_ao_") + name);
      test::save_if_failed(*image, std::string("screen_space_ao_") + name);
    }
  }
}

// Halos, on ao-crevices at the suite's 320 × 240 and ao.radius 1: where a
// nearer surface is close by on screen (the halo band of ao_artefacts.h: the
// box's and the stairs' silhouettes over what lies well behind them), SSAO's
// volume estimate counts the nearer surface as occluding the far one; GTAO's
// horizons fall off with distance. The halo rate (over-occlusion by more than
// 0.1 within the band) separates them. Reference 256 rays per pixel (σ 0.03:
// noise alone crosses 0.1 on ~0.1 % of pixels). Measured when written:
// SSAO halo 4.6 %, GTAO 0.07 % of the band's 1377 pixels; their
// over-occlusion rates over the whole image 0.11 % and 0.02 %. Bounds: SSAO
// above 2 %, GTAO below 1 %.
TEST(ScreenSpaceAo, SsaoDrawsHalosGtaoDoesNot) {
  Scene scene = test::bundled_scene("ao-crevices");
  scene.camera.width = 320;
  scene.camera.height = 240;
  Settings settings;
  settings.set("ao.radius", 1.0);
  settings.set("spp", 256);
  const Image reference = raytrace::render(scene, settings, {.integrator = "ao", .progress = false}).image;
  const SettingList ssao = {{"ao.technique", "ssao"}, {"ao.radius", 1.0}}, gtao = {{"ao.technique", "gtao"}, {"ao.radius", 1.0}};
  const AoErrors s = ao_errors(reference, test::render_raster(scene, ssao).image);
  const AoErrors g = ao_errors(reference, test::render_raster(scene, gtao).image);
  std::printf("ao-crevices halo band %zu px: ssao halo %.3f %% (over-occlusion %.3f %%), gtao halo %.3f %% "
              "(over-occlusion %.3f %%)\n",
              s.halo_band_pixels, 100 * s.halo_rate.value_or(-1), 100 * s.over_occlusion_rate,
              100 * g.halo_rate.value_or(-1), 100 * g.over_occlusion_rate);
  ASSERT_GT(s.halo_band_pixels, 500u);
  EXPECT_GT(*s.halo_rate, 0.02);
  EXPECT_LT(*g.halo_rate, 0.01);
}

// GTAO's two options only ever brighten: the thickness heuristic lowers
// horizons, and the multi-bounce fit is max(x, fit(x)). Measured mean ao
// (same-object pixels, 16 taps): plain 0.9566, thickness 0.5 0.9607,
// multibounce (albedo 0.6) 0.9785. The bounds ask only for a rise: the
// renders are deterministic (fixed per-pixel noise), so any rise is the option's.
TEST(ScreenSpaceAo, GtaoThicknessAndMultibounceBrighten) {
  const Scene scene = box_in_corner();
  const RenderResult plain = test::render_raster(scene, ao_settings("gtao", 16));
  const RenderResult thick = test::render_raster(scene, ao_settings("gtao", 16, {{"ao.thickness", 0.5}}));
  const RenderResult bounce = test::render_raster(scene, ao_settings("gtao", 16, {{"ao.multibounce", true}}));
  const PixelMask mask = same_object_mask(plain.image, plain.image);
  const double a = mean_ao(plain.image, mask), t = mean_ao(thick.image, mask), m = mean_ao(bounce.image, mask);
  std::printf("gtao mean ao: plain %.4f, thickness 0.5 %.4f, multibounce %.4f\n", a, t, m);
  EXPECT_GT(t, a);
  EXPECT_GT(m, a);
  EXPECT_NE(plain.image.metadata.at("raster.ao").find("thickness=0"), std::string::npos);
  EXPECT_NE(bounce.image.metadata.at("raster.ao").find("multibounce=on"), std::string::npos);
}

// A floor seen from straight above, and a 2-unit wall standing 0.1 units
// beyond the frame's right edge (x = 1.35; the frame's floor ends at 1.24,
// and at the wall's top, 1 unit from the eye, at 0.41): the floor along
// that edge is occluded by something no pixel shows.
Scene wall_outside_frame() {
  Scene s;
  const std::uint32_t grey = test::add_material(s, test::diffuse(glm::vec3(0.6f)));
  test::add_mesh(s, test::ground({0, 0, 0}, 3.0f), grey, "floor");
  test::add_mesh(s, make_quad({glm::vec3(1.35f, 0, 3), glm::vec3(1.35f, 0, -3), glm::vec3(1.35f, 2, -3),
                               glm::vec3(1.35f, 2, 3)}),
                 grey, "wall");
  s.camera = test::camera({0, 3, 0}, {0, 0, 0}, kSize, kSize, 45.0f, {0, 0, -1});
  return s;
}

struct ColumnBand {
  double reference = 0.0, test = 0.0, rmse = 0.0;  // means over the band, and the RMSE between them
};

// The floor pixels in columns [x0, x1) (the whole frame sees only floor).
ColumnBand band(const Image& reference, const Image& test, int x0, int x1) {
  const int cr = reference.channel("ao"), ct = test.channel("ao");
  ColumnBand b;
  int n = 0;
  for (int y = 0; y < reference.height(); ++y)
    for (int x = x0; x < x1; ++x, ++n) {
      const double r = reference.at(x, y, cr), t = test.at(x, y, ct);
      b.reference += r, b.test += t, b.rmse += (t - r) * (t - r);
    }
  b.reference /= n, b.test /= n, b.rmse = std::sqrt(b.rmse / n);
  return b;
}

// Measured (128², ao.radius 0.5, 16 taps, reference 256 spp), the 8 columns
// next to the wall (floor 0.11 … 0.26 from it): reference mean 0.729, ssao
// 1.000, gtao 0.994 (rmse 0.276, 0.270); the middle 32 columns (nothing
// within the radius): reference 1, ssao 1.000, gtao 0.999 (rmse 0.000,
// 0.002). Bounds: the ray tracer must see the wall (mean < 0.85), each
// screen-space technique must miss it (edge rmse > 0.1, and > 3× its rmse in
// the middle, so the error is the frame edge's and not a general one).
TEST(ScreenSpaceAo, MissesOccludersOutsideTheFrame) {
  const Scene scene = wall_outside_frame();
  const RenderResult reference = reference_ao(scene);
  ASSERT_EQ(reference.image.at(kSize - 1, kSize / 2, reference.image.channel("objectid")), 1.0f)
      << "the wall must stay outside the frame";
  const ColumnBand reference_edge = band(reference.image, reference.image, kSize - 8, kSize);
  EXPECT_LT(reference_edge.reference, 0.85);
  for (const char* technique : {"ssao", "gtao"}) {
    const RenderResult r = test::render_raster(scene, ao_settings(technique, 16));
    const ColumnBand edge = band(reference.image, r.image, kSize - 8, kSize);
    const ColumnBand middle = band(reference.image, r.image, kSize / 2 - 16, kSize / 2 + 16);
    std::printf("%s, wall outside the frame: edge reference %.3f test %.3f rmse %.3f; middle %.3f, %.3f, rmse %.3f\n",
                technique, edge.reference, edge.test, edge.rmse, middle.reference, middle.test, middle.rmse);
    test::save_if_failed(r.image, std::string("screen_space_ao_offscreen_") + technique);
    EXPECT_GT(edge.rmse, 0.1) << technique;
    EXPECT_GT(edge.rmse, 3.0 * middle.rmse) << technique;
  }
  test::save_if_failed(reference.image, "screen_space_ao_offscreen_reference");
}

// Bad values are InputErrors naming the key, before any GL work; a key of
// the other technique is unused, and so an unknown setting.
TEST(ScreenSpaceAo, BadSettingsAreInputErrorsNamingTheKey) {
  const Scene scene = box_in_corner();
  const std::vector<std::pair<SettingList, std::string>> cases = {
      {ao_settings("ssao", 0), "ao.samples"},
      {ao_settings("gtao", 2000), "ao.samples"},
      {ao_settings("gtao", 10), "ao.samples"},  // not a multiple of 2 × ao.slices (2)
      {ao_settings("gtao", 16, {{"ao.slices", 0}}), "ao.slices"},
      {{{"ao.technique", "ssao"}, {"ao.radius", -1.0}}, "ao.radius"},
      {ao_settings("ssao", 16, {{"ao.blur_radius", 17}}), "ao.blur_radius"},
      {ao_settings("gtao", 16, {{"ao.thickness", 1.0}}), "ao.thickness"},
      {ao_settings("gtao", 16, {{"ao.multibounce", "yes"}}), "ao.multibounce"},
      {ao_settings("ssao", 16, {{"ao.thickness", 0.5}}), "ao.thickness"},    // GTAO's key
      {ao_settings("ssao", 16, {{"ao.multibounce", true}}), "ao.multibounce"},
      {{{"ao.technique", "none"}, {"ao.samples", 16}}, "ao.samples"},
  };
  for (const auto& [settings, key] : cases) {
    try {
      test::render_raster(scene, settings);
      ADD_FAILURE() << "no error for " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace duo
