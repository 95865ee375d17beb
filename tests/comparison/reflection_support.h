#pragma once
// Scenes and error measures shared by the reflection comparison tests: a box
// room with differently coloured walls (so a wrong reflected direction shows
// as a wrong colour), and the reflection.R/G/B error over one mirror's pixels.
#include <cmath>
#include <cstdio>
#include <string>

#include "common/image/image.h"
#include "common/render/render_result.h"
#include "common/scene/shapes.h"
#include "tests/support/scene_builders.h"

namespace duo::test {

// The room [−h.x, h.x] × [0, 2h.y] × [−h.z, h.z]: six quads facing inwards,
// each its own colour; the floor's material is `floor` (a mirror or diffuse).
inline void add_room(Scene& scene, glm::vec3 h, const Material& floor) {
  const float top = 2.0f * h.y;
  auto wall = [&](std::array<glm::vec3, 4> c, glm::vec3 albedo, const std::string& name) {
    add_mesh(scene, make_quad(c), add_material(scene, diffuse(albedo)), name);
  };
  add_mesh(scene, make_quad({glm::vec3(h.x, 0, -h.z), {-h.x, 0, -h.z}, {-h.x, 0, h.z}, {h.x, 0, h.z}}),
           add_material(scene, floor), "floor");
  wall({glm::vec3(-h.x, top, -h.z), {h.x, top, -h.z}, {h.x, top, h.z}, {-h.x, top, h.z}}, {0.8f, 0.8f, 0.8f}, "ceiling");
  wall({glm::vec3(-h.x, 0, -h.z), {h.x, 0, -h.z}, {h.x, top, -h.z}, {-h.x, top, -h.z}}, {0.2f, 0.7f, 0.2f}, "back");
  wall({glm::vec3(h.x, 0, h.z), {-h.x, 0, h.z}, {-h.x, top, h.z}, {h.x, top, h.z}}, {0.7f, 0.7f, 0.2f}, "front");
  wall({glm::vec3(-h.x, 0, h.z), {-h.x, 0, -h.z}, {-h.x, top, -h.z}, {-h.x, top, h.z}}, {0.8f, 0.2f, 0.2f}, "left");
  wall({glm::vec3(h.x, 0, -h.z), {h.x, 0, h.z}, {h.x, top, h.z}, {h.x, top, -h.z}}, {0.2f, 0.3f, 0.8f}, "right");
}

struct ReflectionError {
  std::size_t pixels = 0;
  double rmse = 0.0, max_abs = 0.0;
};

// reflection.R/G/B of `test` against `reference` over the pixels both see
// object `id` on; with `margin` > 0 only pixels whose (2·margin+1)² block is
// all that object in both images and whose reference reflection has no jump
// (neighbours within `smooth` of each other, relative): away from the
// mirror's outline and from outlines seen in it.
inline ReflectionError reflection_error(const Image& reference, const Image& test, float id, int margin = 0,
                                        float smooth = 0.0f) {
  const int oid = reference.channel("objectid"), toid = test.channel("objectid");
  const int rr = reference.channel("reflection.R"), tr = test.channel("reflection.R");
  auto interior = [&](int x, int y) {
    for (int dy = -margin; dy <= margin; ++dy)
      for (int dx = -margin; dx <= margin; ++dx) {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= reference.width() || v >= reference.height()) return false;
        if (reference.at(u, v, oid) != id || test.at(u, v, toid) != id) return false;
        for (int c = 0; c < 3; ++c) {
          const float a = reference.at(u, v, rr + c), b = reference.at(x, y, rr + c);
          if (margin > 0 && std::abs(a - b) > smooth * std::max(std::abs(b), 1e-3f)) return false;
        }
      }
    return true;
  };
  ReflectionError e;
  double sum = 0.0;
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      if (!interior(x, y)) continue;
      ++e.pixels;
      for (int c = 0; c < 3; ++c) {
        const double d = double(test.at(x, y, tr + c)) - double(reference.at(x, y, rr + c));
        sum += d * d;
        e.max_abs = std::max(e.max_abs, std::abs(d));
      }
    }
  e.rmse = e.pixels ? std::sqrt(sum / double(3 * e.pixels)) : 0.0;
  return e;
}

// The reflection passes' times (ms) of a raster render, for the log.
inline void print_reflection_passes(const char* label, const RenderResult& r) {
  std::printf("  %s passes:", label);
  for (const PassTime& p : r.passes)
    if (p.name.rfind("reflection", 0) == 0 || p.name == "lighting") std::printf(" %s %.2f ms", p.name.c_str(), p.ms);
  std::printf("\n");
}

}  // namespace duo::test
