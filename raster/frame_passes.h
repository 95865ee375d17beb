#pragma once
// The rasterizer's frame as graph passes (raster/frame_graph.h): what each
// technique adds, the resources it reads and writes by name, and the state
// those names stand for. Each pass times its own steps (one entry per light,
// cascade or technique stage) and attributes its GL errors to them.
//   gbuffer            reads scene                              writes gbuffer
//   shadows            reads scene, gbuffer (planar)            writes shadows
//   ambient_occlusion  reads gbuffer                            writes ambient_occlusion
//   reflection         reads gbuffer                            writes reflection
//   ibl                reads scene (metallic-roughness frames)  writes ibl
//   lighting           reads gbuffer, shadows, and the two above where the frame uses them
//                                                               writes lighting
//   resolve            reads gbuffer, lighting (aa > 1)         writes resolved
//   readback           reads lighting or resolved               writes image
#include <functional>
#include <string>

#include <glm/glm.hpp>

#include "common/image/image.h"
#include "common/scene/scene.h"
#include "raster/ao/ao_options.h"
#include "raster/camera_depth.h"
#include "raster/frame_graph.h"
#include "raster/gl/debug.h"
#include "raster/gl/timer.h"
#include "raster/ibl/ibl_options.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/passes/lighting_pass.h"
#include "raster/passes/moment_pass.h"
#include "raster/passes/planar_pass.h"
#include "raster/passes/resolve_pass.h"
#include "raster/reflection/mirror_geometry.h"
#include "raster/reflection/reflection_frame.h"
#include "raster/reflection/reflection_options.h"
#include "raster/render_device.h"
#include "raster/scene_gpu.h"
#include "raster/shadow/shadow_options.h"
#include "raster/supersampling_options.h"

namespace duo::raster {

struct Frame {
  // What the frame is of, read before any pass.
  const Scene& scene;  // in the camera-relative frame
  const GpuScene& gpu_scene;
  Bounds3 bounds;
  const ShadowOptions& shadow_options;
  const SupersamplingOptions& supersampling;
  const AoOptions& ao_options;
  const ReflectionOptions& reflection_options;
  const IblOptions& ibl_options;
  const CameraDepth& camera_depth;
  glm::dvec3 world_origin;  // added back to exported AO points
  int aa;                   // samples per pixel side after the G-buffer
  std::vector<Mirror> mirrors = {};  // scene_mirrors(scene), found once by add_frame_passes
  RenderDevice& device;
  gl::ErrorLog& errors;
  gl::PassTimer& timer;

  // The resources, by their names in the graph.
  GBuffer gbuffer = {};                // gbuffer
  ShadowMaps shadows = {};             // shadows: the maps (or, planar, only their views) …
  MomentMaps moment_maps = {};         // … a moment filter's maps …
  PlanarMasks planar_masks = {};       // … or the planar technique's masks …
  gl::Texture lightmap_masks = {};     // … or the lightmap technique's (layer i: light i's baked visibility)
  LightingExtras extras = {};          // what the lighting pass reads besides the G-buffer and maps
  gl::Texture ambient_occlusion = {};  // ambient_occlusion
  gl::Texture ibl_cube = {};           // ibl: the split-sum's prefiltered environment (extras.ibl reads it)
  Reflection reflection = {};          // reflection
  Lighting lighting = {};              // lighting
  Resolved resolved = {};              // resolved
  Image image = {};                    // image
};

// A setup step timed on the CPU as its own entry (program builds, warm-up
// draws), not inside a pass, its GL errors attributed to it.
void run_setup(Frame& frame, const std::string& name, const std::function<void()>& body);

// Adds the frame's passes in order; the graph culls what nothing reads.
void add_frame_passes(FrameGraph& graph, Frame& frame);

}  // namespace duo::raster
