#pragma once
// The interactive explorer behind `duorender serve` (serve/server.h): a
// folder's scenes, the controls to move their lights, camera and shadow
// technique, and a view: the raster frame beside the ray-traced reference,
// the FLIP heat map, and the artefact numbers with their costs.
//
// A view re-renders the raster frame (one process-wide GL context, raster/
// render_device.h) and takes the reference from a cache keyed by the
// posed scene's content hash (suite/scene_hash.h): moving a technique's
// setting costs a raster frame only. Views are serialised; a newer request
// cancels the one in flight (common/util/cancellation.h), which answers
// `superseded`.
#include <atomic>
#include <filesystem>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/image/image.h"

namespace duo::serve {

struct ViewRequest {
  std::string scene;                     // an id from scenes()
  nlohmann::json set = nlohmann::json::object();  // --set KEY: VALUE, scene values and raster settings
  double orbit_deg = 0.0;                // the camera turned about its look_at's vertical, degrees
  std::string show = "beauty";           // beauty, or visibility.<light>
};

struct ViewResult {
  bool superseded = false;  // a newer request came first; nothing else is set
  nlohmann::json json;      // images (PNG data URIs), numbers, costs (ms), commands
};

class Explorer {
 public:
  // `folder`: a directory of scene files, or one scene file (its folder is served).
  explicit Explorer(const std::filesystem::path& folder_or_scene);

  const std::filesystem::path& folder() const { return folder_; }
  // [{id, name, purpose, bundled}]: the folder's scene files, then the bundled ones.
  nlohmann::json scenes() const;
  // The controls for one scene: its directional lights' elevation and
  // azimuth, the camera, and the raster's shadow settings from the registry.
  nlohmann::json controls(const std::string& scene) const;
  // Throws InputError for an unknown scene or a bad setting (the CLI's words).
  ViewResult view(const ViewRequest& request);
  // Writes the last view's pair and compare.json to explorer-saves/<n>/ in the
  // directory the explorer started in (never into the served folder); returns it.
  std::filesystem::path save();

 private:
  std::filesystem::path resolve(const std::string& id) const;

  std::filesystem::path folder_;
  std::filesystem::path saves_root_;  // <working directory>/explorer-saves
  std::string first_scene_;  // a scene file given instead of a folder
  std::atomic<std::uint64_t> generation_{0};
  std::mutex render_;  // one view at a time
  // References by content hash, the newest last; at most kCachedReferences.
  std::list<std::pair<std::string, Image>> references_;
  struct Last {
    Image raster, reference;
    nlohmann::json comparison;
  };
  std::optional<Last> last_;
  int saves_ = 0;
};

}  // namespace duo::serve
