#include "common/scene/texture_lookup.h"

#include <array>
#include <cmath>

namespace duo {
namespace {

// 8-bit sRGB to linear by IEC 61966-2-1's formula, a table of its 256 values
// (GL 4.5 §8.24 allows any conversion within its stated precision).
const std::array<float, 256>& srgb_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      t[std::size_t(i)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table;
}

glm::vec4 decoded(const TextureImage& image, int x, int y, bool srgb) {
  const glm::u8vec4 t = image.texel(x, y);
  if (!srgb) return glm::vec4(t) / 255.0f;
  const std::array<float, 256>& table = srgb_table();
  return {table[t.r], table[t.g], table[t.b], float(t.a) / 255.0f};
}

}  // namespace

int wrap_texel(int i, int size, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::ClampToEdge:
      return i < 0 ? 0 : i >= size ? size - 1 : i;
    case TextureWrap::MirroredRepeat: {
      // (size − 1) − mirror((i mod 2·size) − size), mirror(a) = a ≥ 0 ? a : −(1 + a)
      const int period = 2 * size;
      const int a = ((i % period) + period) % period - size;
      return (size - 1) - (a >= 0 ? a : -(1 + a));
    }
    case TextureWrap::Repeat:
      break;
  }
  return ((i % size) + size) % size;
}

glm::vec4 texture_lookup(const TextureMap& map, glm::vec2 uv, bool srgb) {
  const TextureImage& image = *map.image;
  if (!map.transform.identity()) uv = glm::vec2(map.transform.matrix() * glm::vec3(uv, 1.0f));
  const TextureSampler& s = map.sampler;
  // Texel space: u = s·w, the centre of texel i at i + 0.5. Far-off
  // coordinates are taken modulo the wrap's period first, where float keeps
  // the fraction (GL leaves their precision to the implementation).
  glm::vec2 texel = uv * glm::vec2(image.width, image.height);
  if (!(std::isfinite(texel.x) && std::isfinite(texel.y))) return decoded(image, 0, 0, srgb);
  const auto reduce = [](float t, int size, TextureWrap wrap) {
    const float period = float(wrap == TextureWrap::MirroredRepeat ? 2 * size : size);
    return wrap == TextureWrap::ClampToEdge ? glm::clamp(t, -1.0f, float(size) + 1.0f) : t - period * std::floor(t / period);
  };
  texel = {reduce(texel.x, image.width, s.wrap_s), reduce(texel.y, image.height, s.wrap_t)};
  if (!s.mag_linear) {
    const int x = wrap_texel(int(std::floor(texel.x)), image.width, s.wrap_s);
    const int y = wrap_texel(int(std::floor(texel.y)), image.height, s.wrap_t);
    return decoded(image, x, y, srgb);
  }
  const glm::vec2 corner = texel - 0.5f;
  const glm::vec2 base = glm::floor(corner), f = corner - base;
  const int x0 = wrap_texel(int(base.x), image.width, s.wrap_s), x1 = wrap_texel(int(base.x) + 1, image.width, s.wrap_s);
  const int y0 = wrap_texel(int(base.y), image.height, s.wrap_t), y1 = wrap_texel(int(base.y) + 1, image.height, s.wrap_t);
  const glm::vec4 top = glm::mix(decoded(image, x0, y0, srgb), decoded(image, x1, y0, srgb), f.x);
  const glm::vec4 bottom = glm::mix(decoded(image, x0, y1, srgb), decoded(image, x1, y1, srgb), f.x);
  return glm::mix(top, bottom, f.y);
}

SurfaceMaterial surface_material(const Material& m, glm::vec2 uv) {
  SurfaceMaterial out = m;
  if (m.base_color_map) out.albedo *= glm::vec3(texture_lookup(m.base_color_map, uv, true));
  if (m.metallic_roughness_map && m.type == MaterialType::MetallicRoughness) {
    const glm::vec4 t = texture_lookup(m.metallic_roughness_map, uv, false);
    out.metallic *= t.b;
    out.roughness *= t.g;
  }
  if (m.emissive_map && m.type == MaterialType::Emissive)
    out.radiance *= glm::vec3(texture_lookup(m.emissive_map, uv, true));
  return out;
}

}  // namespace duo
