// Moment shadow maps (VSM, EVSM) on the process's GL context: the stored
// moments of a quad over a plane, the blur, the lookups of shadow_vsm.glsl
// (run by a compute-shader probe on chosen points), light bleeding and its
// reduction, EVSM's overflow guard, the options, and the pass's GPU time.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "raster/passes/moment_pass.h"
#include "raster/passes/pass_scope.h"
#include "raster/render_device.h"
#include "raster/shaders/raster_shared.h"
#include "raster/shaders/shader_sources.h"
#include "raster/shadow/cascades.h"
#include "raster/shadow/moments.h"
#include "tests/support/scene_builders.h"

namespace duo::raster {
namespace {

// Squares facing +y: (centre, half side). The light looks straight down.
struct Square {
  glm::vec3 centre;
  float half;
};

Scene squares(const std::vector<Square>& parts) {
  Scene scene;
  scene.source = "moment_test";
  scene.camera = test::camera({0, 10, 0.01f}, {0, 0, 0}, 64, 64);
  const std::uint32_t material = test::add_material(scene, test::diffuse(glm::vec3(0.5f)));
  for (const Square& s : parts) test::add_mesh(scene, test::ground(s.centre, s.half), material, "square");
  return scene;
}

// A 2 × 2 caster one unit above a 10 × 10 ground.
Scene quad_over_plane() { return squares({{{0, 0, 0}, 5.0f}, {{0, 1, 0}, 1.0f}}); }

const Light kSun = test::directional("sun", {0, -1, 0}, glm::vec3(1.0f));

VsmOptions vsm(float blur, float bleed_reduction = 0.0f) {
  VsmOptions o;
  o.blur = blur;
  o.bleed_reduction = bleed_reduction;
  return o;
}

VsmOptions evsm(float blur, MomentFormat format = MomentFormat::Rgba32f) {
  VsmOptions o = vsm(blur);
  o.filter = &shadow_filter("evsm");
  o.format = format;
  return o;
}

float depth_of(const glm::mat4& moment, glm::vec3 p) { return (moment * glm::vec4(p, 1.0f)).z; }

// The texel whose footprint holds p.
glm::ivec2 texel_of(const glm::mat4& m, glm::vec3 p, int resolution) {
  const glm::vec4 c = m * glm::vec4(p, 1.0f);
  return glm::ivec2(glm::floor((glm::vec2(c) / c.w * 0.5f + 0.5f) * float(resolution)));
}

// The world (x, z) at texel (i, j)'s centre, for a light looking straight down.
glm::vec2 texel_centre_xz(const glm::mat4& m, int i, int j, int resolution) {
  const glm::vec2 ndc = (glm::vec2(float(i), float(j)) + 0.5f) / float(resolution) * 2.0f - 1.0f;
  const glm::vec4 w = glm::inverse(m) * glm::vec4(ndc, 0.0f, 1.0f);
  return {w.x / w.w, w.z / w.w};
}

// One map rendered (and blurred) on the device, read back.
struct Rendered {
  LightView view;
  glm::mat4 moment;
  MomentMaps maps;
  std::vector<glm::vec4> texels;  // level 0 of layer 0, row-major from GL's row 0
  const glm::vec4& at(glm::ivec2 t) const { return texels[std::size_t(t.y * maps.resolution + t.x)]; }
};

std::vector<glm::vec4> read_layer(const MomentMaps& maps, int layer, int level = 0) {
  const int size = std::max(maps.resolution >> level, 1);
  std::vector<glm::vec4> texels(std::size_t(size) * std::size_t(size));
  glGetTextureSubImage(maps.moments.get(), level, 0, 0, layer, size, size, 1, GL_RGBA, GL_FLOAT,
                       GLsizei(texels.size() * sizeof(glm::vec4)), texels.data());
  return texels;
}

Rendered render(const MomentPass& pass, const Scene& scene, const Light& light, const VsmOptions& options,
                int resolution) {
  const GpuScene gpu(scene);
  Rendered r;
  r.view = fit_light_view(light, scene.bounds());
  r.moment = moment_matrix(r.view);
  r.maps = allocate_moment_maps(options, resolution, 1);
  pass.execute(gpu, r.view, options, r.maps, 0);
  pass.build_mipmaps(r.maps);
  r.texels = read_layer(r.maps, 0);
  RenderDevice::get().errors().check();
  return r;
}

// Evaluates shadow_vsm_2d / shadow_evsm_2d at each point with a compute
// shader: the lighting pass's lookups, without the rest of the lighting pass.
class Probe {
 public:
  Probe()
      : program_(gl::Program::build("vsm probe",
                                    {shader_stage(GL_COMPUTE_SHADER, {{"moments_shared.glsl", glsl::moments_shared},
                                                                      {"shadow_vsm.glsl", glsl::shadow_vsm},
                                                                      {"probe", kSource}})})) {}

