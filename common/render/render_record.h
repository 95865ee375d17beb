#pragma once
// What a written render says about itself, as `duorender render` writes it
// and the Python module's Result.write does: the image metadata "backend",
// "device", "scene", "frame" and "frame_rate" (a frame of an animation),
// "total_ms" and "passes_ms", and the scene description the metrics read
// (scene_description.h).
#include <string>

#include "common/render/render_result.h"
#include "common/scene/scene.h"

namespace duo {

// "gbuffer 1.2, shadow.sun 3.1, …": each pass's ms to one decimal.
std::string pass_list(const RenderResult& r);

// Stamps r.image with the metadata above. `frame` < 0: a still (no frame keys).
void record_render(RenderResult& r, const std::string& backend, const std::string& scene_file, const Scene& scene,
                   int frame, double frame_rate);

}  // namespace duo
