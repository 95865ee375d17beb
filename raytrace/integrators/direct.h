#pragma once
// Direct lighting with hard shadows: the reference for the rasterizer's shadow
// maps. See direct.cpp for the model and the channel definitions.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/image/channels.h"
#include "common/scene/scene.h"
#include "common/shading/shading.h"
#include "raytrace/embree/scene_build.h"

namespace duo::raytrace {

struct RayCount {
  std::uint64_t primary = 0;
  std::uint64_t shadow = 0;
};

class DirectIntegrator {
 public:
  DirectIntegrator(const Scene& scene, const SceneBvh& bvh);

  // Writes the channels::standard(scene) values of pixel (x, y) into `out` (one
  // pixel of the image, in that channel order) and counts the rays it traced.
  // Thread-safe; depends on nothing but (x, y).
  void render_pixel(int x, int y, std::span<float> out, RayCount& rays) const;

  std::string to_string() const;

 private:
  const Scene& scene_;
  const SceneBvh& bvh_;
  PrimaryRays primary_rays_;
  std::vector<shading::LightParams> lights_;  // the scene's lights in the shader's form
  channels::StandardLayout layout_;
};

}  // namespace duo::raytrace
