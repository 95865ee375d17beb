#include "common/report/png_codec.h"

#include <cmath>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "common/image/image_io.h"
#include "common/report/base64.h"
#include "common/util/error.h"

namespace duo {

std::vector<std::uint8_t> encode_png(const Rgb8Image& image) {
  std::vector<std::uint8_t> bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  // The name only picks the PNG writer; nothing is written to disk.
  auto out = OIIO::ImageOutput::create("report.png", &proxy);
  if (!out) throw RuntimeFailure("PNG encoder unavailable: " + OIIO::geterror());
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  if (!out->open("report.png", spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.rgb.data()) || !out->close())
    throw RuntimeFailure("cannot encode PNG: " + out->geterror());
  return bytes;
}

Rgb8Image decode_png(std::span<const std::uint8_t> bytes) {
  OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
  auto in = OIIO::ImageInput::open("report.png", nullptr, &proxy);
  if (!in) throw InputError("cannot decode PNG: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1) throw InputError("PNG has no pixels");
  std::vector<std::uint8_t> all(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data()))
    throw InputError("cannot decode PNG: " + in->geterror());
  Rgb8Image out{spec.width, spec.height, {}};
  out.rgb.resize(std::size_t(out.width) * std::size_t(out.height) * 3);
  for (std::size_t p = 0; p < std::size_t(out.width) * std::size_t(out.height); ++p)
    for (int c = 0; c < 3; ++c) {
      const int from = spec.nchannels >= 3 ? c : 0;  // grey (+ alpha) replicates the grey
      out.rgb[p * 3 + c] = all[p * std::size_t(spec.nchannels) + std::size_t(from)];
    }
  return out;
}

std::string png_data_uri(const Rgb8Image& image) {
  return "data:image/png;base64," + base64_encode(encode_png(image));
}

}  // namespace duo
