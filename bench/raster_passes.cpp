#include "bench/raster_passes.h"

#include <functional>
#include <string_view>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "common/scene/area_light.h"
#include "common/scene/scene_loader.h"
#include "common/util/settings.h"
#include "raster/raster_renderer.h"

namespace duo::bench {
namespace {

using PassFilter = std::function<bool(std::string_view name)>;

PassFilter named(std::string_view wanted) {
  return [wanted](std::string_view name) { return name == wanted; };
}
PassFilter named_either(std::string_view a, std::string_view b) {
  return [a, b](std::string_view name) { return name == a || name == b; };
}
// Per-mirror passes carry the mirror's name after a dot ("reflection_capture.mirror").
PassFilter named_or_dotted(std::string_view stem) {
  return [stem](std::string_view name) {
    return name == stem || (name.size() > stem.size() && name.starts_with(stem) && name[stem.size()] == '.');
  };
}

// The timed runs of one configuration: each run's passes and wall clock.
struct Frames {
  std::vector<std::vector<PassTime>> passes;
  std::vector<double> total_ms;
  std::string device, pass_clock;

  RunStats ms(const PassFilter& counts, double divisor = 1.0) const {
    std::vector<double> runs;
    for (const std::vector<PassTime>& frame : passes) {
      double sum = 0.0;
      for (const PassTime& p : frame)
        if (counts(p.name)) sum += p.ms;
      runs.push_back(sum / divisor);
    }
    return run_stats(std::move(runs));
  }
};

// One untimed render first: llvmpipe compiles each shader variant at its first
// draw, and that belongs to no frame. Settings are rebuilt per render, since
// raster::render marks what it reads.
Frames render_frames(const Scene& scene, const nlohmann::json& settings, int runs) {
  Frames out;
  for (int r = 0; r <= runs; ++r) {
    Settings s;
    for (const auto& [key, value] : settings.items()) s.set(key, value);
    RenderResult result = raster::render(scene, s);
    out.device = result.device;
    out.pass_clock = result.image.metadata["raster.pass_clock"];
    if (r == 0) continue;
    out.passes.push_back(std::move(result.passes));
    out.total_ms.push_back(result.total_ms);
  }
  return out;
}

Scene scene_at(const std::string& path, int width, int height) {
  return load_scene(path, {{"camera.width", std::to_string(width)}, {"camera.height", std::to_string(height)}});
}

// The Cornell box lit by one light of `type` in place of its area light (whose
// quad is dropped): the spot that stood in for the area light before area
// lights existed, so the figures compare with earlier ones (2 mm under the
// light, 40°/65° cone); a sun through the box (the ceiling shadows everything;
// the map costs the same); or a bare bulb 10 cm under the spot, as strong.
Scene cornell_with(LightType type, int size) {
  Scene scene = scene_at("scenes/cornell-box.json", size, size);
  remove_area_lights(scene);
  Light spot{.name = "ceiling", .type = LightType::Spot, .position = {278.0f, 547.5f, 279.5f}};
  spot.direction = {0.0f, -1.0f, 0.0f};
  spot.intensity = {1e6f, 8.5e5f, 6.5e5f};
  spot.inner_deg = 40.0f;
  spot.outer_deg = 65.0f;
  Light light = spot;
  if (type == LightType::Directional) {
    light = Light{.name = "sun", .type = LightType::Directional};
    light.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    light.irradiance = glm::vec3(3.0f);
  } else if (type == LightType::Point) {
    light = Light{.name = "bulb", .type = LightType::Point};
    light.position = spot.position - glm::vec3(0.0f, 100.0f, 0.0f);
    light.intensity = spot.intensity;
  }
  scene.lights = {light};
  return scene;
}

}  // namespace

bool counts_in_frame(std::string_view name) {
  // A per-light or per-mirror pass carries its object's name after a dot
  // ("shadow.lamp_setup" is a light's shadow map), the setup steps never do.
  const bool setup = name.ends_with("_setup") && name.find('.') == std::string_view::npos;
  return !setup && name != "readback";
}

double frame_ms(const std::vector<PassTime>& passes) {
  double sum = 0.0;
  for (const PassTime& p : passes)
    if (counts_in_frame(p.name)) sum += p.ms;
  return sum;
}

RasterPassBench raster_pass_bench(int runs, bool quick) {
  RasterPassBench out;
  out.runs = runs;
  auto add = [&](std::string pass, std::string configuration, RunStats ms) {
    out.rows.push_back({std::move(pass), std::move(configuration), ms});
  };

  // Issue 9's target frame: the Cornell box lit by its spot stand-in, 1024², a 2048² map.
  const Scene cornell = cornell_with(LightType::Spot, 1024);
  {
    const Frames frames = render_frames(cornell, {{"shadow.resolution", 2048}}, runs);
    add("gbuffer", "cornell-box 1024^2", frames.ms(named("gbuffer")));
    add("lighting", "cornell-box 1024^2, shadow.resolution=2048", frames.ms(named("lighting")));
    out.frame_ms = frames.ms(counts_in_frame);
    out.total_ms = run_stats(frames.total_ms);
    out.device = frames.device;
    out.pass_clock = frames.pass_clock;
  }
  {
    const Frames frames = render_frames(scene_at("scenes/cornell-box.json", 1024, 1024), {{"shadow.resolution", 2048}}, runs);
    add("gbuffer", "cornell-box (area light) 1024^2", frames.ms(named("gbuffer")));
    add("shadow.ceiling", "area light: 2048^2 cube map", frames.ms(named("shadow.ceiling")));
    add("lighting", "cornell-box (area light) 1024^2, shadow.resolution=2048", frames.ms(named("lighting")));
    add("readback", "cornell-box (area light) 1024^2, 12 channels", frames.ms(named("readback")));
    out.area_frame_ms = frames.ms(counts_in_frame);
    out.area_total_ms = run_stats(frames.total_ms);
    out.floors = fill_floors(cornell_frame_shapes(1024, 1024, 2048), runs);
  }
  {
    const Frames frames = render_frames(cornell, {{"shadow.resolution", 2048}, {"aa", 2}}, runs);
    add("resolve", "cornell-box 1024^2, aa=2 (2048^2 G-buffer)", frames.ms(named("resolve")));
  }

  // Shadow maps: the pass alone, per light type and map size. The camera is
  // small (the map's cost does not depend on it), so the frame's other passes
  // cost little.
  std::vector<int> resolutions{1024, 2048};
  if (!quick) resolutions.push_back(4096);
  for (const LightType type : {LightType::Directional, LightType::Spot, LightType::Point}) {
    const Scene scene = cornell_with(type, 256);
    const std::string shadow = "shadow." + scene.lights[0].name;
    for (const int resolution : resolutions) {
      const Frames frames = render_frames(scene, {{"shadow.resolution", resolution}}, runs);
      add(shadow, std::string(light_type_name(type)) + " light, " + std::to_string(resolution) + "^2 map, cornell-box 256^2",
          frames.ms(named(shadow)));
    }
  }

  // Ambient occlusion on the crevices scene at 1024x768.
  const Scene crevices = scene_at("scenes/ao-crevices.json", 1024, 768);
  {
    constexpr int kDirections = 64;
    const Frames frames = render_frames(crevices, {{"ao.technique", "baked"}, {"ao.directions", kDirections}}, runs);
    add("ao_bake / direction", "ao-crevices, ao.directions=64, 512^2 maps, vertex storage",
        frames.ms(named("ao_bake"), kDirections));
  }
  for (const char* technique : {"ssao", "gtao"}) {
    const Frames frames = render_frames(crevices, {{"ao.technique", technique}}, runs);
    add(std::string(technique) + " + ao_blur",
        std::string("ao-crevices 1024x768, ao.technique=") + technique + ", defaults",
        frames.ms(named_either(technique, "ao_blur")));
  }

  // Reflection cubes on the mirror room, 256^2 faces.
  const Scene mirror_room = load_scene("scenes/mirror-room.json");
  const std::string room = "mirror-room " + std::to_string(mirror_room.camera.width) + "x" +
                           std::to_string(mirror_room.camera.height) + ", ";
  {
    const Frames frames =
        render_frames(mirror_room, {{"reflection.technique", "cube_dynamic"}, {"reflection.resolution", 256}}, runs);
    add("reflection_capture", room + "cube_dynamic, 256^2 faces", frames.ms(named_or_dotted("reflection_capture")));
    add("reflection", room + "cube_dynamic (the lookup)", frames.ms(named_or_dotted("reflection")));
  }
  {
    const Frames frames =
        render_frames(mirror_room, {{"reflection.technique", "cube_static"}, {"reflection.resolution", 256}}, runs);
    add("reflection_env_cube", room + "cube_static, 256^2 faces (CPU wall clock)",
        frames.ms(named("reflection_env_cube")));
    add("reflection", room + "cube_static (the lookup)", frames.ms(named_or_dotted("reflection")));
  }
  return out;
}

}  // namespace duo::bench
