#pragma once
// Moment pass: renders one light's moment shadow map for a moment filter
// (raster/shadow/filters/: vsm, evsm, msm; raster/shadow/vsm_options.h) — the
// moments of the nearest caster's linear depth, as the filter defines them —
// then filters it with a separable
// Gaussian (two full-screen passes through a scratch layer), so the lighting
// pass's bilinear lookups (raster/shaders/shadow_vsm.glsl) see filtered
// moments; optional mipmaps once every layer is done. No depth bias: the
// variance floor and Chebyshev's bound take its place.
//
// Inputs: the scene's buffers, a light's 2D view (directional, spot or one
// cascade), the options. Output: the layer of MomentMaps. Lights whose view
// is a cube (point, area, spots wider than 80°) are not supported:
// require_moment_views rejects them up front.
//
// Storage: every moment map of a frame has the same size and format, one
// layer each of one GL_TEXTURE_2D_ARRAY, sampled bilinearly with
// clamp-to-edge (trilinearly with mipmaps), so the lighting pass binds one
// texture (DUO_UNIT_MOMENT_MAPS) however many lights or cascades there are.
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/light.h"
#include "raster/gl/program.h"
#include "raster/scene_gpu.h"
#include "raster/shadow/light_view.h"
#include "raster/shadow/vsm_options.h"

namespace duo::raster {

struct MomentMaps {
  const ShadowFilterType* filter = nullptr;  // the moment filter they were allocated for
  int resolution = 0;  // texels per side
  int layers = 0;
  int levels = 1;       // mip levels (1 without mipmaps)
  gl::Texture moments;  // GL_TEXTURE_2D_ARRAY: the maps, RG32F / RGBA32F / RGBA16F
  gl::Texture scratch;  // GL_TEXTURE_2D_ARRAY of one layer: the blur's horizontal pass
  gl::Texture depth;    // DEPTH_COMPONENT32F, resolution²: the depth test while a layer renders
};

// The light view's matrix with its z row replaced by the light's linear depth
// d in [0, 1]: x, y and w stay the clip space's (so (x, y)/w is the map
// position as in the hard lookups), while z, read without dividing by w, is
//   orthographic: the window depth 0.5·z_ndc + 0.5 (already linear);
//   perspective:  (w − near)/(far − near), w the axial distance from the light.
// Linear depth keeps the moments' precision and the filter's meaning even
// across a spot light's map. `depth` is the perspective view's near/far
// (LightView::depth); orthographic views ignore it.
glm::mat4 moment_matrix(const glm::mat4& view_projection, DepthRange depth);
inline glm::mat4 moment_matrix(const LightView& view) { return moment_matrix(view.view_projection, view.depth); }

// The blur's weights: taps 0 … radius of a normalised Gaussian of the given
// width (VsmOptions::blur); {1} when width < 2 (no blur).
std::vector<float> moment_blur_weights(float width);

// Throws InputError "shadow.filter=vsm: point lights are not supported (cube
// moment maps are not implemented): light '…' …" for the first light whose
// view is a cube. `views` as ShadowMaps::views.
void require_moment_views(const std::vector<Light>& lights, const std::vector<LightView>& views,
                          const ShadowFilterType& filter);

// Storage for `layers` maps of resolution² in the options' format; throws
// InputError when it exceeds the GL limits (queried, not assumed).
MomentMaps allocate_moment_maps(const VsmOptions& options, int resolution, int layers);

class MomentPass {
 public:
  MomentPass();  // needs a current context; each filter's render program is compiled on its first use

  // Renders the moments of `view` into `layer` (nothing for DUO_SHADOW_NONE).
  void render(const GpuScene& scene, const LightView& view, const VsmOptions& options, MomentMaps& maps,
              int layer) const;
  // Filters `layer` with the options. Gaussian (nothing when it is < 2 texels).
  void blur(const VsmOptions& options, MomentMaps& maps, int layer) const;
  // Builds the blur program blur() will use (a no-op without blur), so its
  // compile and link are not timed as part of a blur pass.
  void prepare_blur(const VsmOptions& options) const;
  // render, then blur.
  void execute(const GpuScene& scene, const LightView& view, const VsmOptions& options, MomentMaps& maps,
               int layer) const {
    render(scene, view, options, maps, layer);
    blur(options, maps, layer);
  }
  // With mipmaps: fills every level of every layer from level 0. Call once,
  // after the last layer's blur.
  void build_mipmaps(MomentMaps& maps) const;

 private:
  // The blur's program for one set of weights (they are compile-time
  // constants of its shader), compiled on first use.
  const gl::Program& blur_program(const std::vector<float>& weights) const;

  // The render program of a moment filter (its shadow_filter_moments), by name.
  const gl::Program& render_program(const ShadowFilterType& filter) const;

  mutable std::map<std::string, gl::Program> render_programs_;
  mutable std::map<std::string, gl::Program> blur_programs_;  // by their weights' source; used inside a Session only
  gl::VertexArray no_vertices_;  // the blur's full-screen triangle needs a vertex array, even an empty one
};

}  // namespace duo::raster
