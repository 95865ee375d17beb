#pragma once
// The fill floor of a frame: what its passes' render targets cost to clear
// and cover once with the cheapest possible shading (a constant written to
// every attachment, depth tested and written), timed by the wall clock from
// one glFinish to the next. A pass cannot cost less than its targets' floor
// on a driver, so a frame's cost over its floor is what its shading adds
// (issue 20: the Cornell frame within 2× its floor).
#include <string>
#include <vector>

#include "bench/run_stats.h"
#include "raster/gl/gl.h"

namespace duo::bench {

// A pass's render targets: `layers` views drawn one after another (6 for a
// cube map), each width × height with these colour formats and an optional
// depth format (0: none).
struct PassShape {
  std::string name;
  int width = 0, height = 0, layers = 1;
  std::vector<GLenum> colors;
  GLenum depth = 0;
};

struct FillFloor {
  std::string pass;
  RunStats ms;
};

// The Cornell box frame's shapes at width × height with one map_size² cube
// shadow map for its one (area) light: the G-buffer's attachments
// (raster::gbuffer_formats), the shadow cube's six depth faces, and the
// lighting pass's beauty and visibility targets.
std::vector<PassShape> cornell_frame_shapes(int width, int height, int map_size);

// Each shape's floor, `runs` timed fills after one untimed one.
std::vector<FillFloor> fill_floors(const std::vector<PassShape>& shapes, int runs);

}  // namespace duo::bench
