#include "raster/camera_depth.h"

#include <cmath>

#include "common/util/error.h"
#include "raster/frustum_fit.h"
#include "raster/named_setting.h"

namespace duo::raster {
namespace {

// With reversed depth the only cost of a small near is clipping, so near may
// be as small as far/10⁵ (the remap below keeps ~3e-8/1e-5 relative accuracy
// in its depth row, well inside the fit's 1% margin).
constexpr float kMinNearOverFar = 1e-5f;

float plane(Settings& settings, const char* key) {
  const float value = settings.get<float>(key, 0.0f);
  if (!std::isfinite(value) || value < 0.0f)
    throw InputError(std::string("--set ") + key + "=" + std::to_string(value) +
                     ": must be a finite distance > 0 (world units), or 0 to fit it to the scene");
  return value;
}

}  // namespace

CameraDepth CameraDepth::read(Settings& settings) {
  CameraDepth d;
  d.format = named_setting(settings, "raster.depth_format", d.format, kDepthFormats);
  d.reversed_z = settings.get<bool>("raster.reversed_z", d.reversed_z);
  d.near = plane(settings, "raster.near");
  d.far = plane(settings, "raster.far");
  if ((d.near > 0.0f) != (d.far > 0.0f))
    throw InputError("--set raster.near and raster.far: set both (world units) or neither");
  if (d.near > 0.0f && !(d.near < d.far))
    throw InputError("--set raster.near=" + std::to_string(d.near) + " raster.far=" + std::to_string(d.far) +
                     ": near must be below far");
  return d;
}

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
