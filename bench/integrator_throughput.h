#pragma once
// The ray tracer's integrators on the bench scene, in rays/s and samples/s over
// their trace pass, each against the raw Embree ceiling it is judged by; and the
// path tracer against Embree's own tutorial path tracer.
#include <optional>
#include <string>
#include <vector>

#include "bench/embree_ceilings.h"
#include "bench/run_stats.h"
#include "common/scene/scene.h"

namespace duo::bench {

// The scene file plus an 81,920-triangle sphere in the middle of its bounds, so
// the BVH has depth to traverse (the raw ceilings this machine gives hold from 0.26 to 4 M triangles).
Scene bench_scene(const std::string& path);

struct IntegratorThroughput {
  std::string pass;      // "primary visibility", "whitted", "ao", "pathtrace"
  RunStats mrays_per_s, msamples_per_s;
  std::string ceiling;   // the RayThroughput it is judged against (the targets)
  double ratio = 0.0;    // median over rounds of this pass's run over the ceiling's run in the same round
};

struct RayBench {
  std::vector<RayThroughput> ceilings;
  std::vector<IntegratorThroughput> passes;
};

// The Embree ceilings, and the integrators' passes timed between their rounds
// (embree_ceilings' after_round), so each ratio compares runs made seconds apart.
// `spp` samples per pixel for ao and pathtrace; `runs` repeats each.
RayBench ray_bench(const Scene& scene, int spp, int runs);

// Marginal samples per second: the extra (spp_high − spp_low) samples per pixel
// over the extra time, so fixed costs (the tutorial's process start, OBJ parsing
// and image writing; both BVH builds) cancel, leaving what each path tracer
// spends per sample.
struct TutorialComparison {
  int spp_low = 0, spp_high = 0, max_path_length = 0, repeats = 0;
  RunStats ours_msamples_per_s, tutorial_msamples_per_s;  // marginal, over the repeats
  RunStats ratio;  // ours over the tutorial's, per repeat: each repeat times both back to back
  double ours_high_s = 0.0, tutorial_high_s = 0.0;  // the last repeat's whole runs at spp_high
  std::string command;                              // the tutorial's, at spp_high
};

// Same scene (spots made points: the tutorial knows no spots), size, spp and path
// length, Russian roulette off (the tutorial has none), each rendered at spp and
// 4·spp, timed whole: ours from the flattened scene to the image in memory, the
// tutorial's process. The four runs of a repeat are interleaved (tutorial, ours,
// tutorial, ours) so drift in the machine's speed hits both alike. nullopt when
// embree-tools' `pathtracer` is absent.
std::optional<TutorialComparison> compare_with_tutorial(const Scene& scene, int spp, int max_path_length, int repeats);

}  // namespace duo::bench