  std::vector<float> visibility(const Rendered& r, const VsmOptions& options, const std::vector<glm::vec3>& points) {
    return visibility(r.maps, 0, r.moment, options, points);
  }
  std::vector<float> visibility(const MomentMaps& maps, int layer, const glm::mat4& moment, const VsmOptions& options,
                                const std::vector<glm::vec3>& points) {
    std::vector<glm::vec4> in;
    for (glm::vec3 p : points) in.emplace_back(p, 1.0f);
    gl::Buffer points_buffer = gl::create_buffer(), results = gl::create_buffer();
    glNamedBufferStorage(points_buffer.get(), GLsizeiptr(in.size() * sizeof(glm::vec4)), in.data(), 0);
    glNamedBufferStorage(results.get(), GLsizeiptr(in.size() * sizeof(float)), nullptr, GL_MAP_READ_BIT);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, points_buffer.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, results.get());
    glBindTextureUnit(GLuint(shared::DUO_UNIT_MOMENT_MAPS), maps.moments.get());
    program_.set("u_layer", layer);
    program_.set("u_moment_matrix", moment);
    program_.set("u_evsm", options.filter->name == "evsm" ? 1 : 0);
    program_.set("u_exponents", options.exponents);
    program_.set("u_min_variance", options.min_variance);
    program_.set("u_bleed_reduction", options.bleed_reduction);
    glUseProgram(program_.get());
    glDispatchCompute(GLuint(in.size()), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glUseProgram(0);
    std::vector<float> out(in.size());
    glGetNamedBufferSubData(results.get(), 0, GLsizeiptr(out.size() * sizeof(float)), out.data());
    glBindTextureUnit(GLuint(shared::DUO_UNIT_MOMENT_MAPS), 0);
    RenderDevice::get().errors().check();
    return out;
  }

 private:
  // Compute shaders have no derivatives: texture() reads level 0.
  static constexpr const char* kSource = R"(
layout(local_size_x = 1) in;
layout(std430, binding = 1) readonly buffer Points { vec4 points[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(binding = DUO_UNIT_MOMENT_MAPS) uniform sampler2DArray u_moments;
uniform int u_layer;
uniform mat4 u_moment_matrix;
uniform int u_evsm;
uniform vec2 u_exponents;
uniform float u_min_variance;
uniform float u_bleed_reduction;
void main() {
  uint i = gl_GlobalInvocationID.x;
  vec3 p = points[i].xyz;
  results[i] = u_evsm != 0
      ? shadow_evsm_2d(u_moments, u_layer, u_moment_matrix, p, u_exponents, u_min_variance, u_bleed_reduction)
      : shadow_vsm_2d(u_moments, u_layer, u_moment_matrix, p, u_min_variance, u_bleed_reduction);
}
)";
  gl::Program program_;
};

TEST(RasterMoments, MomentMatrixGivesLinearDepthAndTheViewsMapPosition) {
  // Orthographic: z is the window depth; perspective: (axial − near)/(far − near).
  const Scene scene = quad_over_plane();
  const LightView sun = fit_light_view(kSun, scene.bounds());
  const glm::mat4 ms = moment_matrix(sun);
  const float ground = depth_of(ms, {0, 0, 0}), top = depth_of(ms, {0, 1, 0});
  EXPECT_NEAR(ground - top, 1.0f / (sun.depth.far - sun.depth.near), 1e-6f);  // 1 unit of the range
  const glm::vec4 hard = sun.view_projection * glm::vec4(0.3f, 0.5f, -2.0f, 1.0f);
  EXPECT_NEAR(depth_of(ms, {0.3f, 0.5f, -2.0f}), 0.5f * hard.z / hard.w + 0.5f, 1e-6f);

  const Light spot = test::spot("spot", {0, 4, 0}, {0, -1, 0}, glm::vec3(10.0f), 30.0f, 40.0f);
  const LightView view = fit_light_view(spot, scene.bounds());
  const glm::mat4 mp = moment_matrix(view);
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1, 1, 0.5f), glm::vec3(-2, 0, 1)}) {
    const float axial = 4.0f - p.y;  // the spot looks down from y = 4
    EXPECT_NEAR(depth_of(mp, p), (axial - view.depth.near) / (view.depth.far - view.depth.near), 1e-5f);
    const glm::vec4 a = mp * glm::vec4(p, 1.0f), b = view.view_projection * glm::vec4(p, 1.0f);
    EXPECT_NEAR(a.x / a.w, b.x / b.w, 1e-6f);
    EXPECT_NEAR(a.y / a.w, b.y / b.w, 1e-6f);
  }
}

