#include "raster/ao/screen_space_ao.h"

#include <cstdio>

#include "common/util/error.h"
#include "raster/ao/ao_options.h"

namespace duo::raster {
namespace {

using Type = SettingSpec::Type;
const SettingSpec kRadius{.key = "ao.radius", .type = Type::Real, .fallback = 1.0, .lo = 0, .hi = 1e30, .lo_open = true,
                          .hi_open = true, .unit = "world units", .doc = "occluders farther than this do not occlude"};
// At most 1024 taps: SSAO at 1024² takes 0.5 s with 16 on llvmpipe, ~30 s with 1024.
const SettingSpec kSamples{.key = "ao.samples", .type = Type::Integer, .fallback = 16, .lo = 1, .hi = 1024,
                           .unit = "G-buffer taps per pixel", .doc = "gtao: a multiple of 2 × ao.slices"};
// The blur's loops run 2·radius + 1 taps per axis.
const SettingSpec kBlurRadius{.key = "ao.blur_radius", .type = Type::Integer, .fallback = 2, .lo = 0, .hi = 16,
                              .unit = "pixels", .doc = "the depth-aware blur's radius; 0: no blur"};
const SettingSpec kSlices{.key = "ao.slices", .type = Type::Integer, .fallback = 2, .lo = 1, .hi = 32,
                          .doc = "gtao: directions in the image plane per pixel"};
const SettingSpec kThickness{.key = "ao.thickness", .type = Type::Real, .fallback = 0.0, .lo = 0, .hi = 1,
                             .hi_open = true, .doc = "gtao: the horizon's blend toward a lower sample"};
const SettingSpec kMultibounce{.key = "ao.multibounce", .type = Type::Flag, .fallback = false,
                               .doc = "gtao: Jimenez et al.'s multi-bounce fit by albedo"};

}  // namespace

std::vector<SettingSpec> ScreenSpaceAoOptions::settings(bool gtao) {
  if (gtao) return {kRadius, kSamples, kBlurRadius, kSlices, kThickness, kMultibounce};
  return {kRadius, kSamples, kBlurRadius};
}

ScreenSpaceAoOptions ScreenSpaceAoOptions::read(Settings& settings, bool gtao) {
  ScreenSpaceAoOptions o;
  o.gtao = gtao;
  o.radius = read_setting(settings, kRadius).get<float>();
  o.samples = read_setting(settings, kSamples).get<int>();
  o.blur_radius = read_setting(settings, kBlurRadius).get<int>();
  if (!o.gtao) return o;  // the keys below are GTAO's: with ssao they stay unused, an error

  o.slices = read_setting(settings, kSlices).get<int>();
  if (o.samples % (2 * o.slices) != 0)
    throw InputError("--set ao.samples=" + std::to_string(o.samples) + ": GTAO needs a multiple of 2 × ao.slices = " +
                     std::to_string(2 * o.slices) + " (steps on both sides of every slice)");
  o.thickness = read_setting(settings, kThickness).get<float>();
  o.multibounce = read_setting(settings, kMultibounce).get<bool>();
  return o;
}

std::string ScreenSpaceAoOptions::to_string() const {
  char text[256];
  if (gtao)
    std::snprintf(text, sizeof text,
                  "gtao[radius=%g, samples=%d (%d slices x 2 x %d steps), thickness=%g, multibounce=%s, blur_radius=%d]",
                  double(radius), samples, slices, steps_per_side(), double(thickness), multibounce ? "on" : "off",
                  blur_radius);
  else
    std::snprintf(text, sizeof text, "ssao[radius=%g, samples=%d, blur_radius=%d]", double(radius), samples,
                  blur_radius);
  return text;
}

}  // namespace duo::raster
