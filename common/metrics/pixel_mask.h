#pragma once
// Which pixels a metric looks at.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/image/image.h"
#include "common/render/scene_description.h"

namespace duo {

// One flag per pixel, row-major like Image; empty means "every pixel".
using PixelMask = std::vector<std::uint8_t>;

// Pixels where both images see the same object (objectid equal and non-zero):
// there a difference is the technique's error, not a disagreement about what is
// visible. Both images must have the objectid channel and the same size.
PixelMask same_object_mask(const Image& reference, const Image& test);

std::size_t mask_count(const PixelMask& mask);

// A --mask choice: "auto" (same-object when both images have objectid, else
// all), "all", "same-object", "object=<id>" (that object id in both images),
// "material=<name>" (objects of that material, from the reference's scene
// description), or the path of a mask image (first channel > 0.5 selects).
struct MaskSpec {
  enum class Kind { Auto, All, SameObject, Object, Material, File };
  Kind kind = Kind::Auto;
  std::uint32_t object_id = 0;
  std::string material;
  std::filesystem::path file;

  static MaskSpec parse(const std::string& text);  // InputError for a malformed choice
  std::string to_string() const;
};

// Pixels whose object id, in both images, is one of `ids`.
PixelMask objects_mask(const Image& reference, const Image& test, const std::vector<std::uint32_t>& ids);

// The mask a spec selects for this pair (never empty: every pixel is flagged or not).
PixelMask build_mask(const MaskSpec& spec, const Image& reference, const Image& test);

}  // namespace duo
