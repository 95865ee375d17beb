#pragma once
// Shadow pass: renders one light's shadow map, the depth of the nearest
// caster as seen from the light, with slope-scaled polygon offset
// (raster/shadow/shadow_options.h). Runs once per light, and only for lights
// of a scene that has geometry (a map nothing would read is not rendered).
//
// Inputs: the scene's buffers, the light's fitted view, the options.
// Output: the light's layer of ShadowMaps.
//
// Storage: every map of a frame has the same resolution, so the 2D maps
// (directional, spot) are the layers of one GL_TEXTURE_2D_ARRAY and the cubes
// (point, wide spot) the cubes of one GL_TEXTURE_CUBE_MAP_ARRAY, both
// DEPTH_COMPONENT24 (a fixed depth step, 2⁻²⁴ of the range, so polygon
// offset units mean the same everywhere in a map). The lighting pass then
// samples two textures however many lights there are.
#include <cstddef>
#include <vector>

#include "raster/gl/program.h"
#include "raster/scene_gpu.h"
#include "raster/shadow/light_view.h"
#include "raster/shadow/shadow_options.h"

namespace duo::raster {

struct ShadowMaps {
  int resolution = 0;             // texels per side (per face for cubes)
  gl::Texture maps_2d;            // GL_TEXTURE_2D_ARRAY, empty when no light needs one
  gl::Texture cubes;              // GL_TEXTURE_CUBE_MAP_ARRAY, empty when no light needs one
  std::vector<LightView> views;   // per light, in scene order
  std::vector<int> layers;        // per light: its layer of maps_2d or its cube of cubes
};

// Fits every light's view to `bounds` and allocates the storage for their maps.
ShadowMaps allocate_shadow_maps(const std::vector<Light>& lights, const Bounds3& bounds, int resolution);

class ShadowPass {
 public:
  ShadowPass();  // compiles the program; needs a current context
  // Renders light `light`'s map (all six faces of a cube) into `maps`.
  void execute(const GpuScene& scene, const ShadowOptions& options, ShadowMaps& maps, std::size_t light) const;

 private:
  gl::Program program_;
};

}  // namespace duo::raster
