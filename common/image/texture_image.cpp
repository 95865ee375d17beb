#include "common/image/texture_image.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "common/util/error.h"
#include "common/util/regular_file.h"
#include "common/util/resource_limits.h"

namespace duo {
namespace {

// OpenImageIO picks its reader by the name's extension first: name the bytes
// by their signature, so a JPEG in a ".png" (or an extension-less data URI) reads.
const char* format_name(std::span<const std::uint8_t> bytes) {
  if (bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' && bytes[3] == 'G') return "texture.png";
  if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) return "texture.jpg";
  return "texture";
}

}  // namespace

TextureImage decode_texture(std::span<const std::uint8_t> bytes, const std::string& name) {
  OIIO::Filesystem::IOMemReader proxy(const_cast<std::uint8_t*>(bytes.data()), bytes.size());
  auto in = OIIO::ImageInput::open(format_name(bytes), nullptr, &proxy);
  if (!in) throw InputError(name + ": not a readable PNG or JPEG image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.depth > 1)
    throw InputError(name + ": the image has no pixels");
  if (spec.width > kMaxImageSide || spec.height > kMaxImageSide)
    throw InputError(name + ": " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                     " texels, above the largest texture side " + std::to_string(kMaxImageSide));
  const std::uint64_t texels = std::uint64_t(spec.width) * std::uint64_t(spec.height);
  const int channels = std::min(spec.nchannels, 4);
  require_memory(name, texels * (4 + std::uint64_t(channels)));
  std::vector<std::uint8_t> file_texels(texels * std::size_t(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, file_texels.data()))
    throw InputError(name + ": cannot decode the image: " + in->geterror());
  TextureImage out{name, spec.width, spec.height, std::vector<std::uint8_t>(texels * 4)};
  for (std::size_t p = 0; p < texels; ++p) {
    const std::uint8_t* from = &file_texels[p * std::size_t(channels)];
    std::uint8_t* to = &out.rgba[p * 4];
    const bool grey = channels <= 2;
    for (int c = 0; c < 3; ++c) to[c] = from[grey ? 0 : c];
    to[3] = channels == 2 ? from[1] : channels == 4 ? from[3] : 255;
  }
  return out;
}

std::shared_ptr<const TextureImage> read_texture_once(const std::filesystem::path& path, TextureFiles& files) {
  std::shared_ptr<const TextureImage>& image = files[path];
  if (!image) image = std::make_shared<const TextureImage>(read_texture(path));
  return image;
}

TextureImage read_texture(const std::filesystem::path& path) {
  const std::vector<unsigned char> bytes =
      read_regular_file(path, [&](std::uint64_t size) { require_memory(path.string(), size); });
  return decode_texture(bytes, path.string());
}

}  // namespace duo
