// The rasterizer's frame: validate, upload, then the passes in order,
//   gbuffer → shadow.<light> (one per light, only when there is geometry; with
//   cascades shadow.<light>.c<k> per cascade of a directional light)
//   → ao_bake_setup, ao_bake, ao_bake_dilate, ao_apply (ao.technique=baked: raster/ao/baked_ao.h)
//     or ao_setup, ssao | gtao, ao_blur (ao.technique=ssao | gtao: raster/ao/screen_space_ao_pass.h)
//   → the reflection passes (a mirror in the scene: raster/reflection/reflection_frame.h)
//   → lighting_setup (CPU: the variant built and warmed) → lighting
//   → resolve (only with aa > 1 or msaa = 4) → readback,
// each timed and with its GL errors attributed to it.
#include "raster/raster_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "common/scene/mesh_check.h"
#include "common/scene/translate.h"
#include "common/shading/shading.h"
#include "common/util/error.h"
#include "common/util/resource_limits.h"
#include "raster/ao/ao_options.h"
#include "raster/gl/framebuffer.h"
#include "raster/gl/target_cache.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/passes/pass_scope.h"
#include "raster/passes/readback.h"
#include "raster/passes/resolve_pass.h"
#include "raster/reflection/reflection_frame.h"
#include "raster/shaders/raster_shared.h"
#include "raster/render_device.h"
#include "raster/scene_gpu.h"
#include "raster/shadow/shadow_presets.h"
#include "raster/supersampling_options.h"

namespace duo::raster {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void validate(const Scene& scene) {
  const std::string where = scene.source.empty() ? std::string("scene") : scene.source.string();
  if (scene.camera.width <= 0 || scene.camera.height <= 0)
    throw InputError(where + ": camera size " + std::to_string(scene.camera.width) + "x" +
                     std::to_string(scene.camera.height) + " is not positive");
  if (scene.lights.size() > std::size_t(shading::DUO_MAX_LIGHTS))
    throw InputError(where + ": " + std::to_string(scene.lights.size()) + " lights; the rasterizer takes at most " +
                     std::to_string(shading::DUO_MAX_LIGHTS));
  std::set<std::string> names;
  for (const Light& light : scene.lights)
    if (!names.insert(light.name).second)
      throw InputError(where + ": two lights are called '" + light.name + "' (visibility channels need unique names)");
  validate_meshes(scene);
}

// The frame's memory, estimated before anything is allocated: the G-buffer
// (four targets of at most 16 bytes a sample, four samples with msaa) with the
// lighting and resolve targets, the shadow maps (six faces for a cube, a map
// per cascade), vertex and index buffers, and the image read back.
void require_frame_memory(const Scene& scene, const ShadowOptions& shadow, const SupersamplingOptions& supersampling) {
  const std::uint64_t width = std::uint64_t(scene.camera.width), height = std::uint64_t(scene.camera.height);
  const auto aa = std::uint64_t(supersampling.block());
  const std::uint64_t samples = width * height * aa * aa * (supersampling.msaa > 1 ? 2 : 1);
  const std::uint64_t map = std::uint64_t(shadow.resolution) * std::uint64_t(shadow.resolution) * 4;
  std::uint64_t maps = 0;
  for (const Light& light : scene.lights)
    maps += map * std::uint64_t(light.type == LightType::Point ? 6 : std::max(1, shadow.cascades.count));
  require_triangles("raster: the scene", scene.triangle_count());
  require_memory("raster: a " + std::to_string(width) + "x" + std::to_string(height) + " frame (aa " +
                     std::to_string(aa) + ") with " + std::to_string(scene.lights.size()) + " shadow map(s) of " +
                     std::to_string(shadow.resolution) + "²",
                 samples * 16 * 10 + maps + scene.triangle_count() * 3 * 36 + width * height * 4 * 32);
}

}  // namespace

