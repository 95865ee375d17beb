// An emitter with an emissive map (a 2 × 1 white | black ramp over a 1 m²
// quad facing down, 1 m above a point): its light carries the map's area mean,
// and light sampling evaluates the map at each sampled point, so the
// irradiance under the white half is the larger, and the irradiances at two
// mirrored points add up to the unmapped emitter's (the ramp's t(u) + t(1 − u)
// is 1 everywhere).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "common/scene/area_light.h"
#include "common/scene/shapes.h"
#include "common/scene/texture_lookup.h"
#include "raytrace/lights.h"
#include "raytrace/sampling/rng.h"
#include "tests/support/scene_builders.h"

namespace duo::raytrace {
namespace {

Scene mapped_emitter(bool mapped) {
  Scene scene;
  scene.source = "emissive_map";
  Material emitter = test::emissive(glm::vec3(5.0f));
  if (mapped) {
    auto image = std::make_shared<TextureImage>();
    image->width = 2, image->height = 1;
    image->rgba = {255, 255, 255, 255, 0, 0, 0, 255};
    emitter.emissive_map.image = image;
    emitter.emissive_map.sampler.wrap_s = emitter.emissive_map.sampler.wrap_t = TextureWrap::ClampToEdge;
  }
  // u runs along +x; the normal is −y (c0 → c1 → c2 turns clockwise seen from above).
  test::add_mesh(scene, make_quad({glm::vec3(-0.5f, 1, -0.5f), glm::vec3(0.5f, 1, -0.5f), glm::vec3(0.5f, 1, 0.5f),
                                   glm::vec3(-0.5f, 1, 0.5f)}),
                 test::add_material(scene, emitter), "panel");
  add_emitter_lights(scene);
  return scene;
}

// E at p on a floor facing +y, by 2^17 light samples.
double irradiance(const SceneLights& lights, glm::vec3 p) {
  Rng rng(7, 0, 0, 0);
  double sum = 0.0;
  const int n = 1 << 17;
  for (int k = 0; k < n; ++k) {
    const LightArrival a = lights.sample(0, p, rng.uniform2());
    if (a.valid) sum += double(a.weight.x) * std::max(0.0f, a.wi.y);
  }
  return sum / n;
}

// E at p by the midpoint rule on a 512² grid over the quad, the map read at
// each point (texture_lookup, as a material's): the quadrature NEE must match.
double quadrature(const Scene& scene, glm::vec3 p) {
  const Material& m = scene.materials[scene.meshes[0].material];
  const int n = 512;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const float u = (float(i) + 0.5f) / n, w = (float(j) + 0.5f) / n;
      const glm::vec3 y(-0.5f + u, 1.0f, -0.5f + w);
      const glm::vec3 d = y - p;
      const float d2 = glm::dot(d, d), cosine = d.y / std::sqrt(d2);  // the same at both ends (parallel planes)
      const float texel = m.emissive_map ? texture_lookup(m.emissive_map, {u, 1.0f - w}, true).x : 1.0f;
      sum += double(m.radiance.x * texel * cosine * cosine / d2);
    }
  return sum / (double(n) * n);  // times the quad's area, 1
}

// Bounds: the mean is exact for a map linear on each sixteenth (the ramp's
// kinks at u = 1/4 and 3/4 lie on the subdivision's lines: 1e-6); each
// estimate within 1.5 % of its quadrature, four standard errors of 2^17
// samples (measured 0.2 %). Measured: 2.036, 1.363 and 1.822 against the
// quadrature's 2.033, 1.362 and 1.820; unmapped 3.397.
TEST(EmissiveMap, LightSamplingReadsTheMapWhereItSamples) {
  const Scene mapped = mapped_emitter(true), plain = mapped_emitter(false);
  ASSERT_EQ(mapped.lights.size(), 1u);
  EXPECT_NEAR(mapped.lights[0].radiance.x, 2.5f, 1e-6f) << "5 × the ramp's mean, 0.5";
  const SceneLights lights(mapped), uniform(plain);
  for (const glm::vec3 p : {glm::vec3(-0.3f, 0.0f, 0.0f), glm::vec3(0.3f, 0.0f, 0.0f), glm::vec3(-0.45f, 0.0f, 0.2f)}) {
    const double estimate = irradiance(lights, p), expected = quadrature(mapped, p);
    std::printf("irradiance at (%.2f, 0, %.2f): %.4f, quadrature %.4f\n", p.x, p.z, estimate, expected);
    EXPECT_NEAR(estimate, expected, 0.015 * expected);
  }
  const double white = irradiance(lights, {-0.3f, 0.0f, 0.0f}), black = irradiance(lights, {0.3f, 0.0f, 0.0f});
  EXPECT_GT(white, 1.3 * black) << "brighter under the white half";
  EXPECT_NEAR(white + black, irradiance(uniform, {-0.3f, 0.0f, 0.0f}), 0.015 * (white + black));
}

}  // namespace
}  // namespace duo::raytrace
