#include "common/image/channels.h"

namespace duo::channels {

std::vector<std::string> standard(const Scene& scene) {
  std::vector<std::string> names = beauty;
  names.push_back(depth);
  names.insert(names.end(), normal.begin(), normal.end());
  names.insert(names.end(), albedo.begin(), albedo.end());
  names.push_back(objectid);
  for (const Light& light : scene.lights) names.push_back(visibility(light.name));
  return names;
}

}  // namespace duo::channels
