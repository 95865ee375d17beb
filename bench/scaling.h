#pragma once
// duorender bench --scaling: how each backend's cost grows with the work, on
// scenes/complex.json (a grid of tessellated spheres on a floor).
//   triangles  10k, 100k, 1M, 10M at 1024² (quick: up to 1M)
//   pixels     256², 512², 1024², 2048² at 100k triangles
//   lights     1, 2, 4, 8 (raster: its limit, shading::DUO_MAX_LIGHTS) and
//              16 (ray tracer) suns at 100k triangles, 512²
// Each configuration is one `duorender render` process of its own, so its
// peak resident memory (wait4's ru_maxrss) is its own; the figures are its
// passes (--json, after one untimed --warmup frame): the ray tracer's trace
// and BVH build, the rasterizer's frame (every per-frame pass: not *_setup,
// not readback) and its shadow passes. Each is the median of `runs` processes.
//
// Expected shapes, checked by fits (Fit) and stated in the table:
//   ray tracing ~log in triangles (log-log exponent < 0.35) and linear in
//   pixels; rasterization ~linear in triangles; both linear in lights.
//   "Linear" is ms = a + b·x fitting with R² ≥ 0.95 (a fixed part bends the
//   log-log line, so its exponent alone would not tell).
// And: the 10M-triangle scene renders at 1024² within 8 GiB, both backends.
#include <filesystem>
#include <string>
#include <vector>

#include "bench/run_stats.h"

namespace duo::bench {

struct ScalingPoint {
  std::string axis;     // "triangles", "pixels", "lights"
  double x = 0.0;       // the triangle count, pixel count, or light count
  std::string backend;  // "raytrace", "raster"
  RunStats ms;          // ray tracer: trace; raster: the frame
  RunStats secondary_ms;  // ray tracer: bvh_build; raster: the shadow passes
  double peak_rss_mib = 0.0;  // the largest of its runs
  std::size_t triangles = 0;  // as rendered
};

struct Fit {
  std::string axis, backend, measure;  // measure: "trace", "bvh_build", "frame", "shadow"
  double exponent = 0.0;               // least-squares slope of log ms on log x over all points
  double last_exponent = 0.0;          // between the two largest x
  double r2_linear = 0.0;              // R² of ms = a + b·x
  std::string expectation;             // "log", "linear", "" (no claim)
  bool meets = true;                   // the expectation holds (see the header comment)
};

struct ScalingResult {
  std::vector<ScalingPoint> points;
  std::vector<Fit> fits;
  double rss_10m_raster_mib = 0.0, rss_10m_raytrace_mib = 0.0;  // 0: not measured (quick)
};

// Renders into `out` (scene variants, images, timings) with `executable`
// (this program). quick: up to 1M triangles and one process per configuration.
ScalingResult run_scaling(const std::filesystem::path& executable, const std::filesystem::path& scenes_dir,
                          const std::filesystem::path& out, bool quick);

// One SVG of three log-log panels (triangles, pixels, lights), a line per
// backend and measure, each labelled with its fitted exponent.
std::string scaling_svg(const ScalingResult& result);

// The fits of one set of points (exposed for tests).
Fit fit(const std::vector<double>& x, const std::vector<double>& ms);

}  // namespace duo::bench