TEST(RasterMoments, BlurWeightsAreANormalisedGaussian) {
  EXPECT_EQ(moment_blur_weights(0.0f), std::vector<float>{1.0f});
  EXPECT_EQ(moment_blur_weights(1.0f), std::vector<float>{1.0f});
  const std::vector<float> w = moment_blur_weights(5.0f);
  ASSERT_EQ(w.size(), 3u);  // taps −2 … 2
  float sum = w[0];
  for (std::size_t i = 1; i < w.size(); ++i) {
    sum += 2.0f * w[i];
    EXPECT_LT(w[i], w[i - 1]);
  }
  EXPECT_NEAR(sum, 1.0f, 1e-6f);
  EXPECT_NEAR(w[1] / w[0], std::exp(-0.5f / (5.0f / 6.0f * 5.0f / 6.0f)), 1e-6f);  // σ = width/6
  EXPECT_EQ(moment_blur_weights(200.0f).size(), std::size_t(moments::DUO_MOMENTS_MAX_BLUR_RADIUS) + 1);
}

TEST(RasterMoments, VsmStoresTheNearestDepthAndItsSquare) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const MomentPass pass;
  const int res = 256;
  const Rendered r = render(pass, quad_over_plane(), kSun, vsm(0.0f), res);
  const float top = depth_of(r.moment, {0, 1, 0}), ground = depth_of(r.moment, {0, 0, 0});
  // Every texel whose centre lies a texel inside a flat region holds that
  // region's (d, d²): the quad faces the light, so the slope term is 0.
  // 1e-6 is float rounding of d's interpolation (d ≈ 0.06 … 0.94).
  const float texel =  // world units per texel
      glm::length(glm::vec3(glm::inverse(r.view.view_projection) * glm::vec4(2.0f / float(res), 0, 0, 0)));
  int quad = 0, plane = 0, empty = 0;
  for (int j = 0; j < res; ++j)
    for (int i = 0; i < res; ++i) {
      const glm::vec2 xz = glm::abs(texel_centre_xz(r.view.view_projection, i, j, res));
      const float inside_quad = 1.0f - std::max(xz.x, xz.y), inside_plane = 5.0f - std::max(xz.x, xz.y);
      const glm::vec4 m = r.at({i, j});
      float expected;
      if (inside_quad > texel) {
        expected = top;
        ++quad;
      } else if (inside_quad < -texel && inside_plane > texel) {
        expected = ground;
        ++plane;
      } else if (inside_plane < -texel) {
        expected = 1.0f;  // the far plane's moments
        ++empty;
      } else {
        continue;  // within a texel of an edge: either side
      }
      ASSERT_NEAR(m.x, expected, 1e-6f) << i << ", " << j;
      ASSERT_NEAR(m.y, expected * expected, 1e-6f) << i << ", " << j;
    }
  EXPECT_GT(quad, 2000);  // (2 / 0.04)² ≈ 2500 texels
  EXPECT_GT(plane, 50000);
  EXPECT_GT(empty, 100);  // the 1 % margin around the ground
}

