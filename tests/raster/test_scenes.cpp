#include "test_scenes.h"

#include "common/render/scene_description.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "common/scene/area_light.h"
#include "common/scene/camera.h"
#include "common/scene/shapes.h"
#include "common/shading/shading.h"
#include "common/util/error.h"
#include "common/util/settings.h"
#include "raster/raster_renderer.h"
#include "raster/shaders/raster_shared.h"
#include "raster/shadow/light_view.h"
#include "raster/shadow/shadow_options.h"
#include "tests/support/scene_builders.h"

namespace duo::test {

RenderResult render_raster(const Scene& scene, const SettingList& list) {
  Settings settings;
  for (const auto& [key, value] : list) settings.set(key, value);
  RenderResult r = raster::render(scene, settings);
  describe_scene(scene, r.image);  // as `duorender render` writes it, for compare
  return r;
}

std::string shadow_options_error(const SettingList& list) {
  Settings settings;
  for (const auto& [key, value] : list) settings.set(key, value);
  try {
    raster::ShadowOptions::read(settings);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Scene box_over_plane(const Light& light, int size) {
  Scene scene;
  scene.source = "box_over_plane";
  scene.camera = camera({0, 12, 0}, {0, 0, 0}, size, size, 60.0f, {0, 0, -1});
  // Not ground(): it lists the corners from another one, so its triangles split
  // the quad along the other diagonal; this is the mesh the tests were measured on.
  add_mesh(scene, make_quad({glm::vec3(-5, 0, -5), glm::vec3(-5, 0, 5), glm::vec3(5, 0, 5), glm::vec3(5, 0, -5)}),
           add_material(scene, diffuse(glm::vec3(0.8f))), "ground");
  add_mesh(scene, translated(make_box(glm::vec3(1.0f)), {0, 1.5f, 0}),
           add_material(scene, diffuse(glm::vec3(0.5f, 0.6f, 0.7f))), "box");
  scene.lights.push_back(light);
  add_emitter_lights(scene);  // an area light gets its quad
  scene.environment.radiance = glm::vec3(0.1f);
  return scene;
}

GroundShadow ground_shadow(const Image& image) {
  const int v = image.channel("visibility.sun"), id = image.channel("objectid");
  GroundShadow g;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const float value = image.at(x, y, v);
      g.outside += !(value >= 0.0f && value <= 1.0f);
      if (image.at(x, y, id) != 1.0f) continue;
      ++g.ground;
      g.umbra += value < 0.1f;
      g.lit += value > 0.95f;
    }
  return g;
}

std::optional<glm::vec3> pixel_position(const Scene& scene, const Image& image, int x, int y) {
  if (image.at(x, y, image.channel("objectid")) == 0.0f) return std::nullopt;
  const float depth = image.at(x, y, image.channel("depth"));
  return scene.camera.position + depth * primary_ray_direction(scene.camera, float(x) + 0.5f, float(y) + 0.5f);
}

namespace {

// Ray parameter of the hit with triangle (a, b, c), or a negative number.
float intersect(glm::vec3 o, glm::vec3 d, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const glm::vec3 pv = glm::cross(d, e2);
  const float det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-12f) return -1.0f;
  const float inv = 1.0f / det;
  const glm::vec3 tv = o - a;
  const float u = glm::dot(tv, pv) * inv;
  if (u < 0.0f || u > 1.0f) return -1.0f;
  const glm::vec3 qv = glm::cross(tv, e1);
  const float v = glm::dot(d, qv) * inv;
  if (v < 0.0f || u + v > 1.0f) return -1.0f;
  return glm::dot(e2, qv) * inv;
}

}  // namespace

float ray_cast_visibility(const Scene& scene, const Light& light, glm::vec3 p, glm::vec3 n) {
  const shading::LightSample s = shading::sample_light(shading::light_params(light), p);
  // Offsets relative to the scene's size keep the ray off its own surface.
  const float scale = glm::length(scene.bounds().extent());
  const glm::vec3 origin = p + n * (1e-4f * scale);
  const float t_max = light.type == LightType::Directional ? 1e30f : s.distance - 1e-4f * scale;
  for (const TriangleMesh& mesh : scene.meshes) {
    if (&mesh - scene.meshes.data() == light.mesh) continue;  // an area light's own mesh casts nothing from its centroid
    for (glm::uvec3 t : mesh.triangles) {
      const float hit = intersect(origin, s.wi, mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]);
      if (hit > 0.0f && hit < t_max) return 0.0f;
    }
  }
  return 1.0f;
}

std::string VisibilityComparison::to_string() const {
  return "compared " + std::to_string(compared) + " pixels (" + std::to_string(occluded) +
         " occluded): wrongly shadowed " + std::to_string(wrongly_shadowed) + ", wrongly lit " +
         std::to_string(wrongly_lit);
}

