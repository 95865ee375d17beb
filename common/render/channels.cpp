#include "common/render/channels.h"

#include <algorithm>

namespace duo::channels {

std::vector<std::string> standard(const Scene& scene) {
  std::vector<std::string> names = beauty;
  names.push_back(alpha);
  names.push_back(depth);
  names.insert(names.end(), normal.begin(), normal.end());
  names.insert(names.end(), albedo.begin(), albedo.end());
  names.push_back(objectid);
  for (const Light& light : scene.lights) names.push_back(visibility(light.name));
  return names;
}

StandardLayout standard_layout(const Scene& scene) {
  const std::vector<std::string> names = standard(scene);
  auto index = [&](const std::string& name) { return int(std::find(names.begin(), names.end(), name) - names.begin()); };
  StandardLayout layout;
  for (int k = 0; k < 3; ++k) {
    layout.beauty[k] = index(beauty[k]);
    layout.normal[k] = index(normal[k]);
    layout.albedo[k] = index(albedo[k]);
  }
  layout.alpha = index(alpha);
  layout.depth = index(depth);
  layout.objectid = index(objectid);
  for (const Light& light : scene.lights) layout.visibility.push_back(index(visibility(light.name)));
  return layout;
}

}  // namespace duo::channels