TEST(RasterMoments, BlurIsTheSeparableGaussianAndGivesVarianceOnlyAtEdges) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const MomentPass pass;
  const int res = 256;
  const float width = 9.0f;
  const Rendered sharp = render(pass, quad_over_plane(), kSun, vsm(0.0f), res);
  const Rendered blurred = render(pass, quad_over_plane(), kSun, vsm(width), res);
  // The same Gaussian on the CPU, edges clamped, over the unblurred map.
  const std::vector<float> w = moment_blur_weights(width);
  const int radius = int(w.size()) - 1;
  auto tap = [&](const std::vector<glm::vec4>& t, int i, int j) {
    return t[std::size_t(std::clamp(j, 0, res - 1) * res + std::clamp(i, 0, res - 1))];
  };
  std::vector<glm::vec4> rows(sharp.texels.size()), expected(sharp.texels.size());
  for (int j = 0; j < res; ++j)
    for (int i = 0; i < res; ++i) {
      glm::vec4 s(0.0f);
      for (int k = -radius; k <= radius; ++k) s += w[std::size_t(std::abs(k))] * tap(sharp.texels, i + k, j);
      rows[std::size_t(j * res + i)] = s;
    }
  for (int j = 0; j < res; ++j)
    for (int i = 0; i < res; ++i) {
      glm::vec4 s(0.0f);
      for (int k = -radius; k <= radius; ++k) s += w[std::size_t(std::abs(k))] * tap(rows, i, j + k);
      expected[std::size_t(j * res + i)] = s;
    }
  // 2e-6: float sums of 9 + 9 taps of values ≤ 1, in a different order.
  float worst = 0.0f;
  for (std::size_t k = 0; k < expected.size(); ++k)
    worst = std::max(worst, glm::length(glm::vec2(expected[k] - blurred.texels[k])));
  EXPECT_LT(worst, 2e-6f);

  // Variance E[d²] − E[d]²: none in flat regions (below the default floor,
  // 1e-6, which hides its float cancellation), about f(1 − f)·Δd² across
  // the quad's edge, where a fraction f of the taps sees the quad.
  auto variance = [&](glm::vec3 p) {
    const glm::vec4 m = blurred.at(texel_of(blurred.moment, p, res));
    return m.y - m.x * m.x;
  };
  const float delta = depth_of(blurred.moment, {0, 0, 0}) - depth_of(blurred.moment, {0, 1, 0});
  EXPECT_LT(std::abs(variance({0, 1, 0})), 1e-6f);       // the quad's middle
  EXPECT_LT(std::abs(variance({3, 0, 3})), 1e-6f);       // open ground
  EXPECT_GT(variance({1, 1, 0}), 0.2f * delta * delta);  // on the edge: f ≈ ½, f(1 − f) ≈ ¼
  EXPECT_GT(variance({0, 1, -1}), 0.2f * delta * delta);
}

TEST(RasterMoments, ChebyshevLightsWhatIsInFrontAndShadowsWhatIsBehind) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const MomentPass pass;
  Probe probe;
  for (const VsmOptions& options : {vsm(5.0f, 0.15f), evsm(5.0f)}) {
    SCOPED_TRACE(options.to_string());
    const Rendered r = render(pass, quad_over_plane(), kSun, options, 256);
    const std::vector<float> v = probe.visibility(
        r, options,
        {{0, 1.5f, 0}, {0.3f, 1.0f, -0.2f}, {3, 0, 3}, {-4, 0, 2}, {0, 0, 0}, {0.5f, 0, -0.5f}, {0, 2, 20}});
    EXPECT_EQ(v[0], 1.0f);   // above the quad: in front of every caster
    EXPECT_GT(v[1], 0.99f);  // on the quad itself: its own depth is the mean
    EXPECT_GT(v[2], 0.99f);  // open ground
    EXPECT_GT(v[3], 0.99f);
    // Under the quad, Δd ≈ 0.9 of the range behind it with variance ~1e-6:
    // Chebyshev's bound is ~1e-6.
    EXPECT_LT(v[4], 1e-3f);
    EXPECT_LT(v[5], 1e-3f);
    EXPECT_EQ(v[6], 1.0f);  // outside the map: lit
  }
}

