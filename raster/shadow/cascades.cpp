#include "raster/shadow/cascades.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/shaders/raster_shared.h"

namespace duo::raster {
namespace {

constexpr float kCascadeMinNearOverFar = 1e-3f;
// Snapped sphere radii are rounded up to 2^(k/8): at most 9 % more window,
// and a camera move that changes the depth range by less than that keeps the
// texel size, which whole-texel snapping needs.
constexpr float kRadiusStepsPerOctave = 8.0f;

// An up vector that is not parallel to `forward` (as light_view.cpp's).
glm::vec3 up_for(glm::vec3 forward) {
  return std::abs(forward.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
}

// The camera's frustum: a corner ray at depth d is d·(forward ± tan_x·right ± tan_y·up).
struct Frustum {
  glm::vec3 position;
  CameraFrame frame;
  float tan_x, tan_y;
};

Frustum frustum(const Camera& camera) {
  const float tan_y = std::tan(glm::radians(camera.vfov_deg) * 0.5f);
  return {camera.position, camera_frame(camera), tan_y * camera.aspect(), tan_y};
}

std::array<glm::vec3, 8> slice_corners(const Frustum& f, float near, float far) {
  std::array<glm::vec3, 8> c;
  for (int i = 0; i < 8; ++i) {
    const float d = (i & 4) ? far : near;
    const float sx = (i & 1) ? 1.0f : -1.0f, sy = (i & 2) ? 1.0f : -1.0f;
    c[std::size_t(i)] = f.position + d * (f.frame.forward + sx * f.tan_x * f.frame.right + sy * f.tan_y * f.frame.up);
  }
  return c;
}

// A cascade's window in the light's view space: x, y and depth (−z), world units.
struct Window {
  glm::vec2 lo, hi;
  float depth_lo, depth_hi;
};

// The minimal sphere around the slice's corners. They lie on two circles
// about the view axis (radii n·k and f·k, k = |corner ray| off the axis), so
// its centre is on the axis, where the distances to both circles are equal:
// c = (n + f)(1 + k²)/2, or at the far cap when that lies beyond f. Its
// radius depends on n, f and the field of view only, not on the camera's
// orientation: the window keeps its size as the camera turns.
Window sphere_window(const Frustum& f, float near, float far, const glm::mat4& view, bool snap) {
  const float k2 = f.tan_x * f.tan_x + f.tan_y * f.tan_y;
  const float c = std::min(0.5f * (near + far) * (1.0f + k2), far);
  float radius = std::max(std::sqrt((c - near) * (c - near) + near * near * k2),
                          std::sqrt((far - c) * (far - c) + far * far * k2));
  radius *= 1.0f + 1e-5f;  // float rounding of the corners must not put them outside
  if (snap) radius = std::exp2(std::ceil(std::log2(radius) * kRadiusStepsPerOctave) / kRadiusStepsPerOctave);
  const glm::vec3 centre = glm::vec3(view * glm::vec4(f.position + c * f.frame.forward, 1.0f));
  return {glm::vec2(centre) - radius, glm::vec2(centre) + radius, -centre.z - radius, -centre.z + radius};
}

// The slice's corners' tight rectangle in light space.
Window box_window(const Frustum& f, float near, float far, const glm::mat4& view) {
  Window w{glm::vec2(std::numeric_limits<float>::infinity()), glm::vec2(-std::numeric_limits<float>::infinity()),
           std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
  for (glm::vec3 corner : slice_corners(f, near, far)) {
    const glm::vec3 v = glm::vec3(view * glm::vec4(corner, 1.0f));
    w.lo = glm::min(w.lo, glm::vec2(v));
    w.hi = glm::max(w.hi, glm::vec2(v));
    w.depth_lo = std::min(w.depth_lo, -v.z);
    w.depth_hi = std::max(w.depth_hi, -v.z);
  }
  return w;
}

// Whole texels of a grid fixed in light space: the texel is the window's
// width over resolution − 1, so `resolution` texels from the snapped origin
// (at most one texel before the old one) still reach past the old far edge.
void snap_to_texels(Window& w, int resolution) {
  const glm::vec2 texel = (w.hi - w.lo) / float(resolution - 1);
  w.lo = glm::floor(w.lo / texel) * texel;
  w.hi = w.lo + float(resolution) * texel;
}

Cascade fit_cascade(const Frustum& f, float near, float far, const glm::mat4& view, float scene_radius,
                    float bounds_depth_lo, float bounds_depth_hi, const CascadeOptions& options, int resolution,
                    bool reversed_z) {
  Window w = options.fit == CascadeFit::Sphere ? sphere_window(f, near, far, view, options.snap)
                                               : box_window(f, near, far, view);
  if (options.snap) snap_to_texels(w, resolution);
  // Casters anywhere between the light and the slice cast into it, so the
  // range starts at the scene's nearest point; receivers lie in the slice, so
  // it ends at the slice's far side or the scene's, whichever comes first.
  // A margin of 1 % of the scene radius keeps both off the clip planes (as
  // light_view.cpp's).
  const float margin = 0.01f * scene_radius;
  const float depth_near = std::min(bounds_depth_lo, w.depth_lo) - margin;
  const float depth_far = std::max(std::min(bounds_depth_hi, w.depth_hi), depth_near + margin) + margin;
  Cascade cascade;
  cascade.near = near;
  cascade.far = far;
  cascade.view.kind = shared::DUO_SHADOW_2D;
  glm::mat4 projection = glm::ortho(w.lo.x, w.hi.x, w.lo.y, w.hi.y, depth_near, depth_far);
  if (reversed_z) {  // clip z = (f + z_view)/(f − n), as light_view.cpp's orthographic maps
    const double n = depth_near, f_ = depth_far;
    projection[2][2] = float(1.0 / (f_ - n));
    projection[3][2] = float(f_ / (f_ - n));
  }
  cascade.view.view_projection = projection * view;
  cascade.view.depth = {depth_near, depth_far};
  cascade.extent = w.hi - w.lo;
  const glm::vec2 texel = cascade.extent / float(resolution);
  cascade.texel_world = std::max(texel.x, texel.y);
  return cascade;
}

float finite_setting(Settings& settings, const char* key, float fallback, float lo, float hi, const char* meaning) {
  const float value = settings.get<float>(key, fallback);
  if (!(std::isfinite(value) && value >= lo && value <= hi)) {
    std::ostringstream message;
    message << "--set " << key << "=" << value << ": must be in [" << lo << ", " << hi << "] (" << meaning << ")";
    throw InputError(message.str());
  }
  return value;
}

}  // namespace

std::vector<float> cascade_splits(float near, float far, int count, float lambda) {
  std::vector<float> splits(std::size_t(count) + 1);
  for (int i = 0; i <= count; ++i) {
    const float t = float(i) / float(count);
    const float logarithmic = near * std::pow(far / near, t);
    const float uniform = near + (far - near) * t;
    splits[std::size_t(i)] = lambda * logarithmic + (1.0f - lambda) * uniform;
  }
  // Exact ends: the first cascade starts at near and the last ends at far.
  splits.front() = near;
  splits.back() = far;
  return splits;
}

DepthRange cascade_depth_range(const Camera& camera, const Bounds3& bounds) {
  const Frustum f = frustum(camera);
  const float tan_corner = std::sqrt(f.tan_x * f.tan_x + f.tan_y * f.tan_y);
  const float cos_corner = 1.0f / std::sqrt(1.0f + tan_corner * tan_corner);
  return fit_perspective_depth(camera.position, f.frame.forward, cos_corner, bounds, kCascadeMinNearOverFar);
}

float view_depth(const Camera& camera, glm::vec3 p) {
  return glm::dot(p - camera.position, camera_frame(camera).forward);
}

Cascades fit_cascades(const Camera& camera, glm::vec3 direction, const Bounds3& bounds, const CascadeOptions& options,
                      int resolution, bool reversed_z) {
  Cascades result;
  const DepthRange range = cascade_depth_range(camera, bounds);
  result.splits = cascade_splits(range.near, range.far, options.count, options.lambda);
  result.cascades.resize(std::size_t(options.count));
  if (bounds.empty()) return result;  // kind DUO_SHADOW_NONE: nothing casts

  // One light view for every cascade and every frame, fixed to the scene (as
  // light_view.cpp's directional view): the snapping grid must not move with
  // the camera.
  const glm::vec3 forward = glm::normalize(direction);
  const glm::vec3 centre = bounds.center();
  const float scene_radius = std::max(0.5f * glm::length(bounds.extent()), 1e-6f);
  const glm::mat4 view = glm::lookAt(centre - forward * (2.0f * scene_radius), centre, up_for(forward));
  float depth_lo = std::numeric_limits<float>::infinity(), depth_hi = -depth_lo;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c = {(i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                         (i & 4) ? bounds.max.z : bounds.min.z};
    const float depth = -(view * glm::vec4(c, 1.0f)).z;
    depth_lo = std::min(depth_lo, depth);
    depth_hi = std::max(depth_hi, depth);
  }
  const Frustum f = frustum(camera);
  for (int i = 0; i < options.count; ++i)
    result.cascades[std::size_t(i)] = fit_cascade(f, result.splits[std::size_t(i)], result.splits[std::size_t(i) + 1],
                                                  view, scene_radius, depth_lo, depth_hi, options, resolution,
                                                  reversed_z);
  return result;
}

glm::vec4 Cascades::far_splits() const {
  glm::vec4 far(splits.back());
  for (std::size_t i = 1; i < splits.size() && i <= 4; ++i) far[int(i) - 1] = splits[i];
  return far;
}

int Cascades::index(float depth) const {
  return cascade_glsl::cascade_index(far_splits(), int(cascades.size()), depth);
}

float Cascades::blend_weight(float depth, float band) const {
  return cascade_glsl::cascade_blend_weight(far_splits(), splits.front(), int(cascades.size()), band, depth);
}

CascadeOptions CascadeOptions::read(Settings& settings) { return read(settings, CascadeOptions()); }

CascadeOptions CascadeOptions::read(Settings& settings, const CascadeOptions& defaults) {
  CascadeOptions options = defaults;  // member initialisers, or a preset's values
  // Read as a number so 2.5 is rejected rather than truncated.
  const double count = settings.get<double>("shadow.cascades", double(options.count));
  if (!(count >= 1.0 && count <= double(cascade_glsl::DUO_MAX_CASCADES)) || count != std::floor(count)) {
    std::ostringstream message;
    message << "--set shadow.cascades=" << count << ": must be a whole number from 1 to "
            << cascade_glsl::DUO_MAX_CASCADES;
    throw InputError(message.str());
  }
  options.count = int(count);
  options.lambda =
      finite_setting(settings, "shadow.cascade_lambda", options.lambda, 0.0f, 1.0f, "0 uniform, 1 logarithmic splits");
  const std::string fit = settings.get<std::string>("shadow.cascade_fit", options.fit == CascadeFit::Sphere ? "sphere" : "box");
  if (fit == "sphere")
    options.fit = CascadeFit::Sphere;
  else if (fit == "box")
    options.fit = CascadeFit::Box;
  else
    throw InputError("--set shadow.cascade_fit=" + fit + ": must be sphere or box");
  options.snap = settings.get<bool>("shadow.cascade_snap", options.snap);
  options.blend = finite_setting(settings, "shadow.cascade_blend", options.blend, 0.0f, 0.5f,
                                 "fraction of each cascade's depth extent");
  return options;
}

std::string CascadeOptions::to_string() const {
  std::ostringstream s;
  s << count << (count == 1 ? " cascade" : " cascades") << ", lambda " << lambda << ", "
    << (fit == CascadeFit::Sphere ? "sphere" : "box") << " fit, " << (snap ? "snapped" : "not snapped") << ", blend "
    << blend;
  return s.str();
}

}  // namespace duo::raster
