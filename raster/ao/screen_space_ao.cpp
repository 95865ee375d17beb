#include "raster/ao/screen_space_ao.h"

#include <cstdio>

#include "common/util/error.h"
#include "raster/ao/ao_options.h"

namespace duo::raster {
namespace {

constexpr int kMaxSamples = 1024;    // taps per pixel: SSAO at 1024² takes 0.5 s with 16 on llvmpipe, ~30 s with 1024
constexpr int kMaxSlices = 32;
constexpr int kMaxBlurRadius = 16;   // pixels: the blur's loops run 2·radius + 1 taps per axis

}  // namespace

ScreenSpaceAoOptions ScreenSpaceAoOptions::read(Settings& settings, AoTechnique technique) {
  ScreenSpaceAoOptions o;
  o.gtao = technique == AoTechnique::Gtao;
  const std::string name = o.gtao ? "gtao" : "ssao";
  o.radius = settings.get<float>("ao.radius", 1.0f);
  if (!(o.radius > 0.0f) || !(o.radius < 1e30f))
    throw InputError("--set ao.radius: must be a finite number > 0 (world units) for ao.technique=" + name);
  o.samples = settings.get<int>("ao.samples", 16);
  if (o.samples < 1 || o.samples > kMaxSamples)
    throw InputError("--set ao.samples=" + std::to_string(o.samples) + ": must be 1 … " +
                     std::to_string(kMaxSamples) + " (G-buffer taps per pixel)");
  o.blur_radius = settings.get<int>("ao.blur_radius", 2);
  if (o.blur_radius < 0 || o.blur_radius > kMaxBlurRadius)
    throw InputError("--set ao.blur_radius=" + std::to_string(o.blur_radius) + ": must be 0 … " +
                     std::to_string(kMaxBlurRadius) + " (pixels; 0 = no blur)");
  if (!o.gtao) return o;  // the keys below are GTAO's: with ssao they stay unused, an error

  o.slices = settings.get<int>("ao.slices", 2);
  if (o.slices < 1 || o.slices > kMaxSlices)
    throw InputError("--set ao.slices=" + std::to_string(o.slices) + ": must be 1 … " + std::to_string(kMaxSlices));
  if (o.samples % (2 * o.slices) != 0)
    throw InputError("--set ao.samples=" + std::to_string(o.samples) + ": GTAO needs a multiple of 2 × ao.slices = " +
                     std::to_string(2 * o.slices) + " (steps on both sides of every slice)");
  o.thickness = settings.get<float>("ao.thickness", 0.0f);
  if (!(o.thickness >= 0.0f && o.thickness < 1.0f))
    throw InputError("--set ao.thickness: must be in [0, 1) (the horizon's blend toward a lower sample)");
  o.multibounce = settings.get<bool>("ao.multibounce", false);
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
