#include "raster/ao/baked_ao_options.h"

#include <cmath>
#include <sstream>

#include "common/util/error.h"

namespace duo::raster {
namespace {

const char* storage_name(AoStorage s) { return s == AoStorage::Vertex ? "vertex" : "lightmap"; }
const char* direction_set_name(AoDirectionSet d) { return d == AoDirectionSet::Fibonacci ? "fibonacci" : "stratified"; }

}  // namespace

BakedAoOptions BakedAoOptions::read(Settings& settings) {
  BakedAoOptions o;
  // Infinite radius is all a depth map can give (see the header); a radius
  // that would be silently ignored is refused.
  if (settings.contains("ao.radius"))
    throw InputError(
        "--set ao.radius: ao.technique=baked computes infinite-radius AO (a depth map sees only the first surface "
        "from outside, so occluders within a radius cannot be told apart); leave ao.radius unset and compare with "
        "the ray tracer's default ao.radius=inf");

  const std::string storage = settings.get<std::string>("ao.storage", "vertex");
  if (storage == "vertex") o.storage = AoStorage::Vertex;
  else if (storage == "lightmap") o.storage = AoStorage::Lightmap;
  else throw InputError("--set ao.storage=" + storage + ": must be vertex or lightmap");

  o.directions = settings.get<int>("ao.directions", 128);
  if (o.directions < 1 || o.directions > 4096)
    throw InputError("--set ao.directions=" + std::to_string(o.directions) + ": must be 1 … 4096 (depth maps)");

  const std::string set = settings.get<std::string>("ao.direction_set", "fibonacci");
  if (set == "fibonacci") o.direction_set = AoDirectionSet::Fibonacci;
  else if (set == "stratified") o.direction_set = AoDirectionSet::Stratified;
  else throw InputError("--set ao.direction_set=" + set + ": must be fibonacci or stratified");

  // The upper limit is the GL's, checked where the maps are made (a context is needed).
  o.map_resolution = settings.get<int>("ao.map_resolution", 512);
  if (o.map_resolution < 16)
    throw InputError("--set ao.map_resolution=" + std::to_string(o.map_resolution) + ": must be >= 16 (texels)");

  o.bias = settings.get<float>("ao.bias", 1.0f);
  if (!(o.bias >= 0.0f && o.bias <= 64.0f))
    throw InputError("--set ao.bias=" + std::to_string(o.bias) + ": must be 0 … 64 (depth-map texels)");

  if (o.storage == AoStorage::Lightmap) {
    if (settings.contains("ao.lightmap_texels_per_unit")) {  // else 0: scaled to the scene
      o.lightmap_texels_per_unit = settings.get<float>("ao.lightmap_texels_per_unit", 0.0f);
      if (!(o.lightmap_texels_per_unit > 0.0f) || !std::isfinite(o.lightmap_texels_per_unit))
        throw InputError("--set ao.lightmap_texels_per_unit: must be > 0 (texels per world unit)");
    }
  }  // with vertex storage the key stays unread, so require_all_used names it

  o.export_path = settings.get<std::string>("ao.export", "");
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
