#include "raster/reflection/reflection_options.h"

#include <string_view>
#include <utility>
#include <vector>

#include "common/util/error.h"
#include "raster/named_setting.h"

namespace duo::raster {
namespace {

constexpr std::pair<std::string_view, ReflectionTechnique> kTechniques[] = {
    {"environment", ReflectionTechnique::Environment},
    {"cube_static", ReflectionTechnique::CubeStatic},
    {"cube_dynamic", ReflectionTechnique::CubeDynamic},
    {"planar", ReflectionTechnique::Planar}};

std::string vec_text(glm::vec3 v) {
  return "[" + std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z) + "]";
}

std::vector<float> floats(Settings& settings, const std::string& key, std::size_t count) {
  auto values = settings.get<std::vector<float>>(key, {});
  if (values.size() != count)
    throw InputError("--set " + key + ": needs " + std::to_string(count) + " numbers, got " +
                     std::to_string(values.size()));
  return values;
}

// A key set for a technique that does not read it is a mistake, as an unknown key is.
void reject_unused(const Settings& settings, const std::string& key, const std::string& technique) {
  if (settings.contains(key))
    throw InputError("--set " + key + ": not used by reflection.technique=" + technique);
}

}  // namespace

std::string to_string(ReflectionTechnique technique) { return setting_name(technique, kTechniques); }

ReflectionOptions ReflectionOptions::read(Settings& settings) {
  ReflectionOptions o;
  o.technique = named_setting(settings, "reflection.technique", ReflectionTechnique::Environment, kTechniques);
  const std::string name = raster::to_string(o.technique);
  const bool cube = o.technique == ReflectionTechnique::CubeStatic || o.technique == ReflectionTechnique::CubeDynamic;
  const bool dynamic = o.technique == ReflectionTechnique::CubeDynamic;
  if (!cube) reject_unused(settings, "reflection.resolution", name);
  if (o.technique != ReflectionTechnique::CubeStatic) reject_unused(settings, "reflection.cube_samples", name);
  if (!dynamic)
    for (const char* key : {"reflection.probe", "reflection.parallax", "reflection.proxy_box"})
      reject_unused(settings, key, name);

  o.resolution = settings.get<int>("reflection.resolution", 256);
  if (o.resolution < 16 || o.resolution > 2048)
    throw InputError("--set reflection.resolution=" + std::to_string(o.resolution) + ": must be 16…2048 texels");
  o.cube_samples = settings.get<int>("reflection.cube_samples", 4);
  if (o.cube_samples < 1 || o.cube_samples > 16)
    throw InputError("--set reflection.cube_samples=" + std::to_string(o.cube_samples) + ": must be 1…16");
  if (settings.contains("reflection.probe")) {
    const std::vector<float> p = floats(settings, "reflection.probe", 3);
    o.probe = glm::vec3(p[0], p[1], p[2]);
  }
  o.parallax = settings.get<bool>("reflection.parallax", false);
  if (settings.contains("reflection.proxy_box")) {
    if (!o.parallax) throw InputError("--set reflection.proxy_box: needs reflection.parallax=true");
    const std::vector<float> b = floats(settings, "reflection.proxy_box", 6);
    Bounds3 box;
    box.min = {b[0], b[1], b[2]};
    box.max = {b[3], b[4], b[5]};
    if (!(box.min.x < box.max.x && box.min.y < box.max.y && box.min.z < box.max.z))
      throw InputError("--set reflection.proxy_box: the min corner must be below the max on every axis");
    o.proxy_box = box;
  }
  return o;
}

std::string ReflectionOptions::to_string() const {
  std::string s = raster::to_string(technique);
  if (technique == ReflectionTechnique::CubeStatic || technique == ReflectionTechnique::CubeDynamic)
    s += " resolution=" + std::to_string(resolution);
  if (technique == ReflectionTechnique::CubeStatic) s += " cube_samples=" + std::to_string(cube_samples);
  if (technique == ReflectionTechnique::CubeDynamic) {
    s += probe ? " probe=" + vec_text(*probe) : std::string(" probe=mesh_centres");
    s += parallax ? " parallax" : "";
    if (proxy_box) s += " proxy_box=" + vec_text(proxy_box->min) + vec_text(proxy_box->max);
  }
  return s;
}

}  // namespace duo::raster
