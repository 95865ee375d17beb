#include "common/image/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <system_error>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "common/image/rgb8_image.h"
#include "common/util/atomic_file.h"
#include "common/util/error.h"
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

// EXR layers as Blender's compositor, Nuke and tev group them: the text before
// a channel's last dot is its layer, the text after it the channel, which they
// show only for the usual component names. A single-channel AOV therefore gets
// a component of its own in the file (OpenEXR's "Interpreting Deep Pixels"/
// naming conventions): depth → depth.Z (Nuke's depth layer), objectid →
// objectid.V, visibility.key → visibility.key.V, ao → ao.V. A file written so
// carries kLayerAttribute; reading it maps the names back, and a file without
// it (written before) is read by its names as they are.
constexpr const char* kLayerAttribute = "duorender:exr_layers";

bool is_component(const std::string& name) {
  static const char* const kComponents[] = {"R", "G", "B", "A", "X", "Y", "Z"};
  const std::string last = name.substr(name.rfind('.') + 1);
  return std::find(std::begin(kComponents), std::end(kComponents), last) != std::end(kComponents);
}

std::string exr_channel_name(const std::string& name) {
  if (name == "depth") return "depth.Z";
  return is_component(name) ? name : name + ".V";
}

std::string channel_name_from_exr(const std::string& name) {
  if (name == "depth.Z") return "depth";
  return name.size() > 2 && name.compare(name.size() - 2, 2, ".V") == 0 ? name.substr(0, name.size() - 2) : name;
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
  // Nor a side past kMaxImageSide, whatever the pixels' size: the readers'
  // own buffers grow with it (a 5.8M × 3 EXR of 208 MB took 2.1 GB to read,
  // found by fuzz_image).
  if (spec.width > kMaxImageSide || spec.height > kMaxImageSide)
    throw InputError(path.string() + ": " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                     " pixels, above the largest image side " + std::to_string(kMaxImageSide));
  std::vector<std::string> names = spec.channelnames;
  if (spec.get_int_attribute(kLayerAttribute) == 1)
    for (std::string& name : names) name = channel_name_from_exr(name);
  Image image(spec.width, spec.height, names);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.data().data()))
    throw InputError(path.string() + ": cannot read image: " + in->geterror());
  if (OIIO::Strutil::iequals(spec.get_string_attribute("oiio:ColorSpace"), "sRGB"))
    for (const char* name : {"R", "G", "B"})
      if (const int c = image.find_channel(name); c >= 0)
        for (int y = 0; y < image.height(); ++y)
          for (int x = 0; x < image.width(); ++x) image.at(x, y, c) = srgb_to_linear(image.at(x, y, c));
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    const std::string name = p.name().string();
    if (name.rfind("duorender:", 0) == 0 && name != kLayerAttribute) image.metadata[name.substr(10)] = p.get_string();
  }
  return image;
}

namespace {

// OpenImageIO's encoders write through this into a CheckedFile
// (atomic_file.h), which keeps the first failed write: OpenImageIO's PNG
// writer reported success after failed writes, which renamed a 0-byte file
// over a good one on a full disk.
class CheckedProxy final : public OIIO::Filesystem::IOProxy {
 public:
  CheckedProxy(const fs::path& path, CheckedFile& file) : IOProxy(path.string(), Write), file_(file) {}
  const char* proxytype() const override { return "duo::CheckedFile"; }
  size_t write(const void* buf, size_t size) override {
    const size_t n = pwrite(buf, size, m_pos);
    m_pos += int64_t(n);
    return n;
  }
  size_t pwrite(const void* buf, size_t size, int64_t offset) override {
    return file_.pwrite(buf, size, std::uint64_t(offset)) ? size : 0;
  }
  size_t size() const override { return size_t(file_.size()); }

 private:
  CheckedFile& file_;
};

void write_atomically(const fs::path& path, const OIIO::ImageSpec& spec, const void* pixels,
                      const OIIO::TypeDesc& type) {
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out || !out->supports("ioproxy"))
    throw RuntimeFailure(path.string() + ": cannot write this format: " + OIIO::geterror());
  write_file_atomically(path, [&](CheckedFile& file) {
    CheckedProxy proxy(path, file);
    const bool encoded = out->set_ioproxy(&proxy) && out->open(path.string(), spec) &&
                         out->write_image(type, pixels) && out->close();
    if (!encoded && !file.failed())  // a failed write is reported with its reason by write_file_atomically
      throw RuntimeFailure(path.string() + ": cannot encode the image: " + out->geterror());
  });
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
    spec.channelnames.clear();
    for (const std::string& name : image.channels()) spec.channelnames.push_back(exr_channel_name(name));
    if (const int a = image.find_channel("A"); a >= 0) spec.alpha_channel = a;
    spec.attribute(kLayerAttribute, 1);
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
