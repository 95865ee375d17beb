#include "raster/frame_passes.h"

#include <chrono>

#include "raster/passes/pass_scope.h"
#include "raster/passes/readback.h"
#include "raster/reflection/reflection_pass.h"
#include "raster/shaders/raster_shared.h"

namespace duo::raster {
namespace {

using Clock = std::chrono::steady_clock;
using gl::ms_since;

// The maps or masks of the chosen technique (raster/shadow/techniques/).
void shadows(Frame& f) {
  f.errors.set_pass("shadow allocation");
  f.shadows = allocate_shadow_maps(f.scene.lights, f.bounds, f.shadow_options, &f.scene.camera);
  f.extras.materials = f.gpu_scene.material_buffer();
  f.shadow_options.technique->render(f);
}

void lighting(Frame& f) {
  const LightingPass& pass = f.device.pass<LightingPass>();
  f.extras.ambient_occlusion = f.ambient_occlusion.get();  // 0 without an AO technique
  // The variant is built and drawn once into 1×1 targets first (compile,
  // link, first-draw code generation), timed on the CPU as its own entry, so
  // "lighting" measures the shading alone whichever variant runs.
  run_setup(f, "lighting_setup", [&] {
    pass.prepare(f.gbuffer, f.shadows, f.shadow_options, f.scene, f.extras);
    glFinish();
  });
  run_pass(f.errors, f.timer, "lighting",
           [&] { f.lighting = pass.execute(f.gbuffer, f.shadows, f.shadow_options, f.scene, f.extras); });
}

// With aa = 1 the G-buffer and lighting targets are the image; otherwise the
// resolve pass has filtered them down to it, so only the image is read back.
// Timed by the wall clock from the moment the GPU is idle, so it counts the
// copies and not the tail of the last pass.
void readback(Frame& f) {
  ImageTargets targets = f.aa > 1 ? image_targets(f.resolved) : image_targets(f.gbuffer, f.lighting);
  if (f.aa > 1) add_cascade_targets(targets, f.lighting, f.aa);
  targets.ambient_occlusion = f.ao_options.enabled();
  targets.reflection = f.reflection.radiance.get();
  targets.reflection_scale = f.aa;
  f.errors.set_pass("readback");
  glFinish();
  const Clock::time_point start = Clock::now();
  f.image = read_back(f.scene, targets);
  f.errors.check();
  f.timer.add("readback", ms_since(start));
}

}  // namespace

void run_setup(Frame& f, const std::string& name, const std::function<void()>& body) {
  f.errors.check();
  f.errors.set_pass(name);
  const Clock::time_point start = Clock::now();
  body();
  f.errors.check();
  f.timer.add(name, ms_since(start));
}

void add_frame_passes(FrameGraph& graph, Frame& f) {
  graph.add({"gbuffer", {"scene"}, {"gbuffer"}, [&f] {
               run_pass(f.errors, f.timer, "gbuffer", [&] {
                 f.gbuffer = f.device.pass<GBufferPass>().execute(f.gpu_scene, f.scene.camera, f.bounds,
                                                                   f.supersampling, f.camera_depth);
               });
             }});
  graph.add({"shadows", {"scene", "gbuffer"}, {"shadows"}, [&f] { shadows(f); }});
  if (f.ao_options.enabled()) f.ao_options.technique->add_passes(graph, f);  // writes ambient_occlusion
  // The reflection technique's radiance of each mirror pixel (raster/reflection/reflection_frame.h).
  graph.add({"reflection", {"gbuffer"}, {"reflection"}, [&f] {
               f.reflection = render_reflections(f.device.pass<ReflectionPass>(), f.errors, f.timer,
                                                 f.reflection_options, f.scene, f.gpu_scene, f.gbuffer, f.mirrors);
               f.extras.reflection = f.reflection.radiance.get();
             }});
  // A mirror's radiance is read (by the lighting pass, and into the
  // reflection channels) only where the scene has a mirror; else the
  // reflection pass is culled.
  f.mirrors = scene_mirrors(f.scene);
  const bool mirrors = !f.mirrors.empty();
  // The environment's image-based lighting, for metallic-roughness surfaces only.
  graph.add({"ibl", {"scene"}, {"ibl"}, [&f] { f.ibl_options.technique->prepare(f); }});
  std::vector<std::string> lit_from = {"gbuffer", "shadows"};
  if (f.ao_options.enabled()) lit_from.push_back("ambient_occlusion");
  if (f.scene.has_material(MaterialType::MetallicRoughness)) lit_from.push_back("ibl");
  if (mirrors) lit_from.push_back("reflection");
  graph.add({"lighting", lit_from, {"lighting"}, [&f] { lighting(f); }});
  if (f.aa > 1)
    graph.add({"resolve", {"gbuffer", "lighting"}, {"resolved"}, [&f] {
                 run_pass(f.errors, f.timer, "resolve",
                          [&] { f.resolved = f.device.pass<ResolvePass>().execute(f.gbuffer, f.lighting, f.aa); });
               }});
  std::vector<std::string> read_back_from = {f.aa > 1 ? "resolved" : "lighting"};
  if (mirrors) read_back_from.push_back("reflection");
  graph.add({"readback", read_back_from, {"image"}, [&f] { readback(f); }});
}

}  // namespace duo::raster
