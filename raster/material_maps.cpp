#include "raster/material_maps.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

namespace duo::raster {
namespace {

GLint gl_wrap(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case TextureWrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
    case TextureWrap::Repeat: break;
  }
  return GL_REPEAT;
}

GLint gl_min_filter(const TextureSampler& s) {
  if (!s.mipmaps) return s.min_linear ? GL_LINEAR : GL_NEAREST;
  if (s.min_linear) return s.mip_linear ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_NEAREST;
  return s.mip_linear ? GL_NEAREST_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST;
}

}  // namespace

GpuMaterialMaps::GpuMaterialMaps(const Scene& scene, float anisotropy) {
  // GL 4.6 core and EXT_texture_filter_anisotropic share the enum's value.
  GLfloat most = 1.0f;
  glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &most);
  if (glGetError() != GL_NO_ERROR || !(most >= 1.0f)) most = 1.0f;
  anisotropy_ = std::clamp(anisotropy, 1.0f, most);
  maps_.resize(scene.materials.size());
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    const Material& material = scene.materials[m];
    const std::array<const TextureMap*, shared::DUO_MAP_COUNT> source = {
        &material.base_color_map, &material.metallic_roughness_map, &material.normal_map, &material.occlusion_map,
        &material.emissive_map};
    for (int k = 0; k < shared::DUO_MAP_COUNT; ++k) {
      const TextureMap& from = *source[std::size_t(k)];
      if (!from) continue;
      any_ = true;
      Map& to = maps_[m][std::size_t(k)];
      to.texture = texture(*from.image, k == shared::DUO_MAP_BASE_COLOR || k == shared::DUO_MAP_EMISSIVE);
      to.sampler = gl::create_sampler();
      to.magnified = gl::create_sampler();
      for (const GLuint s : {to.sampler.get(), to.magnified.get()}) {
        glSamplerParameteri(s, GL_TEXTURE_WRAP_S, gl_wrap(from.sampler.wrap_s));
        glSamplerParameteri(s, GL_TEXTURE_WRAP_T, gl_wrap(from.sampler.wrap_t));
        glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, from.sampler.mag_linear ? GL_LINEAR : GL_NEAREST);
        glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, gl_min_filter(from.sampler));
      }
      if (from.sampler.mipmaps && anisotropy_ > 1.0f)
        glSamplerParameterf(to.sampler.get(), GL_TEXTURE_MAX_ANISOTROPY, anisotropy_);
      to.transform = from.transform.matrix();
      to.scale = from.scale;
    }
  }
}

GLuint GpuMaterialMaps::texture(const TextureImage& image, bool srgb) {
  gl::Texture& t = textures_[{&image, srgb}];
  if (t) return t.get();
  t = gl::create_texture(GL_TEXTURE_2D);
  const int levels = 1 + int(std::floor(std::log2(float(std::max(image.width, image.height)))));
  glTextureStorage2D(t.get(), levels, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, image.width, image.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Row 0 is the image's top and texture coordinate t = 0, as glTF's v = 0.
  glTextureSubImage2D(t.get(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  // The chain by the driver's box filter (GL 4.5 §8.14.4 leaves the filter, and for
  // sRGB formats whether it averages decoded values, to the implementation).
  if (levels > 1) glGenerateTextureMipmap(t.get());
  return t.get();
}

void GpuMaterialMaps::bind(std::uint32_t material, const gl::Program& program) const {
  const auto& maps = maps_[material];
  int bits = 0;
  std::array<glm::mat3, shared::DUO_MAP_COUNT> transforms{};
  for (int k = 0; k < shared::DUO_MAP_COUNT; ++k) {
    const Map& map = maps[std::size_t(k)];
    const auto unit = GLuint(shared::DUO_UNIT_MAPS + k), magnified = unit + GLuint(shared::DUO_MAP_COUNT);
    glBindTextureUnit(unit, map.texture);
    glBindSampler(unit, map.texture ? map.sampler.get() : 0);
    glBindTextureUnit(magnified, map.texture);
    glBindSampler(magnified, map.texture ? map.magnified.get() : 0);
    if (map.texture) bits |= 1 << k;
    transforms[std::size_t(k)] = map.transform;
  }
  program.set("u_maps", bits);
  glProgramUniformMatrix3fv(program.get(), glGetUniformLocation(program.get(), "u_map_transform"),
                            shared::DUO_MAP_COUNT, GL_FALSE, glm::value_ptr(transforms[0]));
  program.set("u_normal_scale", maps[shared::DUO_MAP_NORMAL].scale);
  program.set("u_occlusion_strength", maps[shared::DUO_MAP_OCCLUSION].scale);
}

void GpuMaterialMaps::unbind() {
  for (int k = 0; k < 2 * shared::DUO_MAP_COUNT; ++k) {
    glBindTextureUnit(GLuint(shared::DUO_UNIT_MAPS + k), 0);
    glBindSampler(GLuint(shared::DUO_UNIT_MAPS + k), 0);
  }
}

}  // namespace duo::raster
