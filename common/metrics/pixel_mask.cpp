#include "common/metrics/pixel_mask.h"

#include <algorithm>

#include "common/render/channels.h"
#include "common/image/image_io.h"
#include "common/util/error.h"

namespace duo {

PixelMask same_object_mask(const Image& reference, const Image& test) {
  const int cr = reference.channel(channels::objectid), ct = test.channel(channels::objectid);
  PixelMask mask(std::size_t(reference.width()) * reference.height(), 0);
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      const float a = reference.at(x, y, cr), b = test.at(x, y, ct);
      mask[std::size_t(y) * reference.width() + x] = a == b && a != 0.0f;
    }
  return mask;
}

std::size_t mask_count(const PixelMask& mask) { return std::size_t(std::count(mask.begin(), mask.end(), 1)); }

MaskSpec MaskSpec::parse(const std::string& text) {
  MaskSpec s;
  if (text == "auto") return s;
  if (text == "all") return s.kind = Kind::All, s;
  if (text == "same-object") return s.kind = Kind::SameObject, s;
  if (text.rfind("object=", 0) == 0) {
    const std::string id = text.substr(7);
    if (id.empty() || !std::all_of(id.begin(), id.end(), ::isdigit) || id.size() > 9 || std::stoul(id) == 0)
      throw InputError("--mask " + text + ": expected object=<positive object id>");
    s.kind = Kind::Object;
    s.object_id = std::uint32_t(std::stoul(id));
    return s;
  }
  if (text.rfind("material=", 0) == 0) {
    s.kind = Kind::Material;
    s.material = text.substr(9);
    if (s.material.empty()) throw InputError("--mask " + text + ": expected material=<name>");
    return s;
  }
  s.kind = Kind::File;
  s.file = text;
  return s;
}

std::string MaskSpec::to_string() const {
  switch (kind) {
    case Kind::Auto: return "auto";
    case Kind::All: return "all";
    case Kind::SameObject: return "same-object";
    case Kind::Object: return "object=" + std::to_string(object_id);
    case Kind::Material: return "material=" + material;
    case Kind::File: return file.string();
  }
  return "";
}

PixelMask objects_mask(const Image& reference, const Image& test, const std::vector<std::uint32_t>& ids) {
  PixelMask mask = same_object_mask(reference, test);
  const int c = reference.channel(channels::objectid);
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      auto& flag = mask[std::size_t(y) * reference.width() + x];
      flag = flag && std::count(ids.begin(), ids.end(), std::uint32_t(reference.at(x, y, c)));
    }
  return mask;
}

PixelMask build_mask(const MaskSpec& spec, const Image& reference, const Image& test) {
  const std::size_t n = std::size_t(reference.width()) * reference.height();
  const bool ids = reference.has_channel(channels::objectid) && test.has_channel(channels::objectid);
  switch (spec.kind) {
    case MaskSpec::Kind::Auto:
      return ids ? same_object_mask(reference, test) : PixelMask(n, 1);
    case MaskSpec::Kind::All:
      return PixelMask(n, 1);
    case MaskSpec::Kind::SameObject:
    case MaskSpec::Kind::Object:
    case MaskSpec::Kind::Material: {
      if (!ids) throw InputError("--mask " + spec.to_string() + ": both images need an objectid channel");
      if (spec.kind == MaskSpec::Kind::SameObject) return same_object_mask(reference, test);
      if (spec.kind == MaskSpec::Kind::Object) return objects_mask(reference, test, {spec.object_id});
      const std::optional<SceneDescription> scene = read_scene_description(reference);
      if (!scene) throw InputError("--mask " + spec.to_string() + ": the reference image has no scene description");
      std::vector<std::uint32_t> of_material;
      for (const auto& [id, object] : scene->objects)
        if (object.material == spec.material) of_material.push_back(id);
      if (of_material.empty()) throw InputError("--mask " + spec.to_string() + ": no object has that material");
      return objects_mask(reference, test, of_material);
    }
    case MaskSpec::Kind::File: {
      const Image m = read_image(spec.file);
      if (m.width() != reference.width() || m.height() != reference.height())
        throw InputError(spec.file.string() + ": mask image size differs from the images'");
      PixelMask mask(n, 0);
      for (int y = 0; y < m.height(); ++y)
        for (int x = 0; x < m.width(); ++x) mask[std::size_t(y) * m.width() + x] = m.at(x, y, 0) > 0.5f;
      return mask;
    }
  }
  return PixelMask(n, 1);
}

}  // namespace duo
