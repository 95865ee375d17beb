#pragma once
// Where each light's shadow map looks from, fitted to the scene's bounds so
// the map's texels and depth range go where the geometry is:
//   directional: orthographic along the light direction, its rectangle and
//                depth range the bounding box seen from the light;
//   spot:        perspective from the light with a vertical and horizontal
//                field of view of 2·outer_deg, near/far fitted to the box;
//   point:       a cube, six 90° perspective faces, near/far fitted to the box;
//   area:        the point light's cube at the quad's centre (its cosine lobe
//                reaches 90°, and both sides when two-sided).
// Lights with a size (radius, angular_radius_deg, an area light's quad) are
// shadowed from their centre; the PCSS filter widens the penumbra by
// LightView::light_size (raster/shadow/filters/pcss.glsl), the other filters
// do not see the size.
// A spot wider than kMaxSpotHalfAngleDeg uses the cube too: one perspective
// map of 2·80° already spends its texels at the rim (tan 80° ≈ 5.7 times the
// centre's footprint) and cannot reach 90°.
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "common/scene/light.h"
#include "common/scene/mesh.h"
#include "raster/frustum_fit.h"

namespace duo::raster {

inline constexpr float kMaxSpotHalfAngleDeg = 80.0f;
// Smallest near/far of a light's perspective map. Shadow maps store standard
// (not reversed) depth, whose step at distance z is about 2⁻²⁴·z²/near, so
// near = far/1000 keeps it under 6e-5·far (0.04 mm in the Cornell box);
// casters nearer the light than near are clipped.
inline constexpr float kShadowMinNearOverFar = 1e-3f;

struct LightView {
  int kind = 0;                           // DUO_SHADOW_* (raster/shaders/raster_shared.glsl)
  glm::mat4 view_projection{1.0f};        // DUO_SHADOW_2D: world to the light's clip space
  std::array<glm::mat4, 6> faces{};       // DUO_SHADOW_CUBE: world to each face's clip space, GL face order +X −X +Y −Y +Z −Z
  DepthRange depth;                       // near/far along the view axis, world units (every face of a cube)
  // What the receiver-side biases and PCSS need to turn texels into world
  // units (raster/shaders/shadow_receiver.glsl):
  bool perspective = false;               // spot and cube maps; directional maps are orthographic
  glm::vec3 eye{0.0f};                    // perspective: the light's position (the cube's centre)
  glm::vec3 forward{0.0f, 0.0f, -1.0f};   // DUO_SHADOW_2D: unit view axis, towards the scene
  glm::vec2 extent{0.0f};                 // the map's width and height: world units (orthographic), or
                                          // per unit of view depth (perspective: 2·tan(half angle))
  // PCSS's light size: tan(angular radius) for a directional light; the
  // emitter's radius (world units) for spot and point lights; for an area
  // light the radius of the disk of the emitter's area, √(A/π). 0: a hard light.
  float light_size = 0.0f;
  // An area light's own mesh (index into Scene::meshes; −1 = none) casts no
  // shadow into its map: the map's eye sits on or inside it.
  std::int32_t excluded_mesh = -1;
};

// The light's view of `bounds`; kind DUO_SHADOW_NONE when the box is empty
// (no geometry casts or receives). With reversed_z the projections map near
// to clip z = w and far to 0, for glClipControl(GL_ZERO_TO_ONE): window depth
// n·(f − d)/(d·(f − n)) for perspective maps, (f − d)/(f − n) for
// orthographic ones, d the view depth. They are built directly rather than as
// a remap of the standard projection: (w − z)/2 with w ≈ z cancels to a few
// significant bits exactly where reversed float32 depth should be finest.
LightView fit_light_view(const Light& light, const Bounds3& bounds, bool reversed_z = false);

}  // namespace duo::raster
