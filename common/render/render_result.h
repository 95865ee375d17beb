#pragma once
// What a backend returns: the image with the standard channels and where its time went.
#include <string>
#include <vector>

#include "common/image/image.h"

namespace duo {

struct PassTime {
  std::string name;  // e.g. "gbuffer", "shadow.sun", "lighting", "bvh_build", "trace"
  double ms = 0.0;   // milliseconds: wall clock (the rasterizer's closed by glFinish unless raster.pass_clock=gpu_query)
};

struct RenderResult {
  Image image;                  // channels::standard(scene), row 0 at the top
  std::vector<PassTime> passes; // in execution order
  double total_ms = 0.0;        // wall-clock for the whole render call
  std::string device;           // e.g. the GL renderer string, or "Embree 3.13.5, 2 threads"
};

}  // namespace duo
