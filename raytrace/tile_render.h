#pragma once
// The ray tracer's loop below the frame (pbrt-v4's ImageTileIntegrator: frame
// → tile → pixel sample). render_tile traces one tile's camera samples in
// coherent batches and hands each hit to the integrator (shade_sample); the
// kept samples' mean is each pixel (resolve_pixel). raytrace_renderer.cpp
// says what the samples are and why.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "common/render/channels.h"
#include "common/image/image.h"
#include "common/scene/camera.h"
#include "raytrace/embree/scene_build.h"
#include "raytrace/integrators/integrator.h"
#include "raytrace/render_loop.h"

namespace duo::raytrace {

// What every tile of a frame shares.
struct FrameSampling {
  const Scene& scene;  // in the frame it is traced in
  const SceneBvh& bvh;
  const Integrator& integrator;
  const PrimaryRays& primary;
  channels::StandardLayout layout;
  int aa = 1;                  // strata per pixel side
  int per_stratum = 1;         // samples per stratum
  int samples_per_pixel = 1;   // aa² × per_stratum
  std::uint32_t seed = 0;
  int variance_channel = -1;   // the integrator's "variance" channel, −1 without
  std::vector<glm::vec2> stratum_centre;  // offset of each stratum's centre in its pixel
};

// What a tile counted, for the frame's metadata.
struct TileCounts {
  RayCount rays;
  std::uint64_t nonfinite = 0;  // samples dropped for a NaN or infinite channel
  long long visibility_ns = 0;  // camera-ray generation and closest hits
};

// The stratum centres of an aa × aa grid, row by row.
std::vector<glm::vec2> stratum_centres(int aa);

// Renders `tile` into `image`, adding what it traced to `counts`.
void render_tile(const FrameSampling& frame, const Tile& tile, Image& image, TileCounts& counts);

}  // namespace duo::raytrace