TEST(RasterMoments, GrazingLightNeedsNoBias) {
  // The ground alone under light 80° from its normal, where a biasless depth
  // map shows acne. The moments of a plane, blurred and bilinearly
  // interpolated, have the receiver's own depth as their mean (a symmetric
  // filter keeps a linear function), up to rounding, and a variance of the
  // plane's slope across the filter (interpolated d² exceeds the square of
  // interpolated d), so Chebyshev's bound stays at 1 with no bias at all.
  // (Measured here: it does so even with a variance floor of 0.)
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const MomentPass pass;
  Probe probe;
  const float angle = glm::radians(80.0f);
  const Light grazing = test::directional("grazing", {std::sin(angle), -std::cos(angle), 0.0f}, glm::vec3(1.0f));
  std::vector<glm::vec3> points;
  for (int k = 0; k < 100; ++k) points.push_back({-4.0f + 0.0813f * float(k), 0.0f, -3.0f + 0.0577f * float(k)});
  for (const VsmOptions& options : {vsm(5.0f, 0.15f), vsm(0.0f, 0.15f), evsm(5.0f)}) {
    const Rendered r = render(pass, squares({{{0, 0, 0}, 5.0f}}), grazing, options, 256);
    const std::vector<float> v = probe.visibility(r, options, points);
    // 0.99: the bleed reduction's linstep turns p_max ≥ 0.99·0.85 + 0.15 into ≥ 0.99.
    EXPECT_GT(*std::min_element(v.begin(), v.end()), 0.99f) << options.to_string();
  }
}

TEST(RasterMoments, SpotLightMomentsShadowTheGround) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const MomentPass pass;
  Probe probe;
  const Light spot = test::spot("spot", {0, 4, 0}, {0, -1, 0}, glm::vec3(10.0f), 30.0f, 40.0f);
  for (const VsmOptions& options : {vsm(5.0f, 0.15f), evsm(5.0f)}) {
    SCOPED_TRACE(options.to_string());
    const Rendered r = render(pass, quad_over_plane(), spot, options, 256);
    const std::vector<float> v = probe.visibility(r, options, {{0, 0, 0}, {0.5f, 0, 0.5f}, {2.5f, 0, 0}, {0, 1.5f, 0}});
    EXPECT_LT(v[0], 1e-3f);  // the quad's shadow: x, z within 1·4/3 of the centre
    EXPECT_LT(v[1], 1e-3f);
    EXPECT_GT(v[2], 0.99f);  // beyond it
    EXPECT_EQ(v[3], 1.0f);   // between the light and the quad
  }
}

TEST(RasterMoments, MipmapsAverageTheBlurredMoments) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const MomentPass pass;
  VsmOptions options = vsm(5.0f);
  options.mipmaps = true;
  const Rendered r = render(pass, quad_over_plane(), kSun, options, 256);
  ASSERT_EQ(r.maps.levels, 9);  // 256² … 1²
  // Level 2 (64²) in the quad's middle and on open ground: still flat, the
  // same moments (1e-6: float rounding of the box filter's sums).
  for (glm::vec3 p : {glm::vec3(0, 1, 0), glm::vec3(3, 0, 3)}) {
    const std::vector<glm::vec4> level = read_layer(r.maps, 0, 2);
    const glm::vec4 m = level[std::size_t(texel_of(r.moment, p, 64).y * 64 + texel_of(r.moment, p, 64).x)];
    const float d = depth_of(r.moment, p);
    EXPECT_NEAR(m.x, d, 1e-6f);
    EXPECT_NEAR(m.y, d * d, 1e-6f);
  }
  // The last level is the mean of the whole map: between the quad's and the far plane's depth.
  const glm::vec4 mean = read_layer(r.maps, 0, 8)[0];
  EXPECT_GT(mean.x, depth_of(r.moment, {0, 1, 0}));
  EXPECT_LT(mean.x, 1.0f);
}

