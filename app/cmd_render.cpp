// duorender render SCENE --backend raster|INTEGRATOR [--spp N] -o OUT.exr [-o OUT.png] [--json T.json]
//                  [--frames A..B -o OUT_%04d.exr] ...
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "common/util/frame_range.h"
#include "common/image/image_io.h"
#include "common/render/render_record.h"
#include "common/scene/scene_loader.h"
#include "common/util/atomic_file.h"
#include "common/util/error.h"
#include "common/util/settings.h"
#include "suite/backend.h"

namespace duo::app {
namespace {

struct RenderArgs {
  std::string scene;
  std::string backend;
  std::vector<std::string> outputs;
  std::string json;  // timing report: "-" for stdout
  int width = 0, height = 0, threads = 0;
  int spp = 0;  // 0: the integrator's default
  std::vector<std::string> sets;
  bool warmup = false;
  std::string frames;  // "A..B", "N" or "all": the animation's frames, -o a printf pattern
};

// Splits KEY=VALUE pairs into scene overrides and renderer settings.
void split_sets(const std::vector<std::string>& sets, std::vector<SceneOverride>& scene, Settings& settings) {
  for (const std::string& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set " + kv + ": expected KEY=VALUE");
    SceneOverride o{kv.substr(0, eq), kv.substr(eq + 1)};
    if (is_scene_key(o.key)) {
      scene.push_back(o);
    } else {
      settings.set(o.key, Settings::parse_value(o.value));
    }
  }
}

// The render's timing and configuration: every pass in ms (the wall clock on
// both backends, closed by glFinish on the rasterizer: raster.pass_clock), the total, the device, and the
// image metadata (each technique's configuration string, ray counts).
nlohmann::json timing_json(const RenderArgs& args, const RenderResult& r) {
  nlohmann::json passes = nlohmann::json::array();
  for (const PassTime& p : r.passes) passes.push_back({{"name", p.name}, {"ms", p.ms}});
  nlohmann::json metadata = nlohmann::json::object();
  for (const auto& [key, value] : r.image.metadata) metadata[key] = value;
  return {{"scene", args.scene},      {"backend", args.backend}, {"width", r.image.width()},
          {"height", r.image.height()}, {"device", r.device},     {"total_ms", r.total_ms},
          {"passes", passes},          {"metadata", metadata}};
}

int run_render(const RenderArgs& args) {
  std::vector<SceneOverride> overrides;
  Settings settings;
  split_sets(args.sets, overrides, settings);
  if (args.spp > 0) settings.set("spp", args.spp);  // read by the ray tracer's integrators
  if (args.width) overrides.push_back({"camera.width", std::to_string(args.width)});
  if (args.height) overrides.push_back({"camera.height", std::to_string(args.height)});
  for (const std::string& out : args.outputs) {
    const std::string ext = std::filesystem::path(out).extension().string();
    if (ext != ".exr" && ext != ".png") throw InputError(out + ": output must end in .exr or .png");
  }
  // --frames: the animation's frames, each written to its outputs' patterns;
  // else one frame, unposed.
  std::pair<int, int> frames{-1, -1};
  double frame_rate = 0.0;
  if (!args.frames.empty()) {
    frames = frame_range(args.frames, scene_frame_count(args.scene));
    frame_rate = scene_frame_rate(args.scene);
  }
  const auto outputs_of = [&](int frame) {
    std::vector<std::string> paths;
    for (const std::string& out : args.outputs) paths.push_back(frame < 0 ? out : frame_path(out, frame));
    return paths;
  };
  // Before the render: a bad output path (the scene itself, a directory, a
  // folder that cannot be made) costs nothing and names the path as given.
  const std::filesystem::path inputs[] = {args.scene};
  for (int frame = frames.first; frame <= frames.second; ++frame)
    for (const std::string& out : outputs_of(frame)) prepare_output(out, inputs);
  if (!args.json.empty() && args.json != "-") prepare_output(args.json, inputs);

  // llvmpipe reads its thread count when the context is made.
  if (args.backend == "raster" && args.threads > 0) ::setenv("LP_NUM_THREADS", std::to_string(args.threads).c_str(), 1);
  nlohmann::json timings = nlohmann::json::array();
  for (int frame = frames.first; frame <= frames.second; ++frame) {
    // Each frame is its own scene, posed by the tracks; the ray tracers' seed
    // is the same for every frame, so what does not move stays the same.
    const Scene scene = load_scene(args.scene, overrides, frame);
    if (frame <= frames.first)
      for (const std::string& warning : scene.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    auto render_frame = [&](Settings s) { return suite::render_with(args.backend, scene, s, {.threads = args.threads}); };
    if (args.warmup && frame <= frames.first) render_frame(settings);  // first-use costs (shader JIT, thread pools) not timed
    RenderResult result = render_frame(settings);
    record_render(result, args.backend, args.scene, scene, frame, frame_rate);
    const Image& image = result.image;
    const std::string passes = pass_list(result);
    for (const std::string& out : outputs_of(frame)) write_image(image, out);
    nlohmann::json timing = timing_json(args, result);
    if (frame >= 0) timing["frame"] = frame;
    timings.push_back(timing);
    if (args.json == "-") continue;  // stdout is the JSON
    std::printf("%s: %s%s %dx%d in %.1f ms (%s) on %s\n", args.backend.c_str(), args.scene.c_str(),
                frame < 0 ? "" : (" frame " + std::to_string(frame)).c_str(), image.width(), image.height(),
                result.total_ms, passes.c_str(), result.device.c_str());
  }
  const nlohmann::json report = frames.first < 0 ? timings[0] : timings;
  if (args.json == "-") std::printf("%s\n", report.dump(2).c_str());
  else if (!args.json.empty()) write_text_atomically(args.json, report.dump(2) + "\n");
  return 0;
}

}  // namespace

Subcommand add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene with one backend");
  cmd->add_option("scene", args->scene, "Scene file (duorender-scene JSON)")->required();
  cmd->add_option("--backend,-b", args->backend,
                  "raster (OpenGL), or an Embree integrator: " + suite::ray_traced_backends() +
                      " (duorender settings --backend NAME: what each is and reads)")
      ->required()
      ->check(CLI::IsMember(suite::backend_names()));
  cmd->add_option("--spp", args->spp, "Samples per pixel stratum for ao and pathtrace (the setting spp)")
      ->check(CLI::Range(1, 1 << 20));
  cmd->add_option("-o,--output", args->outputs,
                  "Output image; .exr keeps every channel, .png the tone-mapped beauty (repeatable)")
      ->required();
  cmd->add_option("--json", args->json, "Write the pass times (ms), device and configuration as JSON to this file (- : stdout)");
  cmd->add_option("--width", args->width, "Image width in pixels (overrides camera.width)")->check(CLI::Range(1, 16384));
  cmd->add_option("--height", args->height, "Image height in pixels (overrides camera.height)")->check(CLI::Range(1, 16384));
  cmd->add_option("--threads", args->threads, "Worker threads, 0 = all cores; the image does not depend on it")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--frames", args->frames,
                  "all, N or A..B: render the scene's animation frames (scenes/README.md: animation), each to its "
                  "outputs' printf pattern, e.g. -o out/f_%04d.exr");
  cmd->add_flag("--warmup", args->warmup,
                "Render the frame once untimed first, so the reported times are of a warm frame (no shader JIT)");
  cmd->add_option("--set", args->sets,
                  "KEY=VALUE: a scene value by dotted JSON path (camera.width=256, lights.sun.elevation_deg=2, "
                  "scene.offset=1e6; lights and shapes by name) or a renderer setting (shadow.resolution=4096, "
                  "ao.technique=gtao, reflection.technique=planar, msaa=4)");
  return {cmd, [args] { return run_render(*args); }};
}

}  // namespace duo::app
