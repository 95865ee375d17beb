#pragma once
// The rasterizer's test scene, and an exact CPU ray cast to compare its shadow
// maps against. Scenes are built with tests/support/scene_builders.h.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <nlohmann/json.hpp>

#include "common/image/image.h"
#include "common/render/render_result.h"
#include "common/scene/scene.h"

namespace duo::test {

// --set KEY=VALUE pairs, e.g. {{"shadow.filter", "pcf"}, {"shadow.pcf_size", 5}}.
using SettingList = std::vector<std::pair<std::string, nlohmann::json>>;
// raster::render with those settings, the image carrying its scene
// description (as `duorender render` writes it).
RenderResult render_raster(const Scene& scene, const SettingList& settings = {});

// raster::ShadowOptions::read's InputError message for those settings, "" when they read.
std::string shadow_options_error(const SettingList& settings);

// A 10 × 10 ground quad at y = 0 (normal +y, object id 1) and a unit box whose
// bottom is at y = 1 (object id 2) over the origin, seen from straight above
// by a 60° camera at height 12; lit by `light`, constant environment 0.1.
Scene box_over_plane(const Light& light, int size = 192);

// visibility.sun over box_over_plane's ground (object id 1): how many ground
// pixels, how many below 0.1 (umbra) and above 0.95 (lit), and how many
// pixels anywhere fall outside [0, 1].
struct GroundShadow {
  int ground = 0, umbra = 0, lit = 0, outside = 0;
};
GroundShadow ground_shadow(const Image& image);

// The world point a pixel shows, from the depth channel along the pixel's
// primary ray; nothing on background.
std::optional<glm::vec3> pixel_position(const Scene& scene, const Image& image, int x, int y);

// Whether anything of the scene lies between p (offset along n) and the light:
// a Möller–Trumbore test against every triangle. 1 visible, 0 occluded.
float ray_cast_visibility(const Scene& scene, const Light& light, glm::vec3 p, glm::vec3 n);

// Compares the image's visibility.<light> with the ray cast on every pixel that
// faces the light (n·wi > 0.05) and, for spots, lies inside the outer cone.
// Not judged: pixels within `band` pixels of another object (silhouettes), and
// pixels where the first surface the light sees changes within 1.5 shadow-map
// texels of their light ray (a map of `resolution`² fitted as the renderer
// fits it): shadow edges and creases, where a hard map may decide either way.
// DUO_TEST_VERBOSE=1 prints each mismatch.
struct VisibilityComparison {
  int compared = 0;
  int occluded = 0;         // compared pixels the ray cast finds in shadow
  int wrongly_shadowed = 0; // lit by the ray cast, shadowed by the map (acne)
  int wrongly_lit = 0;      // shadowed by the ray cast, lit by the map (leaks)
  std::string to_string() const;
};
VisibilityComparison compare_visibility(const Scene& scene, const Image& image, std::size_t light, int band = 1,
                                        int resolution = 2048);

}  // namespace duo::test
