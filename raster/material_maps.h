#pragma once
// The scene's texture maps on the GPU (common/scene/material.h): each image
// uploaded once per colour space it is read in (sRGB for base colour, linear
// for the others) with its full mip chain, and a sampler per map with the
// map's wrap and filters and the frame's anisotropy.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "raster/gl/object.h"
#include "raster/gl/program.h"
#include "raster/shaders/raster_shared.h"

namespace duo::raster {

// The source line that makes a program with material_maps.glsl look its maps
// up (`maps`) or fold every lookup away: llvmpipe runs both sides of a uniform
// branch under a mask, so a scene without maps gets programs without them.
inline std::string maps_variant(bool maps) {
  return std::string("const bool DUO_MAPS = ") + (maps ? "true" : "false") + ";\n";
}

class GpuMaterialMaps {
 public:
  // `anisotropy`: the most samples an anisotropic footprint takes (1: off),
  // clamped to the driver's GL_MAX_TEXTURE_MAX_ANISOTROPY.
  GpuMaterialMaps(const Scene& scene, float anisotropy);

  // Whether any material has a map (else the G-buffer draws the scene in one call).
  bool any() const { return any_; }
  // Binds material `material`'s maps to DUO_UNIT_MAPS + DUO_MAP_* and sets
  // `program`'s u_maps, u_map_transform, u_normal_scale and u_occlusion_strength.
  void bind(std::uint32_t material, const gl::Program& program) const;
  // Unbinds the map units (both sets).
  static void unbind();
  float anisotropy() const { return anisotropy_; }

 private:
  struct Map {
    GLuint texture = 0;  // owned by textures_
    gl::Sampler sampler, magnified;  // magnified: the same without anisotropy (gbuffer_fs.glsl: map_lookup)
    glm::mat3 transform{1.0f};
    float scale = 1.0f;
  };
  GLuint texture(const TextureImage& image, bool srgb);

  std::map<std::pair<const TextureImage*, bool>, gl::Texture> textures_;
  std::vector<std::array<Map, shared::DUO_MAP_COUNT>> maps_;  // per material, by DUO_MAP_*
  float anisotropy_ = 1.0f;
  bool any_ = false;
};

}  // namespace duo::raster
