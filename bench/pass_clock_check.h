#pragma once
// Whether a pass clock (raster/gl/timer.h) measures the work: a fill pass of
// known cost (a full-screen triangle over four RGBA32F targets at 1024², each
// fragment a 64-step loop, so the rasterization and shading are the whole
// cost) is timed by the clock, and by the wall clock around it from one
// glFinish to the next. A clock is trusted when it registers at least 80 % of
// that wall time (issue 20); llvmpipe's GL timer queries register ~1 %.
#include <string>
#include <vector>

#include "bench/run_stats.h"

namespace duo::bench {

struct PassClockCheck {
  std::string clock;     // "wall" or "gpu_query"
  RunStats reported_ms;  // what the clock says the pass took
  RunStats wall_ms;      // glFinish to glFinish around the same pass
  double ratio = 0.0;    // median reported / median wall
  static constexpr double kTrustedRatio = 0.8;
  bool trusted() const { return ratio >= kTrustedRatio; }
};

// Both clocks, `runs` timed passes each after one untimed warm-up.
std::vector<PassClockCheck> check_pass_clocks(int runs);

}  // namespace duo::bench