RenderResult render(const Scene& world_scene, Settings& settings) {
  const Clock::time_point start = Clock::now();
  // Settings and scene first: bad input is reported before any GL work.
  const ShadowOptions shadow_options = ShadowOptions::read(settings);
  const SupersamplingOptions supersampling = SupersamplingOptions::read(settings);
  const AoOptions ao_options = AoOptions::read(settings);
  const ReflectionOptions reflection_options = ReflectionOptions::read(settings);
  const CameraDepth camera_depth = CameraDepth::read(settings);
  // [raster.camera_relative] true: every pass works in the camera-relative
  // frame below; false: in world coordinates, for comparison.
  const bool camera_relative = settings.get<bool>("raster.camera_relative", true);
  // [raster.pass_clock] wall (default) | gpu_query: how each pass is timed
  // (raster/gl/timer.h). Wall time closed by glFinish includes the work on
  // every driver; GL timer queries miss llvmpipe's rasterization.
  const std::string clock_name = settings.get<std::string>("raster.pass_clock", "wall");
  if (clock_name != "wall" && clock_name != "gpu_query")
    throw InputError("--set raster.pass_clock=" + clock_name + ": expected wall or gpu_query");
  const gl::PassClock pass_clock = clock_name == "wall" ? gl::PassClock::Wall : gl::PassClock::GpuQuery;
  // Samples per pixel side of the frame after the G-buffer: aa, or 2 for msaa = 4.
  const int aa = supersampling.block();
  settings.require_all_used();  // a key no raster technique read is a typo
  validate(world_scene);
  // The camera-relative frame (common/scene/translate.h): the scene translated
  // in double and rounded once, before anything becomes a float on the GPU.
  // Nothing read back is a position (depth is a distance to the camera);
  // exported AO points get the origin added back.
  const CameraRelativeScene frame(world_scene, camera_relative);
  const Scene& scene = frame.scene();
  const glm::dvec3 world_origin = frame.origin();

  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  gl::ErrorLog& errors = device.errors();
  gl::require_render_target_size("camera size", scene.camera.width, scene.camera.height);
  if (aa > 1)  // the size passed the check above, so aa (≤ 64) times it cannot overflow
    gl::require_render_target_size("--set aa=" + std::to_string(aa) + ": the camera size " +
                                       std::to_string(scene.camera.width) + "x" + std::to_string(scene.camera.height) +
                                       " × " + std::to_string(aa) + " =",
                                   aa * scene.camera.width, aa * scene.camera.height);
  // Before any GL allocation, and after the GL size limits (whose message is the more specific).
  require_frame_memory(scene, shadow_options, supersampling);
  gl::target_cache::begin_frame();  // the previous frame's targets are taken back by this one
  errors.check();  // an error left from before this frame is reported under its own pass's name
  errors.set_pass("upload");  // checked when the first pass starts, as each setup step is
  const GpuScene gpu_scene(scene);
  const Bounds3 bounds = scene.bounds();

  gl::PassTimer timer(pass_clock);
  GBuffer gbuffer;
  run_pass(errors, timer, "gbuffer",
           [&] { gbuffer = device.gbuffer_pass().execute(gpu_scene, scene.camera, bounds, supersampling, camera_depth); });

  errors.set_pass("shadow allocation");
  ShadowMaps shadows = allocate_shadow_maps(scene.lights, bounds, shadow_options, &scene.camera);
  LightingExtras extras;
  extras.materials = gpu_scene.material_buffer();
  MomentMaps moment_maps;
  PlanarMasks planar_masks;
  if (shadow_options.technique == ShadowTechnique::Planar) {
    // Planar projected shadows: no map, a mask per light at the G-buffer's size.
    const PlanarReceiver receiver = find_planar_receiver(scene, shadow_options.planar_receiver);
    const PlanarPass& planar = device.planar_pass();
    run_pass(errors, timer, "planar_stencil", [&] {
      planar_masks = planar.prepare(gpu_scene, gbuffer, receiver, int(scene.lights.size()));
    });
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
      run_pass(errors, timer, "planar." + scene.lights[i].name,
               [&] { planar.execute(gpu_scene, receiver, scene.lights[i], int(i), planar_masks); });
    extras.planar_masks = planar_masks.masks.get();
  } else if (shadow_options.moments()) {
    // VSM/EVSM: moment maps instead of depth maps, for the 2D views only.
    // The views are standard depth (ShadowOptions::read turns reversed_z
    // off for moment filters), as moment_matrix expects.
    require_moment_views(scene.lights, shadows.views, *shadow_options.filter);
    int layers = 0;
    for (const LightView& view : shadows.views) layers += view.kind == shared::DUO_SHADOW_2D ? 1 : 0;
    moment_maps = allocate_moment_maps(shadow_options.vsm, shadow_options.resolution, layers);
    const MomentPass& moments = device.moment_pass();
    // The blur's program is built here, timed on the CPU as its own entry, not in a blur pass.
    errors.check();
    errors.set_pass("moments_setup");
    const Clock::time_point moments_setup = Clock::now();
    moments.prepare_blur(shadow_options.vsm);
    errors.check();
    timer.add("moments_setup", ms_since(moments_setup));
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      const LightView& view = shadows.views[i];
      extras.moment_matrices.push_back(moment_matrix(view));
      if (view.kind != shared::DUO_SHADOW_2D) continue;  // no geometry: nothing would read the map
      const std::string& name = scene.lights[i].name;
      run_pass(errors, timer, "moments." + name,
               [&] { moments.render(gpu_scene, view, shadow_options.vsm, moment_maps, shadows.layers[i]); });
      run_pass(errors, timer, "moments_blur." + name,
               [&] { moments.blur(shadow_options.vsm, moment_maps, shadows.layers[i]); });
    }
    if (moment_maps.levels > 1)
      run_pass(errors, timer, "moments_mipmaps", [&] { moments.build_mipmaps(moment_maps); });
    extras.moments = &moment_maps;
  } else {
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      if (shadows.views[i].kind == shared::DUO_SHADOW_NONE) continue;  // no geometry: nothing would read the map
      if (shadows.cascade_count(i) > 1) {  // a cascaded directional light: one timed pass per cascade
        for (int c = 0; c < shadows.cascade_count(i); ++c)
          run_pass(errors, timer, "shadow." + scene.lights[i].name + ".c" + std::to_string(c),
                   [&] { device.shadow_pass().execute(gpu_scene, shadow_options, shadows, i, c); });
        continue;
      }
      run_pass(errors, timer, "shadow." + scene.lights[i].name,
               [&] { device.shadow_pass().execute(gpu_scene, shadow_options, shadows, i); });
    }
  }

  // Ambient occlusion (ao.technique): each technique's passes fill one
  // R32F texture at the G-buffer's size, read by the lighting pass.
  gl::Texture ambient_occlusion;
  switch (ao_options.technique) {
    case AoTechnique::None: break;
    case AoTechnique::Baked: {  // raster/ao/baked_ao.h: ao_bake_* (the bake) and ao_apply (the frame)
      errors.check();
      errors.set_pass("ao_bake_setup");  // the programs are built on first use, outside the timed passes
      const BakedAoPass& baked = device.baked_ao_pass();
      ambient_occlusion = baked.render(errors, timer, scene, gbuffer, bounds, ao_options.baked, world_origin);
      break;
    }
    case AoTechnique::Ssao:          // raster/ao/screen_space_ao.h
    case AoTechnique::Gtao: {
      // Programs built (first use) and warmed up outside the timed passes, timed as ao_setup.
      errors.check();
      errors.set_pass("ao_setup");
      const Clock::time_point ao_setup = Clock::now();
      const ScreenSpaceAoPass& ao_pass = device.screen_space_ao_pass();
      ao_pass.warm_up(gbuffer, scene.camera, ao_options.screen_space);
      errors.check();
      timer.add("ao_setup", ms_since(ao_setup));
      ambient_occlusion = ao_pass.render(errors, timer, gbuffer, scene.camera, ao_options.screen_space);
      break;
    }
  }
  extras.ambient_occlusion = ambient_occlusion.get();

  // Mirrors (reflection.technique): the radiance each mirror pixel sends back, read by the lighting pass.
  Reflection reflection;
  if (!scene_mirrors(scene).empty())
    reflection = render_reflections(device.reflection_pass(), errors, timer, reflection_options, scene, gpu_scene,
                                    gbuffer);
  extras.reflection = reflection.radiance.get();

  // The lighting variant is built and drawn once into 1×1 targets first
  // (compile, link, first-draw code generation), timed on the CPU as its own
  // entry, so "lighting" measures the shading alone whichever variant runs.
  errors.check();
  errors.set_pass("lighting_setup");
  const Clock::time_point lighting_setup = Clock::now();
  device.lighting_pass().prepare(gbuffer, shadows, shadow_options, scene, extras);
  glFinish();
  errors.check();
  timer.add("lighting_setup", ms_since(lighting_setup));

  Lighting lighting;
  run_pass(errors, timer, "lighting",
           [&] { lighting = device.lighting_pass().execute(gbuffer, shadows, shadow_options, scene, extras); });

  // With aa = 1 the G-buffer and lighting targets are the image; otherwise
  // the resolve pass filters them down to it, so only the image is read back.
  Resolved resolved;
  if (aa > 1)
    run_pass(errors, timer, "resolve", [&] { resolved = device.resolve_pass().execute(gbuffer, lighting, aa); });
  ImageTargets targets = aa > 1 ? image_targets(resolved) : image_targets(gbuffer, lighting);
  if (aa > 1) add_cascade_targets(targets, lighting, aa);
  targets.ambient_occlusion = ao_options.enabled();
  targets.reflection = reflection.radiance.get();
  targets.reflection_scale = aa;

  // Readback is timed by the wall clock from the moment the GPU is idle, so
  // it counts the copies and not the tail of the last pass.
  errors.set_pass("readback");
  glFinish();
  const Clock::time_point readback_start = Clock::now();
  RenderResult result;
  result.image = read_back(scene, targets);
  errors.check();
  timer.add("readback", ms_since(readback_start));

  result.passes = timer.results();
  result.device = device.context().renderer();
  result.image.metadata["raster.shadow"] = shadow_options.to_string();
  if (const ShadowPreset* preset = find_shadow_preset(shadow_options.preset))
    result.image.metadata["raster.shadow_preset"] = std::string(preset->note);
  result.image.metadata["raster.aa"] = supersampling.to_string();
  result.image.metadata["raster.depth"] = camera_depth.to_string();
  result.image.metadata["raster.degenerate_triangles"] = std::to_string(gpu_scene.zero_area_triangles());
  if (!gbuffer.sample_positions.empty()) result.image.metadata["raster.msaa_positions"] = gbuffer.sample_positions;
  if (ao_options.enabled()) result.image.metadata["raster.ao"] = ao_options.to_string();
  if (reflection.radiance) result.image.metadata["raster.reflection"] = reflection_options.to_string();
  result.image.metadata["raster.device"] = result.device;
  result.image.metadata["raster.pass_clock"] = gl::pass_clock_name(pass_clock);
  result.total_ms = ms_since(start);
  return result;
}

}  // namespace duo::raster