TEST(RasterMoments, CascadeViewsRenderIntoTheirLayers) {
  // The two modules together: a directional light's 2 cascades (raster/shadow/cascades.h)
  // as two layers of one moment array, each looked up through its own moment matrix.
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const MomentPass pass;
  Probe probe;
  Scene scene = quad_over_plane();
  scene.camera = test::camera({-6, 3, 0}, {4, 0, 0}, 128, 128, 60.0f);
  CascadeOptions cascade_options;
  cascade_options.count = 2;
  const Cascades cascades = fit_cascades(scene.camera, kSun.direction, scene.bounds(), cascade_options, 256);
  const VsmOptions options = vsm(5.0f, 0.15f);
  MomentMaps maps = allocate_moment_maps(options, 256, 2);
  const GpuScene gpu(scene);
  for (int c = 0; c < 2; ++c) pass.execute(gpu, cascades.cascades[std::size_t(c)].view, options, maps, c);
  device.errors().check();
  // Ground under the quad, and open ground, in each cascade's slice.
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(-0.5f, 0, 0.5f), glm::vec3(-3, 0, 1), glm::vec3(3, 0, -2)}) {
    const int c = cascades.index(view_depth(scene.camera, p));
    const bool shadowed = std::abs(p.x) < 1.0f && std::abs(p.z) < 1.0f;
    const float v = probe.visibility(maps, c, moment_matrix(cascades.cascades[std::size_t(c)].view), options, {p})[0];
    if (shadowed)
      EXPECT_LT(v, 1e-3f) << "cascade " << c;
    else
      EXPECT_GT(v, 0.99f) << "cascade " << c;
  }
  EXPECT_NE(cascades.index(view_depth(scene.camera, {-3, 0, 1})), cascades.index(view_depth(scene.camera, {3, 0, -2})));
}

// Two occluders far apart in depth over a receiver close to the lower one:
// a small square high up (y = 3, x, z ∈ [−0.5, 0.5]) over a wide one just
// above the ground (y = 0.5, [−2, 2]). Every ground point below the wide
// square is in shadow, but where the blur mixes the two occluders' depths
// the variance is large and the receiver lies only a little behind their
// mean: Chebyshev's bound is loose there and light bleeds in (Lauritzen,
// GPU Gems 3 ch. 8, fig. 8-4). Returns the visibility along z = 0,
// x ∈ [−1.5, 1.5], all of it truly shadowed.
std::vector<float> bleeding(const MomentPass& pass, Probe& probe, const VsmOptions& options) {
  const Scene scene = squares({{{0, 0, 0}, 5.0f}, {{0, 0.5f, 0}, 2.0f}, {{0, 3, 0}, 0.5f}});
  const Rendered r = render(pass, scene, kSun, options, 256);
  std::vector<glm::vec3> points;
  for (int k = 0; k <= 60; ++k) points.push_back({-1.5f + 0.05f * float(k), 0.0f, 0.0f});
  return probe.visibility(r, options, points);
}

float max_of(const std::vector<float>& v) { return *std::max_element(v.begin(), v.end()); }
float mean_of(const std::vector<float>& v) {
  float s = 0.0f;
  for (float x : v) s += x;
  return s / float(v.size());
}

TEST(RasterMoments, BleedReductionCutsLightBleedingBetweenOccluders) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const MomentPass pass;
  Probe probe;
  // A 15-texel blur (0.6 world units at 256²) spans the small square's edges.
  const std::vector<float> none = bleeding(pass, probe, vsm(15.0f, 0.0f));
  const std::vector<float> reduced = bleeding(pass, probe, vsm(15.0f, 0.3f));
  VsmOptions e = evsm(15.0f);
  e.bleed_reduction = 0.0f;
  const std::vector<float> exponential = bleeding(pass, probe, e);
  std::cout << "[ bleeding ] max / mean visibility in full shadow: VSM " << max_of(none) << " / " << mean_of(none)
            << ", VSM with reduction 0.3 " << max_of(reduced) << " / " << mean_of(reduced) << ", EVSM "
            << max_of(exponential) << " / " << mean_of(exponential) << "\n";
  // Measured here: VSM bleeds up to 0.50 (σ²/(σ² + (t − μ)²) with
  // σ² = f(1 − f)·Δ² at f ≈ ½); the test asks for a clear amount so it
  // notices if the setup stops bleeding.
  EXPECT_GT(max_of(none), 0.2f);
  // Reduction 0.3 is linstep(0.3, 1, p) of the same bound at every point
  // (1e-5: the two maps are rendered alike, only the lookup differs) …
  int bleeding_none = 0, bleeding_reduced = 0;
  for (std::size_t k = 0; k < none.size(); ++k) {
    EXPECT_NEAR(reduced[k], moments::vsm_linstep(0.3f, 1.0f, none[k]), 1e-5f) << k;
    bleeding_none += none[k] > 0.01f;
    bleeding_reduced += reduced[k] > 0.01f;
  }
  // … which, measured here, takes the mean bleeding from 0.084 to 0.027 and
  // the peak from 0.50 to 0.29, and lights fewer of the shadowed points.
  EXPECT_LT(mean_of(reduced), 0.4f * mean_of(none));
  EXPECT_LT(max_of(reduced), 0.6f * max_of(none));
  EXPECT_LT(bleeding_reduced, bleeding_none);
  // EVSM's exponential warp makes the far occluder negligible: a fraction of VSM's bleeding.
  EXPECT_LT(max_of(exponential), 0.25f * max_of(none));
}

