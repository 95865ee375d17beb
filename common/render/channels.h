#pragma once
// The channel layout every backend writes, so their images compare name by name.
#include <string>
#include <vector>

#include "common/scene/scene.h"

namespace duo::channels {

// Beauty: linear-light radiance, W/(m²·sr).
inline const std::vector<std::string> beauty = {"R", "G", "B"};
// Coverage: the fraction of the pixel's samples that see geometry (1 inside a
// shape, between at silhouettes, 0 on background), the beauty's alpha.
inline const std::string alpha = "A";
// Distance from the camera to the visible point along the primary ray, world units; 0 on background.
inline const std::string depth = "depth";
// World-space unit shading normal, flipped to face the camera; 0 on background.
inline const std::vector<std::string> normal = {"normal.X", "normal.Y", "normal.Z"};
// Diffuse albedo (mirror: reflectance; emitter: 0); 0 on background.
inline const std::vector<std::string> albedo = {"albedo.R", "albedo.G", "albedo.B"};
// TriangleMesh::object_id of the visible shape; 0 on background.
inline const std::string objectid = "objectid";
// Fraction of this light's arrival at the visible point that is unblocked, in
// [0, 1] (1 lit, 0 shadowed for hard lights); 0 where the light cannot arrive
// (shading::light_reaches: facing away, outside a spot's cone) and on background.
inline std::string visibility(const std::string& light_name) { return "visibility." + light_name; }

// R, G, B, A, depth, normal.XYZ, albedo.RGB, objectid, then visibility.<light> in scene order.
std::vector<std::string> standard(const Scene& scene);

// Where each channel of standard(scene) sits within a pixel, for render loops
// that write pixels directly.
struct StandardLayout {
  int beauty[3], alpha, depth, normal[3], albedo[3], objectid;
  std::vector<int> visibility;  // per light, scene order
};
StandardLayout standard_layout(const Scene& scene);

}  // namespace duo::channels
