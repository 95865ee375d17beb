#pragma once
// Shadow pass: renders one light's shadow map, the depth of the nearest
// caster as seen from the light, with the caster-side settings of
// raster/shadow/shadow_options.h: depth format, standard or reversed depth,
// face culling, and the slope bias (glPolygonOffset, glPolygonOffsetClamp
// where a clamp is asked for, or the same offset computed in the fragment
// shader, raster/shaders/shadow_slope_fs.glsl). Runs once per light, and only
// for lights of a scene that has geometry (a map nothing would read is not
// rendered).
//
// Inputs: the scene's buffers, the light's fitted view, the options.
// Output: the light's layer of ShadowMaps.
//
// Cascades (shadow.cascades > 1, directional lights only): the light's
// `count` maps are consecutive layers of the 2D array, each at
// shadow.resolution², each fitted by fit_cascades (raster/shadow/cascades.h)
// and rendered by its own execute(…, cascade) call (timed as
// shadow.<light>.c<k>). Spot, point and area lights keep one map.
//
// Storage: every map of a frame has the same resolution and format, so the
// 2D maps (directional, spot) are the layers of one GL_TEXTURE_2D_ARRAY and
// the cubes (point, area, wide spot) the cubes of one
// GL_TEXTURE_CUBE_MAP_ARRAY. The lighting pass then samples two textures
// however many lights there are.
#include <cstddef>
#include <vector>

#include "raster/gl/program.h"
#include "raster/scene_gpu.h"
#include "raster/shadow/cascades.h"
#include "raster/shadow/light_view.h"
#include "raster/shadow/shadow_options.h"

namespace duo::raster {

struct ShadowMaps {
  int resolution = 0;             // texels per side (per face for cubes)
  DepthFormat format = DepthFormat::Unorm24;
  bool reversed_z = false;        // views' matrices are remapped to near → 1, far → 0 in clip [0, w]
  gl::Texture maps_2d;            // GL_TEXTURE_2D_ARRAY, empty when no light needs one (or moments, planar)
  gl::Texture cubes;              // GL_TEXTURE_CUBE_MAP_ARRAY, empty when no light needs one (or moments, planar)
  std::vector<LightView> views;   // per light, in scene order (matrices as the maps were rendered)
  std::vector<int> layers;        // per light: its (first) layer of maps_2d or its cube of cubes
  // Per light: a directional light's cascades when options.cascades.count > 1
  // (its maps are layers layers[i] … layers[i] + count − 1), else empty.
  std::vector<Cascades> cascades;
  int cascade_count(std::size_t light) const { return int(cascades[light].cascades.size()); }
};

// Most memory the maps of one frame may take. llvmpipe keeps textures in
// system memory and a GPU in its own; a request beyond this (eight point
// lights at 8192² are 12 GiB) is refused with a message naming
// shadow.resolution rather than left to fail or swap.
inline constexpr double kShadowMemoryBudgetBytes = 4.0 * 1024 * 1024 * 1024;

// Fits every light's view to `bounds` (with the reversed-depth remap when
// options.reversed_z) and allocates the storage for their maps. Throws
// InputError naming shadow.resolution when the maps exceed a GL limit
// (GL_MAX_TEXTURE_SIZE, GL_MAX_CUBE_MAP_TEXTURE_SIZE, GL_MAX_ARRAY_TEXTURE_LAYERS)
// or kShadowMemoryBudgetBytes.
// With options.cascades.count > 1 a directional light gets that many
// layers, fitted by fit_cascades to `camera`'s frustum (required then).
// With a moment filter or shadow.technique=planar only the views
// and layers are filled: maps_2d and cubes stay empty, as nothing reads them.
ShadowMaps allocate_shadow_maps(const std::vector<Light>& lights, const Bounds3& bounds, const ShadowOptions& options,
                                const Camera* camera = nullptr);

class ShadowPass {
 public:
  ShadowPass();  // compiles the programs and looks up glPolygonOffsetClamp; needs a current context
  // Renders light `light`'s map (all six faces of a cube) into `maps`; for a
  // cascaded light, cascade `cascade`'s map (layer layers[light] + cascade).
  void execute(const GpuScene& scene, const ShadowOptions& options, ShadowMaps& maps, std::size_t light,
               int cascade = -1) const;

  // Whether the driver offers glPolygonOffsetClamp (GL 4.6 or ARB/EXT_polygon_offset_clamp).
  bool has_polygon_offset_clamp() const { return polygon_offset_clamp_ != nullptr; }

 private:
  gl::Program program_;        // depth only: polygon offset by the fixed function
  gl::Program slope_program_;  // writes gl_FragDepth with the slope bias computed in the shader
  PFNGLPOLYGONOFFSETCLAMPPROC polygon_offset_clamp_ = nullptr;
};

}  // namespace duo::raster
