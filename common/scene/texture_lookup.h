#pragma once
// Texture lookups on the CPU as OpenGL 4.5 §8.14 defines them for level 0, so
// the ray tracer reads the texels the rasterizer's sampler reads: wrap modes on
// integer texel coordinates, nearest or bilinear filtering, sRGB decoded per
// texel before filtering (§8.24).
#include <glm/glm.hpp>

#include "common/scene/material.h"
#include "common/scene/texture.h"

namespace duo {

// The texel coordinate along an axis of `size` texels after `wrap` (§8.14.2).
int wrap_texel(int i, int size, TextureWrap wrap);

// The map at texture coordinate uv (transformed by the map's
// KHR_texture_transform), filtered by its magnification filter; rgb decoded
// from sRGB when `srgb`, alpha always linear. Values in [0, 1].
glm::vec4 texture_lookup(const TextureMap& map, glm::vec2 uv, bool srgb);

// m's factors with its base-colour, metallic-roughness and emissive maps applied at uv
// (common/shading/shading.glsl, "Texture maps").
SurfaceMaterial surface_material(const Material& m, glm::vec2 uv);

}  // namespace duo
