#pragma once
// The rasterizer backend: headless OpenGL 4.5 core through EGL, deferred shading.
//
// A frame runs the passes gbuffer → shadow.<light> (one per light, when the
// scene has geometry) → lighting → resolve (only with aa > 1) → readback;
// a moment filter (vsm, evsm, msm) replaces shadow.<light> with
// moments.<light> and moments_blur.<light> (and one moments_mipmaps with
// shadow.vsm_mipmaps),
// shadow.technique=planar with planar_stencil and planar.<light>;
// RenderResult::passes carries their GL timer-query times under those names
// (readback: wall clock). Settings read: shadow.* (the preset, map, bias and
// filter settings of raster/shadow/shadow_options.h) and aa
// (raster/supersampling_options.h). The image metadata records the
// configuration: raster.shadow (ShadowOptions::to_string), raster.shadow_preset
// (the preset's note, with shadow.preset), raster.aa, raster.device.
// The GL context and compiled programs are made on the first call and kept
// for the process (raster/render_device.h); calls from several threads are
// serialised.
#include <vector>

#include "common/render/render_result.h"
#include "common/scene/scene.h"
#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo::raster {

// Renders `scene` and returns the beauty plus channels::standard(scene). Reads
// its own settings from `settings` (e.g. shadow.resolution) with defaults beside
// the reads. Throws RuntimeFailure listing what was tried when no GL 4.5 context
// can be made, InputError for a bad setting.
RenderResult render(const Scene& scene, Settings& settings);

// The settings render() reads itself: raster.camera_relative, raster.pass_clock.
std::vector<SettingSpec> frame_settings();

}  // namespace duo::raster
