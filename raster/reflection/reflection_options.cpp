#include "raster/reflection/reflection_options.h"

#include <algorithm>
#include <vector>

#include "common/util/error.h"
#include "raster/named_setting.h"

namespace duo::raster {
namespace {


std::string vec_text(glm::vec3 v) {
  return "[" + std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z) + "]";
}

using Type = SettingSpec::Type;
SettingSpec technique_setting() {
  SettingSpec spec{.key = "reflection.technique", .type = Type::Name, .fallback = "environment",
                   .doc = "what a mirror reflects"};
  for (const ReflectionTechniqueType& t : reflection_techniques()) spec.names.push_back(t.name);
  return spec;
}
const SettingSpec kResolution{.key = "reflection.resolution", .type = Type::Integer, .fallback = 256, .lo = 16,
                              .hi = 2048, .unit = "texels", .doc = "cube techniques: per side of each cube face"};
const SettingSpec kCubeSamples{.key = "reflection.cube_samples", .type = Type::Integer, .fallback = 4, .lo = 1,
                               .hi = 16, .doc = "cube_static: environment samples per cube texel and axis"};
const SettingSpec kProbe{.key = "reflection.probe", .type = Type::Reals, .fallback = "each mirror's centre",
                         .count = 3, .unit = "world units",
                         .doc = "cube_dynamic: the probe's position"};
const SettingSpec kParallax{.key = "reflection.parallax", .type = Type::Flag, .fallback = false,
                            .doc = "cube_dynamic: parallax-corrected lookups against reflection.proxy_box"};
const SettingSpec kProxyBox{.key = "reflection.proxy_box", .type = Type::Reals, .fallback = "none",
                            .count = 6, .unit = "world units", .doc = "with parallax: [min x, y, z, max x, y, z]"};

// The settings a technique may read besides reflection.technique.
const SettingSpec* const kTechniqueSettings[] = {&kResolution, &kCubeSamples, &kProbe, &kParallax, &kProxyBox};

std::vector<float> floats(Settings& settings, const SettingSpec& spec) {
  return read_setting(settings, spec).get<std::vector<float>>();
}

// A key set for a technique that does not read it is a mistake, as an unknown key is.
void reject_unused(const Settings& settings, const std::string& key, const std::string& technique) {
  if (settings.contains(key))
    throw InputError("--set " + key + ": not used by reflection.technique=" + technique);
}

}  // namespace

ReflectionOptions ReflectionOptions::read(Settings& settings) {
  ReflectionOptions o;
  o.technique = find_reflection_technique(read_setting(settings, technique_setting()).get<std::string>());
  const std::vector<std::string>& reads = o.technique->settings;
  for (const SettingSpec* spec : kTechniqueSettings)
    if (std::find(reads.begin(), reads.end(), spec->key) == reads.end()) reject_unused(settings, spec->key, o.technique->name);

  o.resolution = read_setting(settings, kResolution).get<int>();
  o.cube_samples = read_setting(settings, kCubeSamples).get<int>();
  if (settings.contains(kProbe.key)) {
    const std::vector<float> p = floats(settings, kProbe);
    o.probe = glm::vec3(p[0], p[1], p[2]);
  }
  o.parallax = read_setting(settings, kParallax).get<bool>();
  if (settings.contains(kProxyBox.key)) {
    if (!o.parallax) throw InputError("--set reflection.proxy_box: needs reflection.parallax=true");
    const std::vector<float> b = floats(settings, kProxyBox);
    Bounds3 box;
    box.min = {b[0], b[1], b[2]};
    box.max = {b[3], b[4], b[5]};
    if (!(box.min.x < box.max.x && box.min.y < box.max.y && box.min.z < box.max.z))
      throw InputError("--set reflection.proxy_box: the min corner must be below the max on every axis");
    o.proxy_box = box;
  }
  return o;
}

std::vector<SettingSpec> ReflectionOptions::settings() {
  std::vector<SettingSpec> specs = {technique_setting()};
  for (const SettingSpec* spec : kTechniqueSettings) specs.push_back(*spec);
  return specs;
}

std::string ReflectionOptions::to_string() const {
  const std::vector<std::string>& reads = technique->settings;
  auto uses = [&](const char* key) { return std::find(reads.begin(), reads.end(), key) != reads.end(); };
  std::string s = technique->name;
  if (uses("reflection.resolution")) s += " resolution=" + std::to_string(resolution);
  if (uses("reflection.cube_samples")) s += " cube_samples=" + std::to_string(cube_samples);
  if (uses("reflection.probe")) {
    s += probe ? " probe=" + vec_text(*probe) : std::string(" probe=mesh_centres");
    s += parallax ? " parallax" : "";
    if (proxy_box) s += " proxy_box=" + vec_text(proxy_box->min) + vec_text(proxy_box->max);
  }
  return s;
}

}  // namespace duo::raster
