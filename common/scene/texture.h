#pragma once
// Texture maps of a material: the image, how it is sampled (glTF 2.0 §3.8.4's
// samplers, GL's wrap and filter modes) and where on the surface it lies
// (KHR_texture_transform over the mesh's texture coordinates).
#include <cmath>
#include <memory>

#include <glm/glm.hpp>

#include "common/image/texture_image.h"

namespace duo {

enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };  // GL 4.5 §8.14.2

// glTF's sampler (defaults: repeat, linear, trilinear mipmaps). The
// rasterizer samples with it as given; the ray tracer, which point-samples
// each of its aa strata, uses the magnification filter at every distance:
// its supersampling is its minification filter.
struct TextureSampler {
  TextureWrap wrap_s = TextureWrap::Repeat, wrap_t = TextureWrap::Repeat;
  bool mag_linear = true;   // false: nearest
  bool min_linear = true;   // within a level; false: nearest
  bool mipmaps = true;      // minification reads the mip chain
  bool mip_linear = true;   // between levels; false: the nearest level
};

// KHR_texture_transform: uv' = T(offset) · R(rotation) · S(scale) · uv.
struct TextureTransform {
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;  // radians, counter-clockwise in uv as the extension states it
  glm::vec2 scale{1.0f};

  // The 3×3 matrix of the extension's text (column-major), applied to (u, v, 1).
  glm::mat3 matrix() const {
    const float c = std::cos(rotation), s = std::sin(rotation);
    return glm::mat3(glm::vec3(c * scale.x, -s * scale.x, 0.0f), glm::vec3(s * scale.y, c * scale.y, 0.0f),
                     glm::vec3(offset, 1.0f));
  }
  bool identity() const { return offset == glm::vec2(0.0f) && rotation == 0.0f && scale == glm::vec2(1.0f); }
};

struct TextureMap {
  std::shared_ptr<const TextureImage> image;  // null: no map
  TextureSampler sampler;
  TextureTransform transform;
  // normal: the scale of the map's x and y; occlusion: its strength (glTF's
  // normalTexture.scale, occlusionTexture.strength).
  float scale = 1.0f;

  explicit operator bool() const { return image != nullptr; }
};

}  // namespace duo
