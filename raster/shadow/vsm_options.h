#pragma once
// How the rasterizer renders, filters and tests moment shadow maps
// (raster/passes/moment_pass.h, raster/shaders/shadow_vsm.glsl): the settings
// every moment filter shares. Every field is read from duo::Settings under its
// key (in brackets), declared once in moment_map_settings(); the defaults here
// are the defaults of those settings. Which filter runs (vsm, evsm, msm:
// raster/shadow/filters/) is shadow.filter's business; the caller passes it
// to read(), and it says which formats and which of these settings apply.
//
// Depth d is the light's linear depth in [0, 1] over its map's depth range
// (orthographic: the window depth; perspective: (axial distance − near) /
// (far − near)), see moment_matrix in raster/passes/moment_pass.h.
//   VSM  (Donnelly & Lauritzen, "Variance Shadow Maps", I3D 2006) stores
//        (d, d²) and bounds visibility with Chebyshev's one-tailed inequality.
//   EVSM (Lauritzen & McCool, "Layered Variance Shadow Maps", GI 2008;
//        the form of Pettineo's "Shadows" sample) warps d to d' = 2d − 1 in
//        [−1, 1] and stores (e^{c₊d'}, e^{2c₊d'}, −e^{−c₋d'}, e^{−2c₋d'});
//        visibility is the smaller of the two warps' Chebyshev bounds, which
//        bleeds far less light.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"
#include "raster/shadow/filters/shadow_filter.h"

namespace duo::raster {

enum class MomentFormat { Rg32f, Rgba32f, Rgba16f };

// Largest exponent whose e^{2c} (the second moment at d' = 1) a format holds:
// ln(65504)/2 = 5.545 for half floats, and 42 for float (ln(FLT_MAX)/2 = 44.4,
// less a margin for the blur's weighted sums), as Pettineo's sample clamps.
inline constexpr float kEvsmMaxExponent16f = 5.54f;
inline constexpr float kEvsmMaxExponent32f = 42.0f;

struct VsmOptions {
  const ShadowFilterType* filter = &shadow_filter("vsm");  // a moment filter

  // [shadow.moments_format] the filter's formats (ShadowFilterType::
  // moment_formats): rg32f (VSM, the only one: half floats cannot hold d² to
  // the precision Chebyshev needs), rgba32f (EVSM default, MSM) or rgba16f
  // (EVSM, exponents clamped to 5.54 so no moment overflows).
  MomentFormat format = MomentFormat::Rg32f;

  // [shadow.vsm_blur] Width of the separable Gaussian that filters the
  // moments, texels: 2·⌊width/2⌋ + 1 taps per axis with σ = width/6 (so ±3σ
  // spans the width). 0 or 1: no blur. At most 63 (radius
  // DUO_MOMENTS_MAX_BLUR_RADIUS = 31).
  float blur = 5.0f;

  // [shadow.vsm_mipmaps] Build mipmaps after the blur and sample them
  // trilinearly (bool). Off by default: a deferred lookup's
  // derivatives jump at silhouettes, where the mip level then blurs too much.
  bool mipmaps = false;

  // [shadow.vsm_min_variance] Floor of the variance, in d² units (d a
  // fraction of the map's depth range), ≥ 0. It hides float cancellation in
  // E[d²] − E[d]² (≈1e-7 for d near 1) and acts as a depth bias: a receiver
  // Δd behind the mean is 50 % lit when Δd² = min variance, so 1e-6 allows
  // self-shadowing to fade within 0.1 % of the depth range. For EVSM it is
  // carried through each warp's slope (σ_w = |dw/dd|·σ_d).
  float min_variance = 1e-6f;

  // [shadow.vsm_bleed_reduction] Light-bleeding reduction a in [0, 1):
  // visibility p becomes linstep(a, 1, p), cutting the tail of Chebyshev's
  // bound off where overlapping occluders make it too loose, at the cost of
  // darker, narrower penumbrae. 0.15 is Filament's lightBleedReduction.
  float bleed_reduction = 0.15f;

  // [shadow.evsm_exponents] EVSM only: [c₊, c₋], each > 0, Falcor's defaults
  // (its CSM pass's EVSM exponents). Values above the format's limit (kEvsmMaxExponent*) are
  // clamped to it; `exponents` holds what is used.
  glm::vec2 exponents{5.54f, 3.0f};
  bool exponents_clamped = false;  // the setting asked for more than the format holds

  // Reads the settings `filter` uses; throws InputError naming the setting
  // for a value out of range, and for a setting the filter does not read
  // (shadow.evsm_exponents with vsm).
  static VsmOptions read(Settings& settings, const ShadowFilterType& filter);

  // "vsm rg32f, blur 5, min variance 1e-06, bleed reduction 0.15", for reports.
  std::string to_string() const;
};

// The declarations of the settings above, in the order read() reads them.
const std::vector<SettingSpec>& moment_map_settings();

}  // namespace duo::raster
