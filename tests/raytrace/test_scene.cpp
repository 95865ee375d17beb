#include "test_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <utility>

#include "common/scene/scene_loader.h"
#include "raytrace/raytrace_renderer.h"

namespace duo::test {

glm::vec3 pixel_direction(const Camera& camera, int x, int y) {
  return primary_ray_direction(camera, float(x) + 0.5f, float(y) + 0.5f);
}

std::optional<float> ray_plane(glm::vec3 origin, glm::vec3 dir, glm::vec3 n, glm::vec3 on_plane) {
  const double den = glm::dot(glm::dvec3(n), glm::dvec3(dir));
  if (den == 0.0) return std::nullopt;
  const double t = glm::dot(glm::dvec3(n), glm::dvec3(on_plane) - glm::dvec3(origin)) / den;
  if (!(t > 0.0)) return std::nullopt;
  return float(t);
}

bool segment_hits_box(glm::vec3 origin, glm::vec3 dir, float tmax, const Bounds3& box) {
  // Slab test in double, so the reference is more precise than what it checks.
  double t0 = 0.0, t1 = tmax;
  for (int a = 0; a < 3; ++a) {
    const double o = origin[a], d = dir[a];
    if (d == 0.0) {
      if (o < box.min[a] || o > box.max[a]) return false;
      continue;
    }
    double near = (box.min[a] - o) / d, far = (box.max[a] - o) / d;
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return false;
  }
  return true;
}

Bounds3 grown(Bounds3 box, float margin) {
  box.min -= glm::vec3(margin);
  box.max += glm::vec3(margin);
  return box;
}

RenderResult render(const Scene& scene, int threads) {
  Settings settings;
  return raytrace::render(scene, settings, {.threads = threads});
}

RenderResult render_with(const Scene& scene, const std::string& integrator,
                         std::vector<std::pair<std::string, nlohmann::json>> sets, int threads) {
  Settings settings;
  for (auto& [k, v] : sets) settings.set(k, v);
  return raytrace::render(scene, settings, {.threads = threads, .integrator = integrator, .progress = false});
}

bool bit_identical(const Image& a, const Image& b) {
  return a.channels() == b.channels() && a.data().size() == b.data().size() &&
         std::memcmp(a.data().data(), b.data().data(), a.data().size() * sizeof(float)) == 0;
}

Environment equirect_environment(int width, int height, const std::function<glm::vec3(int, int)>& texel,
                                 float rotation_deg) {
  auto map = std::make_shared<Image>(width, height, std::vector<std::string>{"R", "G", "B"});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const glm::vec3 t = texel(x, y);
      for (int c = 0; c < 3; ++c) map->at(x, y, c) = t[c];
    }
  Environment environment;
  environment.type = EnvironmentType::Equirect;
  environment.equirect = map;
  environment.rotation_deg = rotation_deg;
  return environment;
}

ObjectDifference object_difference(const Image& test, const Image& reference) {
  auto grey = [](glm::vec3 v) { return (double(v.x) + v.y + v.z) / 3.0; };
  ObjectDifference d;
  double sum = 0, sum2 = 0;
  for (int y = 0; y < test.height(); ++y)
    for (int x = 0; x < test.width(); ++x) {
      if (value(test, x, y, "objectid") != 1.0f) continue;
      const double r = grey(beauty(reference, x, y)), diff = grey(beauty(test, x, y)) - r;
      sum += diff, sum2 += diff * diff, ++d.pixels;
      d.reference_peak = std::max(d.reference_peak, r);
      d.reference_mean += r;
    }
  if (d.pixels == 0) return d;
  d.reference_mean /= d.pixels;
  d.mean = sum / d.pixels;
  d.se = std::sqrt(std::max(0.0, sum2 / d.pixels - d.mean * d.mean) / d.pixels);
  return d;
}

ObjectDifference direct_light_path_against_whitted(const nlohmann::json& material) {
  const nlohmann::json document = nlohmann::json::parse(R"({"format": "duorender-scene", "version": 1,
    "camera": {"position": [0, 3, 6], "look_at": [0, 0, 1], "vfov_deg": 50, "width": 24, "height": 18},
    "shapes": [{"type": "quad", "name": "floor", "material": "floor",
                "corners": [[-6, 0, -6], [-6, 0, 6], [6, 0, 6], [6, 0, -6]]}],
    "lights": [{"type": "area", "name": "panel", "radiance": [4, 4, 4],
                "corners": [[-1, 2, -1], [1, 2, -1], [1, 2, 1], [-1, 2, 1]]}]})");
  nlohmann::json with_material = document;
  with_material["materials"] = {{"floor", material}};
  const Scene scene = parse_scene(with_material, "area_floor.json");
  const Image path = render_with(scene, "pathtrace", {{"spp", 64}, {"pathtrace.max_depth", 1}}).image;
  const Image whitted = render_with(scene, "raytrace", {{"raytrace.light_samples", 64}}).image;
  return object_difference(path, whitted);
}

float value(const Image& image, int x, int y, const std::string& channel) {
  return image.at(x, y, image.channel(channel));
}

glm::vec3 beauty(const Image& image, int x, int y) {
  return {value(image, x, y, "R"), value(image, x, y, "G"), value(image, x, y, "B")};
}

}  // namespace duo::test
