// The rasterizer's frame: read the settings, validate, upload, then build
// the frame graph from the chosen techniques (raster/frame_passes.h), cull
// what nothing reads, and run it. Its timed entries, in order:
//   gbuffer → shadow.<light> (one per light, only when there is geometry; with
//   cascades shadow.<light>.c<k> per cascade of a directional light)
//   → ao_bake_setup, ao_bake, ao_bake_dilate, ao_apply (ao.technique=baked: raster/ao/baked_ao.h)
//     or ao_setup, ssao | gtao, ao_blur (ao.technique=ssao | gtao: raster/ao/screen_space_ao_pass.h)
//   → the reflection passes (a mirror in the scene: raster/reflection/reflection_frame.h)
//   → lighting_setup (CPU: the variant built and warmed) → lighting
//   → resolve (only with aa > 1 or msaa = 4) → readback,
// each with its GL errors attributed to it.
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
#include "raster/frame_graph.h"
#include "raster/frame_passes.h"
#include "raster/ibl/ibl_options.h"
#include "raster/gl/framebuffer.h"
#include "raster/gl/target_cache.h"
#include "raster/shadow/shadow_presets.h"
#include "raster/uploaded_scene.h"

namespace duo::raster {
namespace {

using Clock = std::chrono::steady_clock;
using gl::ms_since;
using Type = SettingSpec::Type;

const SettingSpec kCameraRelative{.key = "raster.camera_relative", .type = Type::Flag, .fallback = true,
                                  .doc = "every pass in the camera-relative frame; false: world coordinates"};
// Wall time closed by glFinish includes the work on every driver; GL timer
// queries miss llvmpipe's rasterization (raster/gl/timer.h).
const SettingSpec kPassClock{.key = "raster.pass_clock", .type = Type::Name, .fallback = "wall",
                             .names = {"wall", "gpu_query"}, .doc = "how each pass is timed"};

// Texture maps are mipmapped as their samplers ask; where they are, an
// anisotropic footprint takes up to this many probes (EXT_texture_filter_anisotropic,
// GL 4.6 §8.14.3), clamped to the driver's most.
const SettingSpec kAnisotropy{.key = "texture.anisotropy", .type = Type::Real, .fallback = 16.0, .lo = 1.0, .hi = 16.0,
                              .doc = "most probes of an anisotropic texture lookup (1: isotropic trilinear)"};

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

std::vector<SettingSpec> frame_settings() { return {kCameraRelative, kPassClock, kAnisotropy}; }

RenderResult render(const Scene& world_scene, Settings& settings) {
  const Clock::time_point start = Clock::now();
  // Settings and scene first: bad input is reported before any GL work.
  const ShadowOptions shadow_options = ShadowOptions::read(settings);
  const SupersamplingOptions supersampling = SupersamplingOptions::read(settings);
  const AoOptions ao_options = AoOptions::read(settings);
  const ReflectionOptions reflection_options = ReflectionOptions::read(settings);
  const IblOptions ibl_options = IblOptions::read(settings);
  const CameraDepth camera_depth = CameraDepth::read(settings);
  const bool camera_relative = read_setting(settings, kCameraRelative).get<bool>();
  const auto anisotropy = read_setting(settings, kAnisotropy).get<float>();
  const gl::PassClock pass_clock =
      read_setting(settings, kPassClock).get<std::string>() == "wall" ? gl::PassClock::Wall : gl::PassClock::GpuQuery;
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
  bool upload_reused = false;  // the last frame's buffers serve this one's meshes and materials
  const GpuScene& gpu_scene = device.kept<UploadedScene>().get(scene, anisotropy, upload_reused);
  const Bounds3 bounds = scene.bounds();

  gl::PassTimer timer(pass_clock);
  Frame frame_state{.scene = scene,
                    .gpu_scene = gpu_scene,
                    .bounds = bounds,
                    .shadow_options = shadow_options,
                    .supersampling = supersampling,
                    .ao_options = ao_options,
                    .reflection_options = reflection_options,
                    .ibl_options = ibl_options,
                    .camera_depth = camera_depth,
                    .world_origin = world_origin,
                    .aa = aa,
                    .device = device,
                    .errors = errors,
                    .timer = timer};
  FrameGraph graph;
  add_frame_passes(graph, frame_state);
  graph.execute({"image"});
  const GBuffer& gbuffer = frame_state.gbuffer;
  const Reflection& reflection = frame_state.reflection;

  RenderResult result;
  result.image = std::move(frame_state.image);
  result.passes = timer.results();
  result.device = device.context().renderer();
  result.image.metadata["raster.shadow"] = shadow_options.to_string();
  if (const ShadowPreset* preset = find_shadow_preset(shadow_options.preset))
    result.image.metadata["raster.shadow_preset"] = std::string(preset->note);
  result.image.metadata["raster.aa"] = supersampling.to_string();
  result.image.metadata["raster.depth"] = camera_depth.to_string();
  result.image.metadata["raster.upload"] = upload_reused ? "reused" : "uploaded";
  result.image.metadata["raster.degenerate_triangles"] = std::to_string(gpu_scene.zero_area_triangles());
  if (!gbuffer.sample_positions.empty()) result.image.metadata["raster.msaa_positions"] = gbuffer.sample_positions;
  if (ao_options.enabled()) result.image.metadata["raster.ao"] = ao_options.to_string();
  if (reflection.radiance) result.image.metadata["raster.reflection"] = reflection_options.to_string();
  if (scene.has_material(MaterialType::MetallicRoughness))  // the frames whose ibl pass ran
    result.image.metadata["raster.ibl"] = ibl_options.to_string();
  if (gpu_scene.maps().any())
    result.image.metadata["raster.textures"] = "mipmapped as each sampler asks, anisotropy " +
                                               std::to_string(int(gpu_scene.maps().anisotropy()));
  result.image.metadata["raster.device"] = result.device;
  result.image.metadata["raster.pass_clock"] = gl::pass_clock_name(pass_clock);
  result.total_ms = ms_since(start);
  return result;
}

}  // namespace duo::raster
