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

// frustum_fit's margin on the far depth, so rounding does not clip the farthest geometry.
constexpr float kFarMargin = 1.01f;

// The largest view depth of `bounds` inside the frustum's four side planes
// (no near or far plane: the depth range is what is being fitted), or 0 when
// none of the box is in view. Each face of the box is clipped by the planes
// (Sutherland–Hodgman); depth is linear, so its maximum is at a vertex.
float farthest_in_view(const Frustum& f, const Bounds3& b) {
  const glm::vec3 planes[4] = {  // inward normals through the eye: dot(n, p − eye) ≥ 0 inside
      f.tan_x * f.frame.forward + f.frame.right, f.tan_x * f.frame.forward - f.frame.right,
      f.tan_y * f.frame.forward + f.frame.up, f.tan_y * f.frame.forward - f.frame.up};
  const glm::vec3 lo = b.min, hi = b.max;
  auto corner = [&](int i) {
    return glm::vec3((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
  };
  // The six faces, as corner indices in order around each.
  constexpr int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  float farthest = 0.0f;
  for (const auto& face : faces) {
    std::vector<glm::vec3> polygon = {corner(face[0]), corner(face[1]), corner(face[2]), corner(face[3])};
    for (glm::vec3 n : planes) {
      std::vector<glm::vec3> clipped;
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::vec3 a = polygon[i], c = polygon[(i + 1) % polygon.size()];
        const float da = glm::dot(n, a - f.position), dc = glm::dot(n, c - f.position);
        if (da >= 0.0f) clipped.push_back(a);
        if ((da >= 0.0f) != (dc >= 0.0f)) clipped.push_back(a + (c - a) * (da / (da - dc)));
      }
      polygon = std::move(clipped);
      if (polygon.empty()) break;
    }
    for (glm::vec3 p : polygon) farthest = std::max(farthest, glm::dot(p - f.position, f.frame.forward));
  }
  return farthest;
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

// Clips a window to the scene's light-space rectangle: texels spent beyond
// the scene would see nothing. Snapped, the clipped window is moved to whole
// texels of a grid fixed in light space, and its texel is the smaller of
//   the window's own (for a sphere, its quantised diameter over resolution − 1:
//   stable while the camera moves and turns), and
//   the scene's (its light-space extent over resolution − 1: fixed).
// The trade-off: where the sphere hangs over the scene's edge the clipped
// window is smaller than the sphere, and a texel fitted to it would be finer,
// but it would change with every camera move and the edges would crawl; so
// only a slice wider than the whole scene gets the scene's (finer) texel.
// A window is `resolution` texels from its snapped origin (at most one texel
// before the clipped one), so it reaches past the clipped far edge, and it is
// pulled back so it ends within one texel past the scene's far edge: it never
// exceeds the scene's extent by more than one texel.
void clip_to_scene(Window& w, const Window& scene, int resolution, bool snap) {
  glm::vec2 lo = glm::max(w.lo, scene.lo), hi = glm::min(w.hi, scene.hi);
  hi = glm::max(hi, lo);  // a slice beside the scene: an empty window at its edge
  if (!snap) {
    w.lo = lo;
    w.hi = glm::max(hi, lo + 1e-6f * glm::max(scene.hi - scene.lo, glm::vec2(1e-6f)));
    return;
  }
  const glm::vec2 texel = glm::min(w.hi - w.lo, scene.hi - scene.lo) / float(resolution - 1);
  const glm::vec2 size = float(resolution) * texel;
  w.lo = glm::min(glm::floor(lo / texel) * texel, glm::ceil(scene.hi / texel) * texel - size);
  w.hi = w.lo + size;
}

Cascade fit_cascade(const Frustum& f, float near, float far, const glm::mat4& view, float scene_radius,
                    const Window& scene, const CascadeOptions& options, int resolution, bool reversed_z) {
  Window w = options.fit == CascadeFit::Sphere ? sphere_window(f, near, far, view, options.snap)
                                               : box_window(f, near, far, view);
  clip_to_scene(w, scene, resolution, options.snap);
  // Every cascade's depth range is the scene's along the light, as the
  // single map's (light_view.cpp), with its 1 % margin of the scene radius.
  // Casters anywhere between the light and the slice cast into it, so the
  // range must start at the scene's nearest point; ending it at the slice's
  // far side instead would buy near cascades finer depth steps, but every
  // bias given in depth steps (constant bias in depth units, polygon-offset
  // units, the receiver-plane epsilon) would then shrink in world units with
  // the cascade: on scenes/acne-grazing.json receiver-plane acne went from
  // 0.8 % (one map) to 3.0 % (four cascades) at 256²; 1.7 % with this range.
  const float margin = 0.01f * scene_radius;
  const float depth_near = scene.depth_lo - margin;
  const float depth_far = scene.depth_hi + margin;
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
  DepthRange range =
      fit_perspective_depth(camera.position, f.frame.forward, cos_corner, bounds, kCascadeMinNearOverFar);
  // fit_perspective_depth's far is the box's farthest corner, which may lie
  // well outside the view (a floor's far corners, off to the side): the
  // farthest depth actually in view is that of the box clipped by the
  // frustum's four side planes, and splitting beyond it wastes the far
  // cascades on nothing.
  const float farthest = farthest_in_view(f, bounds);
  if (farthest > 0.0f && farthest * kFarMargin < range.far) {
    range.far = farthest * kFarMargin;
    range.near = std::min(range.near, range.far * 0.5f);
    range.near = std::max(range.near, range.far * kCascadeMinNearOverFar);
  }
  return range;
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
  // The scene's light-space bounds: its box's corners' rectangle and depths.
  constexpr float inf = std::numeric_limits<float>::infinity();
  Window scene{glm::vec2(inf), glm::vec2(-inf), inf, -inf};
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c = {(i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                         (i & 4) ? bounds.max.z : bounds.min.z};
    const glm::vec3 v = glm::vec3(view * glm::vec4(c, 1.0f));
    scene.lo = glm::min(scene.lo, glm::vec2(v));
    scene.hi = glm::max(scene.hi, glm::vec2(v));
    scene.depth_lo = std::min(scene.depth_lo, -v.z);
    scene.depth_hi = std::max(scene.depth_hi, -v.z);
  }
  const Frustum f = frustum(camera);
  for (int i = 0; i < options.count; ++i)
    result.cascades[std::size_t(i)] = fit_cascade(f, result.splits[std::size_t(i)], result.splits[std::size_t(i) + 1],
                                                  view, scene_radius, scene, options, resolution, reversed_z);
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

std::vector<SettingSpec> CascadeOptions::settings() {
  using Type = SettingSpec::Type;
  return {{.key = "shadow.cascades", .type = Type::Integer, .fallback = 1, .lo = 1,
           .hi = cascade_glsl::DUO_MAX_CASCADES,
           .doc = "maps per directional light, fitted to slices of the view; > 1 chooses the cascades "
                  "technique, which named alone has 4"},
          {.key = "shadow.cascade_lambda", .type = Type::Real, .fallback = 0.5, .lo = 0, .hi = 1,
           .unit = "0 uniform, 1 logarithmic splits", .doc = "the practical split scheme's blend"},
          {.key = "shadow.cascade_fit", .type = Type::Name, .fallback = "sphere", .names = {"sphere", "box"},
           .doc = "each cascade's map around its slice's bounding sphere (stable) or box (tight)"},
          {.key = "shadow.cascade_snap", .type = Type::Flag, .fallback = true,
           .doc = "move each map by whole texels only, so edges do not shimmer as the camera moves"},
          {.key = "shadow.cascade_blend", .type = Type::Real, .fallback = 0.1, .lo = 0, .hi = 0.5,
           .unit = "fraction of each cascade's depth extent", .doc = "the band where a cascade blends into the next"}};
}

CascadeOptions CascadeOptions::read(Settings& settings, const CascadeOptions& defaults) {
  CascadeOptions options = defaults;  // member initialisers, or a preset's values
  const std::vector<SettingSpec> specs = CascadeOptions::settings();
  options.count = read_setting(settings, specs[0], options.count).get<int>();
  options.lambda = read_setting(settings, specs[1], options.lambda).get<float>();
  options.fit = read_setting(settings, specs[2], options.fit == CascadeFit::Sphere ? "sphere" : "box")
                        .get<std::string>() == "sphere" ? CascadeFit::Sphere : CascadeFit::Box;
  options.snap = read_setting(settings, specs[3], options.snap).get<bool>();
  options.blend = read_setting(settings, specs[4], options.blend).get<float>();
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
