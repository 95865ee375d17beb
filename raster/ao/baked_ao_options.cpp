#include "raster/ao/baked_ao_options.h"

#include <sstream>

#include "common/util/error.h"

namespace duo::raster {
namespace {

const char* storage_name(AoStorage s) { return s == AoStorage::Vertex ? "vertex" : "lightmap"; }
const char* direction_set_name(AoDirectionSet d) { return d == AoDirectionSet::Fibonacci ? "fibonacci" : "stratified"; }

using Type = SettingSpec::Type;
const SettingSpec kStorage{.key = "ao.storage", .type = Type::Name, .fallback = "vertex", .names = {"vertex", "lightmap"},
                           .doc = "where the bake is kept: per vertex, or in a lightmap atlas"};
const SettingSpec kDirections{.key = "ao.directions", .type = Type::Integer, .fallback = 128, .lo = 1, .hi = 4096,
                              .unit = "depth maps", .doc = "directions over the sphere, one orthographic depth map each"};
const SettingSpec kDirectionSet{.key = "ao.direction_set", .type = Type::Name, .fallback = "fibonacci",
                                .names = {"fibonacci", "stratified"}, .doc = "how the directions are spread"};
// The upper limit is the GL's, checked where the maps are made (a context is needed).
const SettingSpec kMapResolution{.key = "ao.map_resolution", .type = Type::Integer, .fallback = 512, .lo = 16,
                                 .unit = "texels", .doc = "texels per side of each direction's depth map"};
const SettingSpec kBias{.key = "ao.bias", .type = Type::Real, .fallback = 1.0, .lo = 0, .hi = 64,
                        .unit = "depth-map texels", .doc = "how far a bake point moves towards each direction"};
const SettingSpec kLightmapDensity{.key = "ao.lightmap_texels_per_unit", .type = Type::Real, .fallback = "auto",
                                   .lo = 0, .hi = 1e30, .lo_open = true, .unit = "texels per world unit",
                                   .doc = "lightmap storage: the atlas's density; auto: scaled to the scene"};
const SettingSpec kExport{.key = "ao.export", .type = Type::Text, .fallback = "",
                          .doc = "FILE.json: the baked points and their AO, for point-for-point checks"};

}  // namespace

std::vector<SettingSpec> BakedAoOptions::settings() {
  return {kStorage, kDirections, kDirectionSet, kMapResolution, kBias, kLightmapDensity, kExport};
}

BakedAoOptions BakedAoOptions::read(Settings& settings) {
  BakedAoOptions o;
  // Infinite radius is all a depth map can give (see the header); a radius
  // that would be silently ignored is refused.
  if (settings.contains("ao.radius"))
    throw InputError(
        "--set ao.radius: ao.technique=baked computes infinite-radius AO (a depth map sees only the first surface "
        "from outside, so occluders within a radius cannot be told apart); leave ao.radius unset and compare with "
        "the ray tracer's default ao.radius=inf");

  o.storage = read_setting(settings, kStorage).get<std::string>() == "vertex" ? AoStorage::Vertex : AoStorage::Lightmap;
  o.directions = read_setting(settings, kDirections).get<int>();
  o.direction_set = read_setting(settings, kDirectionSet).get<std::string>() == "fibonacci" ? AoDirectionSet::Fibonacci
                                                                                             : AoDirectionSet::Stratified;
  o.map_resolution = read_setting(settings, kMapResolution).get<int>();
  o.bias = read_setting(settings, kBias).get<float>();
  // Else 0: scaled to the scene. With vertex storage the key stays unread, so require_all_used names it.
  if (o.storage == AoStorage::Lightmap && settings.contains(kLightmapDensity.key))
    o.lightmap_texels_per_unit = read_setting(settings, kLightmapDensity).get<float>();
  o.export_path = read_setting(settings, kExport).get<std::string>();
  return o;
}

std::string BakedAoOptions::to_string() const {
  std::ostringstream s;
  s << "baked[storage=" << storage_name(storage) << ", directions=" << directions << " "
    << direction_set_name(direction_set) << ", map_resolution=" << map_resolution << ", bias=" << bias << " texels";
  if (storage == AoStorage::Lightmap)
    s << ", lightmap_texels_per_unit=" << (lightmap_texels_per_unit > 0.0f ? std::to_string(lightmap_texels_per_unit) : "auto");
  s << ", radius=inf]";
  return s.str();
}

}  // namespace duo::raster