bool all_finite(const std::vector<glm::vec4>& texels) {
  for (const glm::vec4& t : texels)
    if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z) || !std::isfinite(t.w)) return false;
  return true;
}

TEST(RasterMoments, EvsmMomentsStayFiniteAtTheFarPlane) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const MomentPass pass;
  // Float: c₊ = 5.54 at d = 1 stores e^{5.54} ≈ 255 and e^{11.08} ≈ 65 000.
  // Unblurred, so the corner texel is the clear value alone; blurred, the
  // weighted sums stay finite too.
  EXPECT_TRUE(all_finite(render(pass, quad_over_plane(), kSun, evsm(5.0f), 128).texels));
  const Rendered r = render(pass, quad_over_plane(), kSun, evsm(0.0f), 128);
  EXPECT_TRUE(all_finite(r.texels));
  const glm::vec4 far = r.at({0, 0});  // the corner: no caster
  const glm::vec4 expected = moments::evsm_moments(1.0f, {5.54f, 3.0f});
  EXPECT_NEAR(far.x / expected.x, 1.0f, 1e-6f);
  EXPECT_NEAR(far.y / expected.y, 1.0f, 1e-6f);
  EXPECT_NEAR(far.z / expected.z, 1.0f, 1e-6f);
  EXPECT_NEAR(far.w / expected.w, 1.0f, 1e-6f);
  const float top = depth_of(r.moment, {0, 1, 0});
  EXPECT_NEAR(r.at(texel_of(r.moment, {0, 1, 0}, 128)).x, moments::evsm_warp(top, {5.54f, 3.0f}).x, 1e-4f);

  // Half floats: asking for c₊ = 10 (e^{20} overflows 65504) is clamped to
  // 5.54, whose e^{11.08} still fits; the map stays finite.
  Settings settings;
  settings.set("shadow.moments_format", "rgba16f");
  settings.set("shadow.evsm_exponents", nlohmann::json::array({10.0, 10.0}));
  settings.set("shadow.vsm_blur", 0);
  const VsmOptions half = VsmOptions::read(settings, shadow_filter("evsm"));
  EXPECT_EQ(half.exponents, glm::vec2(kEvsmMaxExponent16f));
  EXPECT_TRUE(half.exponents_clamped);
  VsmOptions half_blurred = half;
  half_blurred.blur = 5.0f;
  EXPECT_TRUE(all_finite(render(pass, quad_over_plane(), kSun, half_blurred, 128).texels));
  const Rendered h = render(pass, quad_over_plane(), kSun, half, 128);
  EXPECT_TRUE(all_finite(h.texels));
  EXPECT_NEAR(h.at({0, 0}).y / std::exp(2.0f * kEvsmMaxExponent16f), 1.0f, 1e-3f);  // half precision: 2⁻¹¹
  EXPECT_LE(h.at({0, 0}).y, 65504.0f);
}

TEST(RasterMoments, CubeViewsAreRejectedNamingTheLight) {
  const Scene scene = quad_over_plane();
  const std::vector<Light> lights = {kSun, test::point("bulb", {0, 4, 0}, glm::vec3(1.0f))};
  const std::vector<LightView> views = {fit_light_view(lights[0], scene.bounds()),
                                        fit_light_view(lights[1], scene.bounds())};
  EXPECT_NO_THROW(require_moment_views({lights[0]}, {views[0]}, shadow_filter("vsm")));
  try {
    require_moment_views(lights, views, shadow_filter("vsm"));
    FAIL() << "a point light should be rejected";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("shadow.filter=vsm: point lights are not supported (cube moment maps are not implemented)"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("'bulb'"), std::string::npos) << message;
  }
}

