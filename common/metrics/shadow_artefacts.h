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
// Pixels closer than this to the reference's shadow boundary are the edge
// band: a shadow map quantised to texels may move an edge by a pixel or two
// there without a bias or filter being wrong, so flips there are edge error,
// not acne or leak.
inline constexpr float kEdgeBandPx = 3.0f;

inline const std::vector<std::pair<std::string, std::string>> kShadowDefinitions = {
    {"facing pixels", "pixels in the comparison mask whose reference normal faces the light, inside its cone"},
    {"interior_pixels", "facing pixels at least 3 px from the reference's shadow boundary (all of them when the "
                        "reference has none): the pixels acne_rate, leak_rate, lit_deficit and shadow_excess judge"},
    {"edge_pixels", "facing pixels within 3 px of the reference's shadow boundary"},
    {"acne_rate", "fraction of interior pixels the ray tracer lights (visibility ≥ 0.5) and the rasterizer shadows"},
    {"leak_rate", "fraction of interior pixels the ray tracer shadows and the rasterizer lights"},
    {"edge_error_rate", "fraction of edge pixels whose lit state (visibility ≥ 0.5) the two images disagree on"},
    {"lit_deficit", "mean of max(0, v_ref − v_test) over interior pixels the reference lights fully (v_ref = 1): "
                    "partial and full acne"},
    {"shadow_excess", "mean of max(0, v_test − v_ref) over interior pixels the reference shadows fully (v_ref = 0): "
                      "partial and full leaks"},
    {"visibility_rmse", "RMSE of visibility over facing pixels"},
    {"boundary_p50_px", "median distance, in pixels, from each shadow-edge pixel of one image to the nearest boundary "
                        "pixel of the other, over both images' edge pixels, nearest rank. Boundary: a facing pixel with "
                        "a 4-neighbour facing pixel on the other side of visibility 0.5. Shadow edge: the boundary of "
                        "the lit mask cleaned of features under 3 px (3×3 opening, then closing), so speckles and thin "
                        "rows of acne or leak have none"},
    {"boundary_p95_px", "95th percentile of those distances, nearest rank"},
    {"boundary_mean_px", "mean distance from each boundary pixel (uncleaned) of one image to the other's boundary"},
    {"boundary_hausdorff_px", "largest of those (symmetric Hausdorff distance of the uncleaned boundaries; one "
                              "speckle sets it)"},
    {"by_ndotl", "acne and leak rates of interior pixels binned by N·L in tenths"},
    {"by_boundary_distance", "rates of facing pixels the ray tracer lights and the rasterizer shadows (acne_rate) or "
                             "the reverse (leak_rate), edge band included, binned by distance to the reference's "
                             "shadow boundary, pixels"},
};

struct ArtefactBin {
  double lower = 0.0, upper = 0.0;  // [lower, upper): N·L, or pixels from the reference boundary
  std::size_t pixels = 0;
  double acne_rate = 0.0, leak_rate = 0.0;
};

struct ShadowArtefacts {
  std::string light;
  std::size_t facing_pixels = 0, interior_pixels = 0, edge_pixels = 0;
  double acne_rate = 0.0, leak_rate = 0.0, edge_error_rate = 0.0, visibility_rmse = 0.0;
  std::optional<double> lit_deficit, shadow_excess;  // absent without such interior pixels
  // Absent when only one image has a boundary.
  std::optional<double> boundary_p50_px, boundary_p95_px, boundary_mean_px, boundary_hausdorff_px;
  std::vector<ArtefactBin> by_ndotl, by_boundary_distance;
  std::vector<std::uint8_t> classes;  // per pixel: 0 agree or not analysed, 1 acne, 2 leak, 3 edge error
};

// One entry per light of `scene` whose visibility channel both images have.
std::vector<ShadowArtefacts> analyse_shadows(const Image& reference, const Image& test, const PixelMask& mask,
                                             const SceneDescription& scene);

}  // namespace duo
