#include "raster/frame_passes.h"

#include <chrono>

#include "raster/passes/pass_scope.h"
#include "raster/passes/readback.h"
#include "raster/passes/shadow_pass.h"
#include "raster/reflection/reflection_pass.h"
#include "raster/shaders/raster_shared.h"

namespace duo::raster {
namespace {

using Clock = std::chrono::steady_clock;
using gl::ms_since;


// Planar projected shadows: no map, a mask per light at the G-buffer's size.
void planar_shadows(Frame& f) {
  const PlanarReceiver receiver = find_planar_receiver(f.scene, f.shadow_options.planar_receiver);
  const PlanarPass& planar = f.device.pass<PlanarPass>();
  run_pass(f.errors, f.timer, "planar_stencil",
           [&] { f.planar_masks = planar.prepare(f.gpu_scene, f.gbuffer, receiver, int(f.scene.lights.size())); });
  for (std::size_t i = 0; i < f.scene.lights.size(); ++i)
    run_pass(f.errors, f.timer, "planar." + f.scene.lights[i].name,
             [&] { planar.execute(f.gpu_scene, receiver, f.scene.lights[i], int(i), f.planar_masks); });
  f.extras.planar_masks = f.planar_masks.masks.get();
}

// A moment filter: moment maps instead of depth maps, for the 2D views only.
// The views are standard depth (ShadowOptions::read turns reversed_z off for
// moment filters), as moment_matrix expects.
void moment_shadows(Frame& f) {
  const ShadowOptions& o = f.shadow_options;
  require_moment_views(f.scene.lights, f.shadows.views, *o.filter);
  int layers = 0;
  for (const LightView& view : f.shadows.views) layers += view.kind == shared::DUO_SHADOW_2D ? 1 : 0;
  f.moment_maps = allocate_moment_maps(o.vsm, o.resolution, layers);
  const MomentPass& moments = f.device.pass<MomentPass>();
  run_setup(f, "moments_setup", [&] { moments.prepare_blur(o.vsm); });  // the blur's program, not in a blur pass
  for (std::size_t i = 0; i < f.scene.lights.size(); ++i) {
    const LightView& view = f.shadows.views[i];
    f.extras.moment_matrices.push_back(moment_matrix(view));
    if (view.kind != shared::DUO_SHADOW_2D) continue;  // no geometry: nothing would read the map
    const std::string& name = f.scene.lights[i].name;
    run_pass(f.errors, f.timer, "moments." + name,
             [&] { moments.render(f.gpu_scene, view, o.vsm, f.moment_maps, f.shadows.layers[i]); });
    run_pass(f.errors, f.timer, "moments_blur." + name, [&] { moments.blur(o.vsm, f.moment_maps, f.shadows.layers[i]); });
  }
  if (f.moment_maps.levels > 1)
    run_pass(f.errors, f.timer, "moments_mipmaps", [&] { moments.build_mipmaps(f.moment_maps); });
  f.extras.moments = &f.moment_maps;
}

// Depth maps: one pass per light with geometry, one per cascade of a cascaded directional light.
void depth_map_shadows(Frame& f) {
  const ShadowPass& pass = f.device.pass<ShadowPass>();
  for (std::size_t i = 0; i < f.scene.lights.size(); ++i) {
    if (f.shadows.views[i].kind == shared::DUO_SHADOW_NONE) continue;  // no geometry: nothing would read the map
    const std::string name = "shadow." + f.scene.lights[i].name;
    if (f.shadows.cascade_count(i) > 1) {
      for (int c = 0; c < f.shadows.cascade_count(i); ++c)
        run_pass(f.errors, f.timer, name + ".c" + std::to_string(c),
                 [&] { pass.execute(f.gpu_scene, f.shadow_options, f.shadows, i, c); });
      continue;
    }
    run_pass(f.errors, f.timer, name, [&] { pass.execute(f.gpu_scene, f.shadow_options, f.shadows, i); });
  }
}

void shadows(Frame& f) {
  f.errors.set_pass("shadow allocation");
  f.shadows = allocate_shadow_maps(f.scene.lights, f.bounds, f.shadow_options, &f.scene.camera);
  f.extras.materials = f.gpu_scene.material_buffer();
  if (f.shadow_options.technique == ShadowTechnique::Planar)
    planar_shadows(f);
  else if (f.shadow_options.moments())
    moment_shadows(f);
  else
    depth_map_shadows(f);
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
  std::vector<std::string> lit_from = {"gbuffer", "shadows"};
  if (f.ao_options.enabled()) lit_from.push_back("ambient_occlusion");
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
