#pragma once
// Cascaded shadow maps for a directional light: the camera's depth range over
// the scene bounds is cut into 1–4 slices, and each slice of the view frustum
// gets its own orthographic shadow map, so texels near the camera are small
// and far ones large (Engel, "Cascaded Shadow Maps", ShaderX⁵, 2006).
//
//   splits   the practical split scheme of Zhang et al., "Parallel-Split
//            Shadow Maps for Large-scale Virtual Environments", VRCIA 2006:
//            s_i = λ·n·(f/n)^(i/N) + (1 − λ)·(n + (f − n)·i/N), i = 0 … N
//            (λ = 1 logarithmic, the ideal aliasing distribution; λ = 0
//            uniform); n, f the camera's depth range over the scene bounds.
//   fit      sphere: the slice's minimal bounding sphere, whose size does not
//            change when the camera turns (Valient, "Stable Rendering of
//            Cascaded Shadow Maps", ShaderX⁶, 2008); box: the slice's tight
//            rectangle in light space, more texels on the slice, but its size
//            changes as the camera turns, so edges shimmer.
//   clip     either window is then clipped to the scene's light-space
//            rectangle (texels beyond the scene see nothing; without it the
//            far slices' spheres, wider than the scene, got coarser texels
//            than the single scene-fitted map). Snapped, the texel stays the
//            sphere's (stable) unless the scene is smaller, whose (fixed)
//            texel is then used: a window never exceeds the scene by more
//            than one texel, but one that hangs over the scene's edge keeps
//            the sphere's texel rather than a finer one that would shimmer.
//            The texels are then not square where only one axis is clipped:
//            on scenes/acne-grazing.json every cascade spans the scene's
//            7.2 units of light-space height, so t texels stay the single
//            map's and only s texels shrink (aspect 7.2:1 one map, 1.6–6.3:1
//            cascades). Slope bias alone then leaves acne at lit convex
//            edges (the slab's): a grazing top face whose nearest texel is
//            the side face's is up to tan 85°/2 ≈ 5.7 t texels deeper,
//            and the side face's offset, 2·tan 30° ≈ 1.2 s texels, covers
//            that only at aspect ≥ 4.9. Normal offset removes it.
//   depth    every cascade's depth range is the scene's along the light: it
//            starts at the scene's nearest point, so casters between the
//            slice and the light still cast into it, and biases given in
//            depth steps mean the same world distance in every cascade.
//   range    the depth range split is the camera's over the scene bounds
//            clipped by the frustum's side planes (cascade_depth_range).
//   snap     moves each window's origin to whole texels of a grid fixed in
//            light space (and, for spheres, rounds the radius up to one of 8
//            steps per octave, so the texel size survives small changes of
//            the depth range): a moving camera then shifts the map by whole
//            texels and its edges do not crawl (Valient 2008).
//   blend    the last `blend` fraction of each cascade cross-fades into the
//            next (raster/shaders/shadow_cascade.glsl).
//
// Pure C++ over GLM, no GL: the lighting shader gets the numbers as uniforms.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/camera.h"
#include "common/scene/mesh.h"
#include "common/util/setting_spec.h"
#include "common/util/settings.h"
#include "raster/frustum_fit.h"
#include "raster/shadow/light_view.h"

namespace duo::raster {

// The C++ side of raster/shaders/shadow_cascade.glsl: cascade_index and
// cascade_blend_weight exactly as the shader evaluates them.
namespace cascade_glsl {
using namespace glm;
#define DUO_SHARED inline
#include "raster/shaders/shadow_cascade.glsl"
#undef DUO_SHARED
}  // namespace cascade_glsl

enum class CascadeFit { Sphere, Box };

struct CascadeOptions {
  // [shadow.cascades] Number of cascades, 1 to 4 (DUO_MAX_CASCADES). 1 is a
  // single map fitted to the whole view frustum within the scene.
  int count = 1;

  // [shadow.cascade_lambda] λ of the practical split scheme, in [0, 1]: 0
  // uniform, 1 logarithmic; 0.5 weighs the two equally.
  float lambda = 0.5f;

  // [shadow.cascade_fit] sphere | box (see above). Sphere by default: with
  // snapping, it is the variant whose maps do not shimmer.
  CascadeFit fit = CascadeFit::Sphere;

  // [shadow.cascade_snap] Snap each window to whole texels (bool).
  bool snap = true;

  // [shadow.cascade_blend] Blend band, as a fraction of each cascade's depth
  // extent, in [0, 0.5]; 0 switches cascades abruptly.
  float blend = 0.1f;

  // Reads the settings above, `defaults` (a preset's) where one is not
  // given; throws InputError naming the setting for a value out of range.
  static CascadeOptions read(Settings& settings, const CascadeOptions& defaults);
  static CascadeOptions read(Settings& settings);  // with the member initialisers as defaults
  static std::vector<SettingSpec> settings();      // the declarations read() checks values against

  // "4 cascades, lambda 0.5, sphere fit, snapped, blend 0.1", for reports.
  std::string to_string() const;
};

struct Cascade {
  float near = 0.0f, far = 0.0f;  // the slice's view depths, world units
  // kind DUO_SHADOW_2D; view_projection world → the cascade's clip space;
  // depth the map's depth range along the light, world units (DUO_SHADOW_NONE
  // when the scene is empty).
  LightView view;
  glm::vec2 extent{0.0f};    // the map's width and height, world units (LightView::extent of an orthographic map)
  float texel_world = 0.0f;  // world size of one texel (the larger axis), for normal-offset bias
};

struct Cascades {
  // count + 1 view depths, world units: splits[0] the near, splits[count] the far.
  std::vector<float> splits;
  std::vector<Cascade> cascades;

  // The shader's cascade_far uniform: splits[1 … count], padded with the last.
  glm::vec4 far_splits() const;
  // Which cascade a point at view depth `depth` reads, as the shader does.
  int index(float depth) const;
  // How much of cascade index(depth) + 1 the shader blends in.
  float blend_weight(float depth, float band) const;
};

// The practical split scheme above; near > 0, far > near, count ≥ 1, λ in [0, 1].
std::vector<float> cascade_splits(float near, float far, int count, float lambda);

// The camera's depth range over `bounds`, as frustum_fit fits the camera, but
// with far that of the part of `bounds` inside the frustum's side planes, and
// near at least far/1000: the logarithmic term is undefined at 0, and
// the camera's own floor, far·10⁻⁵, would put the first of 4 logarithmic
// splits at far/5600 (far/178 with this one). Geometry nearer than near
// reads cascade 0 and may fall outside its map (then lit).
DepthRange cascade_depth_range(const Camera& camera, const Bounds3& bounds);

// Distance along the camera's forward axis: the depth the cascades are split in.
float view_depth(const Camera& camera, glm::vec3 p);

// The cascades of a directional light travelling along `direction` (need not
// be unit), each fitted to its slice of the camera's frustum within `bounds`
// for a map of `resolution`² texels. With reversed_z the projections map the
// near side to clip z = w and the far side to 0 (glClipControl GL_ZERO_TO_ONE),
// as fit_light_view's.
Cascades fit_cascades(const Camera& camera, glm::vec3 direction, const Bounds3& bounds, const CascadeOptions& options,
                      int resolution, bool reversed_z = false);

}  // namespace duo::raster
