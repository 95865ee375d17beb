#pragma once
// Shadow-map artefacts measured against the ray-traced visibility, per light,
// from the visibility.<light> channels of a reference (ray tracer) and a test
// (rasterizer). Pixels analysed ("facing pixels"): inside the comparison mask
// (by default: both images see the same object), where the reference's normal
// faces the light and the point lies in its cone (shading::light_reaches).
#include <optional>
#include <string>
#include <vector>

#include "common/image/image.h"
#include "common/metrics/pixel_mask.h"
#include "common/render/scene_description.h"

namespace duo {

// The definitions, written once: compare.json documents itself with them and the
// HTML report prints them.
inline const std::vector<std::pair<std::string, std::string>> kShadowDefinitions = {
    {"facing pixels", "pixels in the comparison mask whose reference normal faces the light, inside its cone"},
    {"acne_rate", "fraction of facing pixels the ray tracer lights (visibility ≥ 0.5) and the rasterizer shadows"},
    {"leak_rate", "fraction of facing pixels the ray tracer shadows and the rasterizer lights"},
    {"visibility_rmse", "RMSE of visibility over facing pixels"},
    {"boundary_mean_px", "mean distance, in pixels, from each shadow-boundary pixel of one image to the nearest of "
                         "the other, over both images' boundary pixels (boundary: a facing pixel with a 4-neighbour "
                         "facing pixel on the other side of visibility 0.5)"},
    {"boundary_hausdorff_px", "largest such distance (symmetric Hausdorff distance of the two boundaries)"},
    {"by_ndotl", "acne and leak rates of facing pixels binned by N·L in tenths"},
    {"by_boundary_distance", "acne and leak rates binned by distance to the reference's shadow boundary, pixels"},
};

struct ArtefactBin {
  double lower = 0.0, upper = 0.0;  // [lower, upper): N·L, or pixels from the reference boundary
  std::size_t pixels = 0;
  double acne_rate = 0.0, leak_rate = 0.0;
};

struct ShadowArtefacts {
  std::string light;
  std::size_t facing_pixels = 0;
  double acne_rate = 0.0, leak_rate = 0.0, visibility_rmse = 0.0;
  std::optional<double> boundary_mean_px, boundary_hausdorff_px;  // absent when only one image has a boundary
  std::vector<ArtefactBin> by_ndotl, by_boundary_distance;
  std::vector<std::uint8_t> classes;  // per pixel: 0 agree or not analysed, 1 acne, 2 leak
};

// One entry per light of `scene` whose visibility channel both images have.
std::vector<ShadowArtefacts> analyse_shadows(const Image& reference, const Image& test, const PixelMask& mask,
                                             const SceneDescription& scene);

}  // namespace duo
