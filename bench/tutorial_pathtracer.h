#pragma once
// Embree's own tutorial path tracer (Debian embree-tools, `pathtracer`) on the
// same scene, resolution, spp and maximum path length as the project's path
// tracer, timed as a whole process (Embree's tutorials/pathtracer: NEE
// without MIS, no Russian roulette).
#include <filesystem>
#include <optional>
#include <string>

#include "common/scene/scene.h"

namespace duo::bench {

struct ProcessTiming {
  std::string command;
  double seconds = 0.0;  // wall-clock, whole process (load, BVH build, render, write)
};

// Writes the scene as OBJ + MTL (diffuse albedo as Kd, emitters as Ke) into
// `dir`; point and spot lights become --pointlight arguments, directional lights
// --directionallight. Returns nullopt when `pathtracer` is not on PATH.
std::optional<ProcessTiming> time_embree_tutorial(const Scene& scene, int spp, int max_path_length, int threads,
                                                  const std::filesystem::path& dir);

}  // namespace duo::bench