namespace {

// World-space size of one shadow-map texel at p, in direction u (unit, ⊥ to
// the light ray), from the finite difference of the map's projection.
float texel_size(const raster::LightView& view, const Light& light, int resolution, glm::vec3 p, glm::vec3 u,
                 float scale) {
  glm::mat4 m = view.view_projection;
  if (view.kind == raster::shared::DUO_SHADOW_CUBE) {
    const glm::vec3 d = p - light.position;
    int axis = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(d[i]) > std::abs(d[axis])) axis = i;
    m = view.faces[std::size_t(2 * axis + (d[axis] < 0.0f ? 1 : 0))];
  }
  auto project = [&](glm::vec3 q) {
    const glm::vec4 c = m * glm::vec4(q, 1.0f);
    return glm::vec2(c) / c.w;
  };
  const float eps = 1e-3f * scale;
  const float moved = glm::length(project(p + eps * u) - project(p));  // NDC units
  return moved > 0.0f ? (2.0f / float(resolution)) * eps / moved : scale;
}

// The first surface the light sees along its ray through q: the mesh and the
// triangle's geometric normal (so two faces of one box count as two surfaces).
struct LightHit {
  int mesh = -1;
  glm::vec3 normal{0.0f};
};

LightHit first_light_hit(const Scene& scene, const Light& light, glm::vec3 q, float scale) {
  const glm::vec3 origin = light.type == LightType::Directional ? q - light.direction * (2.0f * scale) : light.position;
  const glm::vec3 d = glm::normalize(q - origin);
  LightHit hit;
  float best = 1e30f;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    for (glm::uvec3 t : scene.meshes[m].triangles) {
      if (int(m) == light.mesh) break;  // as the map: an area light's own mesh is left out
      const glm::vec3 a = scene.meshes[m].positions[t.x], b = scene.meshes[m].positions[t.y],
                      c = scene.meshes[m].positions[t.z];
      const float h = intersect(origin, d, a, b, c);
      if (h > 0.0f && h < best) {
        best = h;
        hit = {int(m), glm::normalize(glm::cross(b - a, c - a))};
      }
    }
  return hit;
}

bool same_surface(const LightHit& a, const LightHit& b) {
  return a.mesh == b.mesh && std::abs(glm::dot(a.normal, b.normal)) > 0.999f;
}

}  // namespace

VisibilityComparison compare_visibility(const Scene& scene, const Image& image, std::size_t light_index, int band,
                                        int resolution) {
  // An area light is shadowed from its centroid (raster/shadow/light_view.h),
  // Light::position: judge it from there.
  const Light& light = scene.lights[light_index];
  const shading::LightParams params = shading::light_params(light);
  const raster::LightView view = raster::fit_light_view(light, scene.bounds());
  const float scale = glm::length(scene.bounds().extent());
  const int w = image.width(), h = image.height();
  const int vis_c = image.channel("visibility." + light.name);
  const int id_c = image.channel("objectid");
  const int n_c = image.channel("normal.X");
  VisibilityComparison result;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::optional<glm::vec3> p = pixel_position(scene, image, x, y);
      if (!p) continue;
      const glm::vec3 n(image.at(x, y, n_c), image.at(x, y, n_c + 1), image.at(x, y, n_c + 2));
      const shading::LightSample s = shading::sample_light(params, *p);
      if (glm::dot(n, s.wi) <= 0.05f) continue;
      if (light.type == LightType::Spot && glm::dot(-s.wi, light.direction) <= params.cos_outer) continue;
      // Silhouettes: a neighbour showing another object.
      bool near_edge = false;
      for (int dy = -band; dy <= band && !near_edge; ++dy)
        for (int dx = -band; dx <= band && !near_edge; ++dx) {
          const int u = std::clamp(x + dx, 0, w - 1), v = std::clamp(y + dy, 0, h - 1);
          near_edge = image.at(u, v, id_c) != image.at(x, y, id_c);
        }
      if (near_edge) continue;
      const float expected = ray_cast_visibility(scene, light, *p, n);
      // Shadow-map edges: a hard map decides per texel, and both its sample
      // and a caster's rasterised edge may sit half a texel off p's own light
      // ray. So where the first surface the light sees changes within 1.5
      // texels of p's light ray (8 directions ⊥ to it), either answer is right.
      // This covers shadow edges and creases such as a wall meeting a lit top
      // face, where the map holds the top face's depth for p's texel.
      const LightHit own = first_light_hit(scene, light, *p, scale);
      const glm::vec3 a = glm::normalize(glm::cross(s.wi, std::abs(s.wi.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
      const glm::vec3 b = glm::cross(s.wi, a);
      for (int k = 0; k < 8 && !near_edge; ++k) {
        const float angle = float(k) * 0.785398f;
        const glm::vec3 u = std::cos(angle) * a + std::sin(angle) * b;
        const glm::vec3 q = *p + 1.5f * texel_size(view, light, resolution, *p, u, scale) * u;
        near_edge = !same_surface(first_light_hit(scene, light, q, scale), own);
      }
      if (near_edge) continue;
      ++result.compared;
      const float got = image.at(x, y, vis_c);
      if (expected == 0.0f) ++result.occluded;
      if (expected == 1.0f && got < 0.5f) ++result.wrongly_shadowed;
      if (expected == 0.0f && got >= 0.5f) ++result.wrongly_lit;
      if (std::getenv("DUO_TEST_VERBOSE") && (expected >= 0.5f) != (got >= 0.5f))
        std::printf("mismatch at %d,%d id %g expected %g got %g\n", x, y, image.at(x, y, id_c), expected, got);
    }
  return result;
}

}  // namespace duo::test
