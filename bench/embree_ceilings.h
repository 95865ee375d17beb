#pragma once
// Raw Embree throughput on a scene's own rays: the ceilings the project's passes
// are measured against in `duorender bench`. Calls Embree directly (no project
// wrapper, no shading), with the same 8×8-tile TBB loop, thread count and
// RTC_SCENE_FLAG_ROBUST the renderer uses, so a ratio to these figures is the
// project's overhead.
#include <string>
#include <vector>

#include "bench/run_stats.h"

#include "common/scene/scene.h"

namespace duo::bench {

struct RayThroughput {
  std::string name;     // e.g. "primary rtcIntersect1"
  RunStats mrays_per_s; // over the runs
};

// Primary rays through every pixel centre (rtcIntersect1, rtcIntersect8 packets of
// 4×2 pixels, rtcIntersect1M streams of one 8×8 tile), then from each primary hit
// one cosine-distributed incoherent ray (closest hit with rtcIntersect1, and
// occlusion with rtcOccluded1). `runs` repeats of each.
std::vector<RayThroughput> embree_ceilings(const Scene& scene, int runs);

}  // namespace duo::bench