TEST(RasterMoments, OptionsReadTheirSettings) {
  Settings defaults;
  EXPECT_EQ(VsmOptions::read(defaults, shadow_filter("vsm")).to_string(),
            "vsm rg32f, blur 5, min variance 1e-06, bleed reduction 0.15");
  EXPECT_EQ(VsmOptions::read(defaults, shadow_filter("evsm")).to_string(),
            "evsm rgba32f, blur 5, min variance 1e-06, bleed reduction 0.15, exponents 5.54, 3");
  Settings settings;
  settings.set("shadow.vsm_blur", 9);
  settings.set("shadow.vsm_mipmaps", true);
  settings.set("shadow.vsm_min_variance", 1e-5);
  settings.set("shadow.vsm_bleed_reduction", 0.3);
  settings.set("shadow.moments_format", "rgba32f");
  settings.set("shadow.evsm_exponents", nlohmann::json::array({40.0, 50.0}));
  const VsmOptions o = VsmOptions::read(settings, shadow_filter("evsm"));
  EXPECT_NO_THROW(settings.require_all_used());
  EXPECT_EQ(o.to_string(),
            "evsm rgba32f, blur 9, mipmapped, min variance 1e-05, bleed reduction 0.3, exponents 40, 42 "
            "(clamped to the format)");
}

TEST(RasterMoments, BadSettingsNameTheSetting) {
  struct Bad {
    const ShadowFilterType& kind;
    const char* key;
    nlohmann::json value;
  };
  const Bad bad[] = {{shadow_filter("vsm"), "shadow.vsm_blur", -1},
                     {shadow_filter("vsm"), "shadow.vsm_blur", 64},
                     {shadow_filter("vsm"), "shadow.vsm_min_variance", -1e-6},
                     {shadow_filter("vsm"), "shadow.vsm_bleed_reduction", 1.0},
                     {shadow_filter("vsm"), "shadow.moments_format", "rgba16f"},
                     {shadow_filter("vsm"), "shadow.evsm_exponents", nlohmann::json::array({5.54, 3.0})},
                     {shadow_filter("evsm"), "shadow.moments_format", "rg32f"},
                     {shadow_filter("evsm"), "shadow.evsm_exponents", nlohmann::json::array({5.54})},
                     {shadow_filter("evsm"), "shadow.evsm_exponents", nlohmann::json::array({0.0, 3.0})},
                     {shadow_filter("evsm"), "shadow.vsm_mipmaps", "yes"}};
  for (const Bad& b : bad) {
    Settings settings;
    settings.set(b.key, b.value);
    try {
      VsmOptions::read(settings, b.kind);
      ADD_FAILURE() << b.key << "=" << b.value.dump() << " should be rejected";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(b.key), std::string::npos) << e.what();
    }
  }
}

// What the pass costs at 1024², timed by GL_TIME_ELAPSED queries: printed,
// not asserted (speed is the benchmarks' business). The Cornell box lit by a spot.
TEST(RasterMoments, PassTimesAt1024) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const MomentPass pass;
  const Scene scene = test::spot_lit_cornell_box(load_scene(std::filesystem::path(DUO_SOURCE_DIR) / "scenes/cornell-box.json"));
  const GpuScene gpu(scene);
  const LightView view = fit_light_view(scene.lights.at(0), scene.bounds());
  ASSERT_EQ(view.kind, shared::DUO_SHADOW_2D);
  for (const VsmOptions& options : {vsm(5.0f), evsm(5.0f), evsm(5.0f, MomentFormat::Rgba16f)}) {
    MomentMaps maps = allocate_moment_maps(options, 1024, 1);
    gl::PassTimer timer;
    for (int run = 0; run < 3; ++run) {  // the first run pays for driver warm-up; report the last
      run_pass(device.errors(), timer, "moments", [&] { pass.render(gpu, view, options, maps, 0); });
      run_pass(device.errors(), timer, "moments blur", [&] { pass.blur(options, maps, 0); });
    }
    const std::vector<PassTime> times = timer.results();
    ASSERT_EQ(times.size(), 6u);
    std::cout << "[ timing   ] " << options.to_string() << " at 1024²: render " << times[4].ms << " ms, blur "
              << times[5].ms << " ms\n";
    EXPECT_GT(times[4].ms, 0.0);
    EXPECT_GT(times[5].ms, 0.0);
  }
}

}  // namespace
}  // namespace duo::raster
