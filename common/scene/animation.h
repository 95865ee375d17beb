#pragma once
// A scene's motion (the scene format's "animation", scenes/README.md): a frame
// rate, a duration and tracks, each a --set path of the scene (camera.position,
// lights.sun.elevation_deg, shapes.box.transform, …) with its keyframes. A
// frame is the scene document posed by its tracks' values at time
// frame / fps, then parsed as any scene: so every keyable value is checked
// as the file's own, and nothing but the tracks moves.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/scene/scene_loader.h"

namespace duo {

struct AnimationTrack {
  std::string key;  // a --set path (scene_loader.h's SceneOverride::key)
  std::vector<std::pair<double, nlohmann::json>> keys;  // (time in s, value), times increasing
};

struct Animation {
  double fps = 0.0;       // frames per second, > 0
  double duration_s = 0;  // > 0
  std::vector<AnimationTrack> tracks;

  // round(duration · fps) frames, frame f at time f / fps; 0 for a scene without animation.
  int frames() const;
  explicit operator bool() const { return fps > 0.0; }
};

// The document's "animation", or none when it has no such key. Throws
// InputError naming `source` and the JSON path for a bad one: fps or duration
// not positive, a track without keys, key times not increasing or outside
// [0, duration], values of different shapes, a path that is no scene key.
Animation parse_animation(const nlohmann::json& document, const std::filesystem::path& source);

// Each track's value at time t = frame / fps, as overrides: numbers and
// arrays of numbers between their neighbouring keys linearly; a `transform`
// (translate, rotate_deg about axis, scale) linearly but its rotation by
// slerp (Shoemake 1985); before the first key the first value, after the
// last the last.
std::vector<SceneOverride> frame_overrides(const Animation& animation, int frame);

}  // namespace duo
