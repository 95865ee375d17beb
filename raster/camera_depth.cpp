#include "raster/camera_depth.h"

#include <cmath>
#include <vector>

#include "common/util/error.h"
#include "raster/frustum_fit.h"
#include "raster/named_setting.h"

namespace duo::raster {
namespace {

// With reversed depth the only cost of a small near is clipping, so near may
// be as small as far/10⁵ (the remap below keeps ~3e-8/1e-5 relative accuracy
// in its depth row, well inside the fit's 1% margin).
constexpr float kMinNearOverFar = 1e-5f;

using Type = SettingSpec::Type;
const SettingSpec kFormat{.key = "raster.depth_format", .type = Type::Name, .fallback = "float32",
                          .names = setting_names(kDepthFormats), .doc = "the camera's depth buffer"};
const SettingSpec kReversedZ{.key = "raster.reversed_z", .type = Type::Flag, .fallback = true,
                             .doc = "near → 1, far → 0 (with float32 the precise pairing for perspective)"};
const SettingSpec kNear{.key = "raster.near", .type = Type::Real, .fallback = 0.0, .lo = 0, .hi = 1e30,
                        .hi_open = true, .unit = "world units", .doc = "the near plane; 0: fitted to the scene"};
const SettingSpec kFar{.key = "raster.far", .type = Type::Real, .fallback = 0.0, .lo = 0, .hi = 1e30, .hi_open = true,
                       .unit = "world units", .doc = "the far plane; 0: fitted to the scene"};

}  // namespace

CameraDepth CameraDepth::read(Settings& settings) {
  CameraDepth d;
  d.format = named_setting(settings, kFormat, d.format, kDepthFormats);
  d.reversed_z = read_setting(settings, kReversedZ).get<bool>();
  d.near = read_setting(settings, kNear).get<float>();
  d.far = read_setting(settings, kFar).get<float>();
  if ((d.near > 0.0f) != (d.far > 0.0f))
    throw InputError("--set raster.near and raster.far: set both (world units) or neither");
  if (d.near > 0.0f && !(d.near < d.far))
    throw InputError("--set raster.near=" + std::to_string(d.near) + " raster.far=" + std::to_string(d.far) +
                     ": near must be below far");
  return d;
}

std::vector<SettingSpec> CameraDepth::settings() { return {kFormat, kReversedZ, kNear, kFar}; }

std::string CameraDepth::to_string() const {
  std::string s = setting_name(format, kDepthFormats) + (reversed_z ? " reversed" : " standard");
  if (near > 0.0f) return s + ", near " + std::to_string(near) + " far " + std::to_string(far);
  return s + ", fitted";
}

glm::mat4 CameraDepth::view_projection(const Camera& camera, const Bounds3& bounds) const {
  DepthRange depth{near, far};
  if (near <= 0.0f) {
    const CameraFrame frame = camera_frame(camera);
    const float tan_half = std::tan(glm::radians(camera.vfov_deg) * 0.5f);
    // The frustum's corner rays: tan θ = tan(vfov/2)·√(1 + aspect²).
    const float tan_corner = tan_half * std::sqrt(1.0f + camera.aspect() * camera.aspect());
    const float cos_corner = 1.0f / std::sqrt(1.0f + tan_corner * tan_corner);
    depth = fit_perspective_depth(camera.position, frame.forward, cos_corner, bounds, kMinNearOverFar);
  }
  // GL's clip z ∈ [−w, w] (near → −w) to [0, w]: z' = (z + w)/2, or reversed
  // z' = (w − z)/2 (near → w). x, y and w, and so every pixel's ray, stay
  // those of projection_matrix.
  glm::mat4 remap(1.0f);
  remap[2][2] = reversed_z ? -0.5f : 0.5f;
  remap[3][2] = 0.5f;
  return remap * projection_matrix(camera, depth.near, depth.far) * view_matrix(camera);
}

}  // namespace duo::raster
