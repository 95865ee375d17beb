#pragma once
// Raw Embree throughput on a scene's own rays: the ceilings the project's passes
// are measured against in `duorender bench`. Calls Embree directly (no project
// wrapper, no shading), with the same 8×8-tile TBB loop, thread count and
// RTC_SCENE_FLAG_ROBUST the renderer uses, so a ratio to these figures is the
// project's overhead.
#include <functional>
#include <string>
#include <vector>

#include "bench/run_stats.h"

#include "common/scene/scene.h"

namespace duo::bench {

struct RayThroughput {
  std::string name;          // e.g. "primary rtcIntersect1"
  RunStats mrays_per_s;      // over the runs
  std::vector<double> runs;  // Mrays/s of each run, in round order, by the wall clock
  // Mrays/s of each run by the tiles' summed thread time divided by the
  // thread count: the clock the ray tracer's primary-visibility stage reports
  // (raytrace.primary_visibility_thread_ms), so that stage is compared on one
  // clock. Under contention it runs above the wall-clock rate.
  std::vector<double> thread_clock_runs;
};

// Primary rays through every pixel centre (rtcIntersect1, rtcIntersect8 packets of
// 4×2 pixels, rtcIntersect16 packets of 4×4, and one 8×8 tile as an rtcIntersect1M
// stream and as an rtcIntersectNp structure-of-arrays stream), then from each primary hit
// one cosine-distributed incoherent ray (closest hit with rtcIntersect1, and
// occlusion with rtcOccluded1). `runs` repeats of each (kShortRuns at least for the
// primary cases, which last milliseconds), in rounds: round r times each case once,
// then calls after_round(r), so what runs there is timed interleaved with the
// ceilings and slow drift in the machine's speed hits both alike.
std::vector<RayThroughput> embree_ceilings(const Scene& scene, int runs,
                                           const std::function<void(int round)>& after_round = {});

}  // namespace duo::bench
