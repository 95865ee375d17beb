#pragma once
// The rasterizer's passes in `duorender bench`, in milliseconds by the
// renderer's default pass clock (raster::render's RenderResult::passes: wall
// time closed by glFinish, raster/gl/timer.h): the shadow map per light type
// and map size, the G-buffer, lighting and the aa = 2 resolve, AO (the bake per direction,
// SSAO, GTAO), the reflection cube's capture, and the point-light frame target, a
// 1024² Cornell box with a 2048² shadow map, under 50 ms on llvmpipe.
#include <string>
#include <string_view>
#include <vector>

#include "bench/fill_floor.h"
#include "bench/run_stats.h"
#include "common/render/render_result.h"

namespace duo::bench {

struct RasterPassRow {
  std::string pass;           // the pass names summed, e.g. "shadow.ceiling", "ssao + ao_blur"
  std::string configuration;  // scene, size and settings, e.g. "point light, 2048² map, cornell-box 1024²"
  RunStats ms;                // milliseconds over the timed runs
};

struct RasterPassBench {
  std::string device;  // the GL renderer string
  std::string pass_clock;  // the clock the passes were timed by (raster.pass_clock metadata)
  int runs = 0;        // timed frames per configuration, after one untimed warm-up
  std::vector<RasterPassRow> rows;
  // Issue 9's target: cornell-box at 1024², shadow.resolution=2048.
  RunStats frame_ms;  // frame_ms() of each run
  RunStats total_ms;  // wall clock of each whole raster::render call
  static constexpr double kTargetMs = 50.0;
  bool meets_target() const { return frame_ms.median < kTargetMs; }

  // Issue 20's targets: scenes/cornell-box.json as it is (its area light,
  // shadowed by a cube map), 1024², shadow.resolution=2048.
  RunStats area_frame_ms;  // frame_ms() of each run
  RunStats area_total_ms;  // the whole raster::render call, as the CLI prints it
  std::vector<FillFloor> floors;  // the fill floor of each of its passes' shapes (bench/fill_floor.h)
  double floor_ms() const {
    double sum = 0.0;
    for (const FillFloor& f : floors) sum += f.ms.median;
    return sum;
  }
  static constexpr double kFloorFactor = 2.0;     // the frame within 2× its floor
  static constexpr double kWholeRenderMs = 250.0;  // the whole call under 250 ms
  bool frame_near_floor() const { return area_frame_ms.median <= kFloorFactor * floor_ms(); }
  bool whole_render_in_time() const { return area_total_ms.median < kWholeRenderMs; }
};

// What a frame costs: every pass but the one-off CPU preparation (lighting_setup,
// ao_setup, ...: programs built and warmed; a name ending in _setup with no
// light or mirror name after a dot) and the readback (a copy to the host, which
// an interactive frame would not make).
bool counts_in_frame(std::string_view pass_name);
double frame_ms(const std::vector<PassTime>& passes);  // the passes that count in it, summed

// Every configuration rendered once untimed (llvmpipe compiles shaders at the
// first draw), then `runs` times. `quick` leaves out the 4096² shadow maps.
// Scene paths are relative to the working directory (scenes/...).
RasterPassBench raster_pass_bench(int runs, bool quick);

}  // namespace duo::bench
