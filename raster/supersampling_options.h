#pragma once
// Supersampling, read from duo::Settings under its key (in brackets); the
// default here is the setting's default.
//
// With aa = k > 1 the G-buffer and lighting passes render at (k·width) ×
// (k·height), so the samples of pixel (x, y) sit at the centres of a k × k
// ordered grid of strata, film position (x + (sx + ½)/k, y + (sy + ½)/k) with
// sx, sy in 0 … k−1 (film y grows downwards, as image rows do): the pattern the
// ray tracer traces with one camera sample per stratum
// (raytrace/raytrace_renderer.cpp). The resolve pass (raster/passes/resolve_pass.h)
// then box-filters each block to one pixel on the GPU, as the ray tracer does,
// so both backends agree at silhouettes. Shadow maps do not change with aa.
#include <string>
#include <vector>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo::raster {

struct SupersamplingOptions {
  // [aa] Strata per side of each pixel (k above): k² samples per pixel. An
  // integer from 1 to 64; 1 samples the pixel centre only and runs no resolve
  // pass, exactly as a render without supersampling.
  int aa = 1;

  // [msaa] 1 | 4. 4: the G-buffer is rasterised with 4× multisampling:
  // depth and coverage at the driver's 4 sample positions (queried, written
  // to the raster.msaa_positions metadata; llvmpipe's is the rotated grid
  // (⅜, ⅛), (⅞, ⅜), (⅛, ⅝), (⅝, ⅞)), the G-buffer's attributes where the GL
  // leaves it to the driver, once per pixel or per sample (llvmpipe
  // interpolates per sample: interior depths differ from aa = 1's by up to
  // 2e-4 relative); then every sample is lit and the 4 are box-filtered, the
  // object id by vote (resolve pass).
  // The samples are unpacked into a 2×2 block per pixel by their quadrant
  // (raster/passes/gbuffer_pass.h), so every later pass sees a 2× frame, as
  // with aa = 2; passes that redraw the scene at the G-buffer's size (baked
  // AO's apply, planar mirrors) sample it at the block's texel centres, not
  // at the MSAA positions. The ray tracer has no MSAA: compare against a
  // supersampled reference. Not with aa > 1.
  int msaa = 1;

  // Samples per pixel side of the frame the passes after the G-buffer see.
  int block() const { return msaa == 4 ? 2 : aa; }

  // Reads the settings above; throws InputError for a value out of range, not
  // an integer, or msaa with aa > 1.
  static SupersamplingOptions read(Settings& settings);
  static std::vector<SettingSpec> settings();  // aa and msaa, as read() checks them

  // "4x4 stratum centres, box filter", or "1x1: pixel centre", for reports.
  std::string to_string() const;
};

}  // namespace duo::raster
