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
// the BVH has depth to traverse (FACTS.md §2's ceilings are for 0.26–4 M triangles).
Scene bench_scene(const std::string& path);

struct IntegratorThroughput {
  std::string pass;      // "primary visibility", "whitted", "ao", "pathtrace"
  RunStats mrays_per_s, msamples_per_s;
  std::string ceiling;   // the RayThroughput it is judged against (the targets)
  double ratio = 0.0;    // median rays/s over the ceiling's median
};

// `spp` samples per pixel for ao and pathtrace; `runs` repeats each.
std::vector<IntegratorThroughput> integrator_throughput(const Scene& scene, const std::vector<RayThroughput>& ceilings,
                                                        int spp, int runs);

struct TutorialComparison {
  int spp_low = 0, spp_high = 0, max_path_length = 0, pixels = 0;
  double ours_low_s = 0.0, ours_high_s = 0.0;          // whole renders at spp_low and spp_high
  double tutorial_low_s = 0.0, tutorial_high_s = 0.0;  // whole processes at spp_low and spp_high
  std::string command;                                 // the tutorial's, at spp_high

  // Samples per second of the extra (spp_high − spp_low) samples per pixel: fixed
  // costs (the tutorial's process start, OBJ parsing and image writing; both
  // BVH builds) cancel, leaving what each path tracer spends per sample.
  double ours_marginal() const { return double(spp_high - spp_low) * pixels / (ours_high_s - ours_low_s); }
  double tutorial_marginal() const {
    return double(spp_high - spp_low) * pixels / (tutorial_high_s - tutorial_low_s);
  }
};

// Same scene (spots made points: the tutorial knows no spots), size, spp and path
// length, Russian roulette off (the tutorial has none), each rendered at spp and
// 4·spp, timed whole: ours from the flattened scene to the image in memory, the
// tutorial's process. nullopt when embree-tools' `pathtracer` is absent.
std::optional<TutorialComparison> compare_with_tutorial(const Scene& scene, int spp, int max_path_length);

}  // namespace duo::bench
