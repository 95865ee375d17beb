#include "common/image/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <system_error>

#include <OpenImageIO/imageio.h>

#include "common/image/rgb8_image.h"
#include "common/util/atomic_file.h"
#include "common/util/error.h"
#include "common/util/interrupt_cleanup.h"
#include "common/util/resource_limits.h"

namespace duo {
namespace fs = std::filesystem;

float tonemap_srgb(float linear) {
  const float c = std::clamp(std::isfinite(linear) ? linear : 0.0f, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float srgb_to_linear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

namespace {

// Files come from others: read them with the strict readers. OpenEXR's core
// reader refuses a truncated header that makes the default one allocate ~2 GB
// (found by tests/fuzz/fuzz_image.cpp), and a file its own format's reader
// rejects is not handed to every other reader OpenImageIO has (DICOM, RAW,
// video, …), which would widen what an untrusted file can reach.
void use_strict_readers() {
  static const bool done = [] {
    OIIO::attribute("openexr:core", 1);
    OIIO::attribute("try_all_readers", 0);
    return true;
  }();
  (void)done;
}

}  // namespace

Image read_image(const fs::path& path) {
  use_strict_readers();
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path.string() + ": no such file");
  if (fs::is_directory(path, ec)) throw InputError(path.string() + ": a directory, not an image file");
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string() + ": not a regular file");
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(path.string() + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.depth != 1)
    throw InputError(path.string() + ": unsupported image dimensions");
  // A header may declare any size: the pixels are allocated only within the memory cap.
  require_memory(path.string() + ": a " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " image of " +
                     std::to_string(spec.nchannels) + " channels",
                 std::uint64_t(spec.width) * std::uint64_t(spec.height) * std::uint64_t(spec.nchannels) * 8);
  Image image(spec.width, spec.height, spec.channelnames);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.data().data()))
    throw InputError(path.string() + ": cannot read image: " + in->geterror());
  if (OIIO::Strutil::iequals(spec.get_string_attribute("oiio:ColorSpace"), "sRGB"))
    for (const char* name : {"R", "G", "B"})
      if (const int c = image.find_channel(name); c >= 0)
        for (int y = 0; y < image.height(); ++y)
          for (int x = 0; x < image.width(); ++x) image.at(x, y, c) = srgb_to_linear(image.at(x, y, c));
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    const std::string name = p.name().string();
    if (name.rfind("duorender:", 0) == 0) image.metadata[name.substr(10)] = p.get_string();
  }
  return image;
}

namespace {

// Writes with `out` under a temporary name beside `path`, then renames it into place.
void write_atomically(const fs::path& path, const OIIO::ImageSpec& spec, const void* pixels,
                      const OIIO::TypeDesc& type) {
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) throw RuntimeFailure(path.string() + ": cannot write this format: " + OIIO::geterror());
  const fs::path tmp = temporary_path_for(path);
  const PendingOutput pending(tmp);
  if (!out->open(tmp.string(), spec) || !out->write_image(type, pixels) || !out->close()) {
    std::string why = out->geterror();
    std::error_code ec;
    fs::remove(tmp, ec);
    throw RuntimeFailure(path.string() + ": cannot write image: " + why);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw RuntimeFailure(path.string() + ": cannot rename the written image into place: " + ec.message());
  }
}

}  // namespace

std::size_t count_nonfinite(const Image& image) {
  std::size_t n = 0;
  for (float v : image.data()) n += !std::isfinite(v);
  return n;
}

void write_image(const Image& input, const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  // NaN and ±inf never reach a file: they are written as 0, counted in the
  // file ("duorender:nonfinite_values") and reported on stderr.
  const std::size_t nonfinite = count_nonfinite(input);
  Image cleaned;
  if (nonfinite) {
    cleaned = input;
    for (float& v : cleaned.data())
      if (!std::isfinite(v)) v = 0.0f;
    cleaned.metadata["nonfinite_values"] = std::to_string(nonfinite);
    std::fprintf(stderr, "duorender: warning: %s: %zu non-finite values (NaN or inf) written as 0\n",
                 path.string().c_str(), nonfinite);
  }
  const Image& image = nonfinite ? cleaned : input;
  if (ext == ".exr") {
    OIIO::ImageSpec spec(image.width(), image.height(), image.channel_count(), OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.channels();
    spec.attribute("compression", kExrCompression);
    for (const auto& [key, value] : image.metadata) spec.attribute("duorender:" + key, value);
    write_atomically(path, spec, image.data().data(), OIIO::TypeDesc::FLOAT);
  } else if (ext == ".png") {
    const Rgb8Image rgb = tonemapped_beauty(image);
    OIIO::ImageSpec spec(image.width(), image.height(), 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    write_atomically(path, spec, rgb.rgb.data(), OIIO::TypeDesc::UINT8);
  } else {
    throw InputError(path.string() + ": unsupported output format '" + ext + "' (.exr, .png)");
  }
}

}  // namespace duo
