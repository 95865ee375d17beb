#pragma once
// The analytic geometry the ray tracer's tests check renders against, and
// shorthands for rendering and reading pixels. Scenes are built with
// tests/support/scene_builders.h.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "common/render/render_result.h"
#include "common/scene/scene.h"

namespace duo::test {

// The primary ray of pixel (x, y), exactly as the renderer forms it.
glm::vec3 pixel_direction(const Camera& camera, int x, int y);

// Parameter t > 0 where the ray origin + t·dir meets the plane dot(n, p) = dot(n, on_plane).
std::optional<float> ray_plane(glm::vec3 origin, glm::vec3 dir, glm::vec3 n, glm::vec3 on_plane);

// Whether the segment origin + t·dir, t in (0, tmax], meets the box (slab test).
bool segment_hits_box(glm::vec3 origin, glm::vec3 dir, float tmax, const Bounds3& box);
Bounds3 grown(Bounds3 box, float margin);  // margin < 0 shrinks

// The ray tracer with default settings and `threads` threads (0 = all).
RenderResult render(const Scene& scene, int threads = 0);
// Integrator `integrator` with the settings `sets` (name, value), no progress line.
RenderResult render_with(const Scene& scene, const std::string& integrator,
                         std::vector<std::pair<std::string, nlohmann::json>> sets, int threads = 0);
// Same channels and every float's bits equal.
bool bit_identical(const Image& a, const Image& b);

// An equirect environment: a width × height RGB map whose texel (x, y) is
// texel(x, y) (row 0 at the top, v = 0), turned by rotation_deg about +y.
Environment equirect_environment(int width, int height, const std::function<glm::vec3(int, int)>& texel,
                                 float rotation_deg = 0.0f);

// The grey beauty difference test − reference over the pixels where the test
// sees object 1: its mean, the standard error of that mean (from the
// differences' spread, so the image's own variation cancels), and the
// reference's mean and peak grey there.
struct ObjectDifference {
  double mean = 0, se = 0, reference_mean = 0, reference_peak = 0;
  int pixels = 0;
};
ObjectDifference object_difference(const Image& test, const Image& reference);

// A 12 × 12 floor of `material` (a scene-format material, JSON) under a 2 × 2
// area light 2 up (radiance 4), its highlight in view of a 24 × 18 camera:
// the path tracer's direct light (spp 64, max_depth 1: NEE + BSDF sampling
// with MIS) against Whitted's NEE alone (64 light samples).
ObjectDifference direct_light_path_against_whitted(const nlohmann::json& material);

// Channel value of pixel (x, y) by name.
float value(const Image& image, int x, int y, const std::string& channel);
glm::vec3 beauty(const Image& image, int x, int y);

}  // namespace duo::test
