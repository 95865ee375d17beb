#pragma once
// Screen-space ambient occlusion (ao.technique=ssao | gtao): what each
// technique reads from duo::Settings, under its key (in brackets), with its
// unit, range and default. The passes are raster/ao/screen_space_ao_pass.h.
//
// Both estimate the ray tracer's `ao` (raytrace/integrators/ao.cpp): the
// cosine-weighted unoccluded fraction of the hemisphere about the normal,
// occluders within ao.radius — but from the G-buffer only, so they see
// neither what is off screen nor what hides behind the visible surfaces.
//
// Equal sample count: ao.samples is the number of G-buffer taps per pixel for
// both. SSAO takes that many kernel points; GTAO takes ao.slices slices of
// 2 × (samples / slices / 2) horizon steps (one run of steps on each side).
#include <string>
#include <vector>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo::raster {


struct ScreenSpaceAoOptions {
  bool gtao = false;  // which technique: from ao.technique, not a key of its own

  // [ao.radius] world units, > 0, default 1. Occluders farther from the
  // shaded point are ignored, as ao.radius does in the ray tracer (whose
  // default, ∞, a screen-space search cannot take: it must end).
  float radius = 1.0f;
  // [ao.samples] G-buffer taps per pixel, 1 … 1024, default 16. GTAO: a
  // multiple of 2 × ao.slices.
  int samples = 16;
  // [ao.slices] GTAO only: slice directions per pixel, 1 … 32, default 2,
  // rotated per pixel (interleaved gradient noise) so the blur averages them.
  int slices = 2;
  // [ao.thickness] GTAO only: the paper's thickness heuristic (Jimenez et al.
  // 2016), a blend in [0, 1), default 0 (off: a horizon only rises).
  // When a later step sees a lower horizon, the running maximum moves toward
  // it by this fraction, so thin occluders (poles, leaves) occlude less.
  float thickness = 0.0f;
  // [ao.multibounce] GTAO only: the paper's albedo-dependent multi-bounce
  // fit (its eq. 10) applied to the visibility, with the luminance of the
  // G-buffer albedo; default false. The result is then no longer the ray
  // tracer's single-bounce `ao`.
  bool multibounce = false;
  // [ao.blur_radius] pixels, 0 … 16, default 2: half-width of the separable
  // depth- and normal-aware bilateral blur over the noisy estimate (0 = off).
  int blur_radius = 2;

  int steps_per_side() const { return samples / (2 * slices); }

  // Reads the keys of `technique` (ssao or gtao) only, so a key of the other
  // is left unused and settings.require_all_used() names it. Throws InputError
  // naming the key for a value out of range.
  static ScreenSpaceAoOptions read(Settings& settings, bool gtao);
  static std::vector<SettingSpec> settings(bool gtao);  // what read() checks values against
  std::string to_string() const;
};

}  // namespace duo::raster
