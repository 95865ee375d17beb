#include "raster/ao/ao_options.h"

#include <array>
#include <string_view>
#include <utility>

#include "common/util/error.h"

namespace duo::raster {
namespace {

constexpr std::array<std::pair<std::string_view, AoTechnique>, 4> kTechniques = {
    {{"none", AoTechnique::None}, {"baked", AoTechnique::Baked}, {"ssao", AoTechnique::Ssao}, {"gtao", AoTechnique::Gtao}}};

}  // namespace

std::string to_string(AoTechnique technique) {
  for (const auto& [name, value] : kTechniques)
    if (value == technique) return std::string(name);
  return "?";
}

AoOptions AoOptions::read(Settings& settings) {
  AoOptions o;
  const std::string name = settings.get<std::string>("ao.technique", "none");
  bool found = false;
  for (const auto& [n, value] : kTechniques)
    if (n == name) o.technique = value, found = true;
  if (!found) throw InputError("--set ao.technique=" + name + ": must be one of none, baked, ssao, gtao");
  if (o.technique == AoTechnique::Baked) o.baked = BakedAoOptions::read(settings);
  if (o.technique == AoTechnique::Ssao || o.technique == AoTechnique::Gtao)
    o.screen_space = ScreenSpaceAoOptions::read(settings, o.technique);
  return o;
}

std::string AoOptions::to_string() const {
  if (technique == AoTechnique::Baked) return baked.to_string();
  if (technique == AoTechnique::Ssao || technique == AoTechnique::Gtao) return screen_space.to_string();
  return raster::to_string(technique);
}

}  // namespace duo::raster
