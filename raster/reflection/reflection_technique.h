#pragma once
// A reflection technique (reflection.technique=<name>): what a mirror
// reflects, the reflection.* settings it reads (declared in
// reflection_options.cpp; another technique's, given, is refused), and the
// passes it runs into the frame's Reflection (raster/reflection/reflection_frame.h
// lists them). Each is one file in this folder, registered by one line in
// reflection_techniques.cpp.
#include <string>
#include <string_view>
#include <vector>

#include "common/scene/scene.h"
#include "raster/gl/debug.h"
#include "raster/gl/timer.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/reflection/mirror_geometry.h"
#include "raster/reflection/reflection_pass.h"
#include "raster/scene_gpu.h"

namespace duo::raster {

struct ReflectionOptions;

// What a technique's passes work with.
struct ReflectionFrame {
  const ReflectionPass& pass;
  gl::ErrorLog& errors;
  gl::PassTimer& timer;
  const ReflectionOptions& options;
  const Scene& scene;
  const GpuScene& gpu;
  const GBuffer& gbuffer;
  const std::vector<Mirror>& mirrors;  // at least one
};

struct ReflectionTechniqueType {
  std::string name = {};                   // reflection.technique=<name>
  std::string summary = {};                // one line: what it does, its source
  std::vector<std::string> settings = {};  // the reflection.* keys it reads besides reflection.technique
  bool needs_planar_mirror = false;        // refused for a scene without a planar mirror mesh
  void (*render)(const ReflectionFrame&, Reflection& out) = nullptr;  // its passes, timed, into `out`
};

// Every registered technique, in registration order; the first is the default.
const std::vector<ReflectionTechniqueType>& reflection_techniques();
// The technique named `name`, or nullptr.
const ReflectionTechniqueType* find_reflection_technique(std::string_view name);

}  // namespace duo::raster
