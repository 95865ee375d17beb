#include "common/scene/animation.h"

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "common/util/error.h"

namespace duo {
namespace {

using Json = nlohmann::json;

bool numbers(const Json& v) {
  if (v.is_number()) return true;
  if (!v.is_array() || v.empty()) return false;
  for (const Json& x : v)
    if (!x.is_number()) return false;
  return true;
}

bool same_shape(const Json& a, const Json& b) {
  if (a.is_number() || b.is_number()) return a.is_number() && b.is_number();
  if (a.is_array() || b.is_array()) return a.is_array() && b.is_array() && a.size() == b.size();
  if (!a.is_object() || !b.is_object()) return false;
  for (const auto& [k, v] : a.items())
    if (!b.contains(k) || !same_shape(v, b[k])) return false;
  return a.size() == b.size();
}

Json lerp(const Json& a, const Json& b, double w) {
  if (a.is_number()) return (1.0 - w) * a.get<double>() + w * b.get<double>();
  Json out = Json::array();
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back((1.0 - w) * a[i].get<double>() + w * b[i].get<double>());
  return out;
}

glm::dvec3 vec3_of(const Json& v, glm::dvec3 fallback) {
  return v.is_array() && v.size() == 3 ? glm::dvec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>())
                                       : fallback;
}

// A transform's rotation (rotate_deg about axis, default 0 about +y) as a quaternion.
glm::dquat rotation_of(const Json& t) {
  const double angle = t.contains("rotate_deg") ? t["rotate_deg"].get<double>() : 0.0;
  glm::dvec3 axis = vec3_of(t.contains("axis") ? t["axis"] : Json(), glm::dvec3(0, 1, 0));
  axis = glm::length(axis) > 0.0 ? glm::normalize(axis) : glm::dvec3(0, 1, 0);
  return glm::angleAxis(glm::radians(angle), axis);
}

// Two `transform` objects at weight w: translate and scale linearly, the rotation by slerp.
Json transform_between(const Json& a, const Json& b, double w) {
  Json out = Json::object();
  for (const char* key : {"translate", "scale"})
    if (a.contains(key)) out[key] = lerp(a[key], b[key], w);
  if (a.contains("rotate_deg") || a.contains("axis")) {
    const glm::dquat q = glm::slerp(rotation_of(a), rotation_of(b), w);
    const double angle = glm::degrees(glm::angle(q));
    const glm::dvec3 axis = angle > 1e-9 ? glm::axis(q) : glm::dvec3(0, 1, 0);
    out["rotate_deg"] = angle;
    out["axis"] = Json::array({axis.x, axis.y, axis.z});
  }
  return out;
}

bool is_transform(const AnimationTrack& track) {
  return track.key.size() >= 10 && track.key.compare(track.key.size() - 10, 10, ".transform") == 0;
}

}  // namespace

int Animation::frames() const { return fps > 0.0 ? std::max(1, int(std::lround(duration_s * fps))) : 0; }

Animation parse_animation(const Json& document, const std::filesystem::path& source) {
  Animation a;
  if (!document.is_object() || !document.contains("animation")) return a;
  const std::string file = source.string();
  const auto fail = [&](const std::string& path, const std::string& why) -> void {
    throw InputError(file + ": /animation" + path + ": " + why);
  };
  const Json& anim = document["animation"];
  if (!anim.is_object()) fail("", "expected an object {fps, duration_s, tracks}");
  for (const auto& [k, v] : anim.items())
    if (k != "fps" && k != "duration_s" && k != "tracks") fail("/" + k, "unknown key (fps, duration_s, tracks)");
  for (const char* key : {"fps", "duration_s"}) {
    if (!anim.contains(key) || !anim[key].is_number() || !(anim[key].get<double>() > 0.0) ||
        !std::isfinite(anim[key].get<double>()))
      fail(std::string("/") + key, "expected a finite number > 0");
  }
  a.fps = anim["fps"].get<double>();
  a.duration_s = anim["duration_s"].get<double>();
  if (a.fps * a.duration_s > 100000.0) fail("", "more than 100000 frames");
  if (!anim.contains("tracks") || !anim["tracks"].is_object() || anim["tracks"].empty())
    fail("/tracks", "expected an object of \"PATH\": [[time_s, value], ...]");
  for (const auto& [key, keys] : anim["tracks"].items()) {
    const std::string where = "/tracks/" + key;
    if (!is_scene_key(key)) fail(where, "not a scene path (camera, lights, shapes, materials, environment, offset)");
    if (!keys.is_array() || keys.empty()) fail(where, "expected a non-empty list of [time_s, value]");
    AnimationTrack track{key, {}};
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const std::string at = where + "/" + std::to_string(i);
      const Json& k = keys[i];
      if (!k.is_array() || k.size() != 2 || !k[0].is_number()) fail(at, "expected [time_s, value]");
      const double t = k[0].get<double>();
      if (!(t >= 0.0 && t <= a.duration_s)) fail(at + "/0", "time outside [0, duration_s]");
      if (!track.keys.empty() && !(t > track.keys.back().first)) fail(at + "/0", "times must increase");
      const bool transform = is_transform(track);
      if (transform ? !k[1].is_object() : !numbers(k[1]))
        fail(at + "/1", transform ? "expected a transform {translate, rotate_deg, axis, scale}"
                                  : "expected a number or an array of numbers");
      if (!track.keys.empty() && !same_shape(track.keys.front().second, k[1]))
        fail(at + "/1", "a different shape from the track's first value");
      track.keys.emplace_back(t, k[1]);
    }
    a.tracks.push_back(std::move(track));
  }
  return a;
}

std::vector<SceneOverride> frame_overrides(const Animation& animation, int frame) {
  std::vector<SceneOverride> out;
  const double t = double(frame) / animation.fps;
  for (const AnimationTrack& track : animation.tracks) {
    const auto& keys = track.keys;
    Json value = keys.front().second;
    if (t >= keys.back().first) {
      value = keys.back().second;
    } else {
      for (std::size_t i = 1; i < keys.size(); ++i)
        if (t < keys[i].first) {
          if (t > keys[i - 1].first) {
            const double w = (t - keys[i - 1].first) / (keys[i].first - keys[i - 1].first);
            value = is_transform(track) ? transform_between(keys[i - 1].second, keys[i].second, w)
                                        : lerp(keys[i - 1].second, keys[i].second, w);
          } else {
            value = keys[i - 1].second;
          }
          break;
        }
    }
    out.push_back({track.key, value.dump()});
  }
  return out;
}

}  // namespace duo
