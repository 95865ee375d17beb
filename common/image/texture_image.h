#pragma once
// Texture images: 8-bit RGBA texels decoded from PNG or JPEG (OpenImageIO),
// as a material's texture maps hold them (common/scene/texture.h).
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace duo {

// The texels as the file stores them (sRGB or not: the map that reads them
// knows), row 0 the image's top: texture coordinate v = 0 (glTF's convention;
// OBJ's v is flipped on import). Grey is replicated to rgb, a missing alpha is
// 255, 16-bit channels are rounded to 8 bits.
struct TextureImage {
  std::string name;  // the file, or "<file>: /images/<i>", for messages
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width · height · 4

  glm::u8vec4 texel(int x, int y) const {
    const std::uint8_t* t = &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
    return {t[0], t[1], t[2], t[3]};
  }
};

// Decodes an image file's bytes; `name` names it in errors. Throws InputError
// for bytes that are no readable image, a side above kMaxImageSide (16384, what
// the GL drivers in use offer as GL_MAX_TEXTURE_SIZE) or
// texels past the memory cap (common/util/resource_limits.h).
TextureImage decode_texture(std::span<const std::uint8_t> bytes, const std::string& name);
// The same for a file, read as a regular file.
TextureImage read_texture(const std::filesystem::path& path);

// Texture files read so far, by path: a file several maps name is decoded once.
using TextureFiles = std::map<std::filesystem::path, std::shared_ptr<const TextureImage>>;
// The file at `path`, read (read_texture) unless `files` holds it.
std::shared_ptr<const TextureImage> read_texture_once(const std::filesystem::path& path, TextureFiles& files);

}  // namespace duo
