#pragma once
// Readback: copies the image-size targets into a duo::Image with
// channels::standard(scene). GL's row 0 is the bottom of the picture and the
// Image's the top, so rows are flipped. The raster channels come straight
// from the G-buffer (or its resolve, with aa > 1): depth is its stored camera
// distance, normal its camera-facing shading normal, albedo its albedo
// channel, objectid its id.
#include <vector>

#include "common/image/image.h"
#include "common/scene/scene.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/passes/lighting_pass.h"

namespace duo::raster {

// The textures readback copies, all width × height: beauty, position (a: the
// distance to the camera), normal and albedo RGBA32F, object ids (RG32UI: red the id; green as coverage_samples says), and
// the visibility targets, four lights each. Names only: the passes own them.
struct ImageTargets {
  int width = 0, height = 0;
  GLuint beauty = 0, position = 0, normal = 0, albedo = 0, object_id = 0;
  std::vector<GLuint> visibility;
  // Cascaded shadow maps only (shadow.cascades > 1): the cascade targets, four
  // lights each, at cascade_scale × the image's size (the lighting pass's,
  // so aa when the image is resolved), box-averaged on readback into the
  // cascade.<light> channels. Empty: no cascade channels.
  std::vector<GLuint> cascade;
  int cascade_scale = 1;
  // ao.technique ≠ none: the beauty's alpha (the lighting pass's occlusion) becomes the `ao` channel.
  bool ambient_occlusion = false;
  // A mirror in the scene: the reflection passes' RGBA32F target at
  // reflection_scale × the image's size (the G-buffer's), box-averaged on
  // readback into reflection.R/G/B (the last channels), as the ray tracer's.
  GLuint reflection = 0;
  int reflection_scale = 1;
  // 0: the ids target is the G-buffer's (one sample per pixel; its green is the
  // material word): a pixel is covered when its id is not 0. n: the resolve's,
  // whose green counts the covered of n samples. Either gives the A channel.
  int coverage_samples = 0;
};

// The G-buffer's and lighting pass's own targets: the image's when aa = 1.
ImageTargets image_targets(const GBuffer& gbuffer, const Lighting& lighting);
// Adds the lighting pass's cascade targets (none without cascades), drawn at
// `scale` × the image's size.
void add_cascade_targets(ImageTargets& targets, const Lighting& lighting, int scale);

Image read_back(const Scene& scene, const ImageTargets& targets);

}  // namespace duo::raster
