// duorender bench [SCENE] [--json OUT] [--quick] [--tutorial | --scaling [--out DIR]]: what the project's passes cost,
// side by side in one run (bench/): Embree's raw ray throughput on the bench
// scene's own rays, the ray tracer's integrators against those ceilings, the path
// tracer against Embree's tutorial path tracer, the rasterizer's passes (GL timer
// queries) and every beauty metric at 1080p; --tutorial: only the path
// tracer against the tutorial; --scaling: bench/scaling.h.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "bench/embree_ceilings.h"
#include "bench/exr_write_check.h"
#include "bench/flip_peer.h"
#include "bench/integrator_throughput.h"
#include "bench/metric_throughput.h"
#include "bench/pass_clock_check.h"
#include "bench/raster_passes.h"
#include "bench/scaling.h"
#include "common/scene/scene_loader.h"
#include "common/util/atomic_file.h"
#include "common/util/settings.h"
#include "raster/raster_renderer.h"
#include "common/util/subprocess.h"

namespace duo::app {
namespace {

struct BenchArgs {
  std::string scene = "scenes/cornell-box.json";
  std::string json;
  bool quick = false;
  bool scaling = false;
  bool tutorial = false;
  std::string out = "out/scaling";
};

nlohmann::json stats_json(const bench::RunStats& s) {
  return {{"median", s.median}, {"min", s.min}, {"max", s.max}};
}

// bench --scaling (bench/scaling.h): the table on stdout, scaling.svg and scaling.json in args.out.
int run_scaling(const BenchArgs& args) {
  const bench::ScalingResult r = bench::run_scaling(this_executable(), DUO_SCENES_DIR, args.out, args.quick);
  nlohmann::json points = nlohmann::json::array(), fits = nlohmann::json::array();
  std::printf("%-10s %12s %-9s %12s %10s %10s %14s %10s\n", "axis", "x", "backend", "ms (median)", "min", "max",
              "bvh/shadow ms", "peak MiB");
  for (const bench::ScalingPoint& p : r.points) {
    std::printf("%-10s %12.0f %-9s %12.2f %10.2f %10.2f %14.2f %10.0f\n", p.axis.c_str(), p.x, p.backend.c_str(),
                p.ms.median, p.ms.min, p.ms.max, p.secondary_ms.median, p.peak_rss_mib);
    points.push_back({{"axis", p.axis}, {"x", p.x}, {"backend", p.backend}, {"ms", stats_json(p.ms)},
                      {"secondary_ms", stats_json(p.secondary_ms)}, {"peak_rss_mib", p.peak_rss_mib}});
  }
  std::printf("\n%-10s %-9s %-10s %9s %9s %9s  %s\n", "axis", "backend", "measure", "exponent", "last", "R² lin",
              "expected shape");
  for (const bench::Fit& f : r.fits) {
    std::printf("%-10s %-9s %-10s %9.2f %9.2f %9.3f  %s\n", f.axis.c_str(), f.backend.c_str(), f.measure.c_str(),
                f.exponent, f.last_exponent, f.r2_linear,
                f.expectation.empty() ? "-" : (f.expectation + (f.meets ? ": holds" : ": DOES NOT HOLD")).c_str());
    fits.push_back({{"axis", f.axis}, {"backend", f.backend}, {"measure", f.measure}, {"exponent", f.exponent},
                    {"last_exponent", f.last_exponent}, {"r2_linear", f.r2_linear}, {"expectation", f.expectation},
                    {"meets", f.meets}});
  }
  if (r.rss_10m_raster_mib > 0)
    std::printf("\n10M triangles at 1024²: peak %.0f MiB raster, %.0f MiB ray tracer (limit 8192 MiB): %s\n",
                r.rss_10m_raster_mib, r.rss_10m_raytrace_mib,
                std::max(r.rss_10m_raster_mib, r.rss_10m_raytrace_mib) <= 8192 ? "within" : "OVER");
  const std::filesystem::path dir(args.out);
  write_text_atomically(dir / "scaling.svg", bench::scaling_svg(r));
  const nlohmann::json j = {{"points", points}, {"fits", fits},
                            {"rss_10m_mib", {{"raster", r.rss_10m_raster_mib}, {"raytrace", r.rss_10m_raytrace_mib}}}};
  const std::string text = j.dump(2) + "\n";
  write_text_atomically(dir / "scaling.json", text);
  if (!args.json.empty()) write_text_atomically(args.json, text);
  std::printf("plot: %s\n", (dir / "scaling.svg").c_str());
  return 0;
}

// The path tracer against Embree's tutorial path tracer on the same scene, marginal samples/s.
void report_tutorial(const Scene& scene, int spp, int runs, nlohmann::json& out) {
  if (const auto c = bench::compare_with_tutorial(scene, spp, 4, runs)) {
    std::printf("pathtrace vs Embree tutorial (%d vs %d spp, path length %d, marginal, median of %d): ours %.3f "
                "Msamples/s, tutorial %.3f, ratio %.2f (min %.2f, max %.2f; last whole runs at %d spp: ours %.2f s, "
                "tutorial %.2f s)\n",
                c->spp_high, c->spp_low, c->max_path_length, c->repeats, c->ours_msamples_per_s.median,
                c->tutorial_msamples_per_s.median, c->ratio.median, c->ratio.min, c->ratio.max, c->spp_high,
                c->ours_high_s, c->tutorial_high_s);
    out["tutorial_pathtracer"] = {{"spp", {c->spp_low, c->spp_high}},
                                  {"max_path_length", c->max_path_length},
                                  {"repeats", c->repeats},
                                  {"ours_marginal_msamples_per_s", stats_json(c->ours_msamples_per_s)},
                                  {"tutorial_marginal_msamples_per_s", stats_json(c->tutorial_msamples_per_s)},
                                  {"ratio", stats_json(c->ratio)},
                                  {"command", c->command}};
  } else {
    std::printf("embree-tools' pathtracer not found: no comparison with Embree's tutorial\n");
  }
}

int run_bench(const BenchArgs& args) {
  if (args.scaling) return run_scaling(args);
  const int runs = args.quick ? 3 : 7, spp = args.quick ? 4 : 16;
  nlohmann::json out = nlohmann::json::object();

  if (!args.json.empty()) prepare_output(args.json, std::vector<std::filesystem::path>{args.scene});
  const Scene scene = bench::bench_scene(args.scene);
  if (args.tutorial) {  // that comparison alone, for iterating on the path tracer
    report_tutorial(scene, spp, runs, out);
    if (!args.json.empty()) write_text_atomically(args.json, out.dump(2) + "\n");
    return 0;
  }
  std::printf("Embree ceilings: %s + sphere, %zu triangles, %dx%d, %d runs\n", args.scene.c_str(),
              scene.triangle_count(), scene.camera.width, scene.camera.height, runs);
  std::printf("%-42s %10s %10s %10s\n", "rays", "Mrays/s", "min", "max");
  const bench::RayBench rays = bench::ray_bench(scene, spp, runs);
  for (const bench::RayThroughput& t : rays.ceilings) {
    std::printf("%-42s %10.2f %10.2f %10.2f\n", t.name.c_str(), t.mrays_per_s.median, t.mrays_per_s.min,
                t.mrays_per_s.max);
    out["embree_ceilings"][t.name] = {{"mrays_per_s", stats_json(t.mrays_per_s)}};
  }
  out["embree_ceilings"]["scene"] = args.scene;
  out["embree_ceilings"]["triangles"] = scene.triangle_count();

  std::printf("%-20s %10s %12s %10s  %s\n", "pass", "Mrays/s", "Msamples/s", "ratio", "to the ceiling");
  for (const bench::IntegratorThroughput& t : rays.passes) {
    std::printf("%-20s %10.2f %12.3f %10.2f  %s\n", t.pass.c_str(), t.mrays_per_s.median, t.msamples_per_s.median,
                t.ratio, t.ceiling.c_str());
    out["integrators"][t.pass] = {{"mrays_per_s", stats_json(t.mrays_per_s)},
                                  {"msamples_per_s", stats_json(t.msamples_per_s)},
                                  {"ratio_to_ceiling", t.ratio},
                                  {"ceiling", t.ceiling}};
  }

  report_tutorial(scene, spp, runs, out);

  std::printf("%-10s %10s %10s %10s %12s   (1920x1080, %d runs)\n", "metric", "median ms", "min ms", "max ms",
              "Mpixels/s", runs);
  for (const bench::MetricThroughput& m : bench::metric_throughput(runs)) {
    std::printf("%-10s %10.2f %10.2f %10.2f %12.1f\n", m.metric.c_str(), m.ms.median, m.ms.min, m.ms.max,
                m.megapixels_per_s);
    out["metrics"][m.metric] = {{"ms", stats_json(m.ms)}, {"megapixels_per_s", m.megapixels_per_s}, {"runs", runs}};
  }

  if (const auto flip = bench::flip_peer_bench(this_executable(), DUO_SCENES_DIR, std::max(runs, 3))) {
    std::printf("compare vs NVIDIA's FLIP tool (%s), %dx%d Cornell box pair, whole processes, interleaved, median "
                "of %d:\n",
                flip->peer.c_str(), flip->width, flip->height, flip->runs);
    for (const bench::FlipPeerRow& r : flip->rows) {
      std::printf("  %-48s ours %6.2f s, tool %6.2f s: %.2fx (target <= %.1fx) %s", r.what.c_str(), r.ours_s.median,
                  r.peer_s.median, r.ratio, r.limit, r.meets() ? "meets" : "MISSES");
      if (r.peer_mean > 0)
        std::printf("; mean %.6f vs %.6f (%+.2f %%, within %.0f %%: %s)", r.ours_mean, r.peer_mean,
                    100 * r.mean_difference(), 100 * bench::FlipPeerBench::kMeanTolerance,
                    std::abs(r.mean_difference()) <= bench::FlipPeerBench::kMeanTolerance ? "yes" : "NO");
      std::printf("\n");
      out["flip_peer"]["rows"].push_back({{"what", r.what},
                                          {"ours_s", stats_json(r.ours_s)},
                                          {"peer_s", stats_json(r.peer_s)},
                                          {"ratio", r.ratio},
                                          {"target_ratio", r.limit},
                                          {"ours_mean", r.ours_mean},
                                          {"peer_mean", r.peer_mean}});
    }
    out["flip_peer"]["tool"] = flip->peer;
  } else {
    std::printf("NVIDIA's FLIP tool not found at %s (scripts/build-flip-peer builds it): no comparison\n",
                bench::flip_peer_path(this_executable()).c_str());
  }

  // Whether each pass clock measures the work (raster/gl/timer.h), before the
  // figures it times.
  std::printf("pass clocks against the wall clock around a 1024^2 fill pass of known cost (trusted at >= %.0f %%):\n",
              100 * bench::PassClockCheck::kTrustedRatio);
  for (const bench::PassClockCheck& c : bench::check_pass_clocks(std::max(runs, 5))) {
    std::printf("  %-10s registers %8.3f ms of %8.3f ms wall: %5.1f %% %s\n", c.clock.c_str(), c.reported_ms.median,
                c.wall_ms.median, 100 * c.ratio, c.trusted() ? "(trusted)" : "(misses the work: not used)");
    out["raster"]["pass_clock_check"].push_back({{"clock", c.clock},
                                                 {"reported_ms", stats_json(c.reported_ms)},
                                                 {"wall_ms", stats_json(c.wall_ms)},
                                                 {"ratio", c.ratio},
                                                 {"trusted", c.trusted()}});
  }
  const bench::RasterPassBench raster = bench::raster_pass_bench(runs, args.quick);
  std::printf("rasterizer: %s, passes timed by the %s clock, %d runs after a warm-up frame\n", raster.device.c_str(),
              raster.pass_clock.c_str(), runs);
  std::printf("%-22s %-58s %10s %10s %10s\n", "raster pass", "configuration", "median ms", "min", "max");
  for (const bench::RasterPassRow& r : raster.rows) {
    std::printf("%-22s %-58s %10.3f %10.3f %10.3f\n", r.pass.c_str(), r.configuration.c_str(), r.ms.median, r.ms.min,
                r.ms.max);
    out["raster"]["passes"].push_back({{"pass", r.pass}, {"configuration", r.configuration}, {"ms", stats_json(r.ms)}});
  }
  std::printf("raster frame, point light (cornell-box 1024^2, shadow.resolution=2048; every pass but *_setup and "
              "readback): %.2f ms (min %.2f, max %.2f) %s %.0f ms: %s; whole render call (wall clock) %.2f ms "
              "(min %.2f, max %.2f)\n",
              raster.frame_ms.median, raster.frame_ms.min, raster.frame_ms.max, raster.meets_target() ? "<" : ">=",
              bench::RasterPassBench::kTargetMs, raster.meets_target() ? "meets the target" : "misses the target",
              raster.total_ms.median, raster.total_ms.min, raster.total_ms.max);
  std::printf("raster frame, area light (cornell-box as shipped, 1024^2, shadow.resolution=2048): %.2f ms (min "
              "%.2f, max %.2f) against a fill floor of %.2f ms (",
              raster.area_frame_ms.median, raster.area_frame_ms.min, raster.area_frame_ms.max, raster.floor_ms());
  for (std::size_t i = 0; i < raster.floors.size(); ++i)
    std::printf("%s%s %.2f", i ? ", " : "", raster.floors[i].pass.c_str(), raster.floors[i].ms.median);
  std::printf("): %.2fx, %s; whole render call %.2f ms (min %.2f, max %.2f): %s %.0f ms\n",
              raster.floor_ms() > 0 ? raster.area_frame_ms.median / raster.floor_ms() : 0.0,
              raster.frame_near_floor() ? "within 2x" : "OVER 2x", raster.area_total_ms.median,
              raster.area_total_ms.min, raster.area_total_ms.max, raster.whole_render_in_time() ? "under" : "OVER",
              bench::RasterPassBench::kWholeRenderMs);
  nlohmann::json floors = nlohmann::json::array();
  for (const bench::FillFloor& f : raster.floors) floors.push_back({{"pass", f.pass}, {"ms", stats_json(f.ms)}});
  out["raster"]["area_light_frame"] = {{"configuration", "cornell-box 1024^2, shadow.resolution=2048"},
                                       {"frame_ms", stats_json(raster.area_frame_ms)},
                                       {"total_ms", stats_json(raster.area_total_ms)},
                                       {"fill_floors", floors},
                                       {"floor_ms", raster.floor_ms()},
                                       {"within_2x_floor", raster.frame_near_floor()},
                                       {"whole_render_under_250_ms", raster.whole_render_in_time()}};
  {
    // The EXR of the render the CLI writes: the Cornell box's 1024² raster frame.
    Settings settings;
    settings.set("shadow.resolution", 2048);
    Scene cornell = load_scene(std::string(DUO_SCENES_DIR) + "/cornell-box.json",
                               {{"camera.width", "1024"}, {"camera.height", "1024"}});
    const Image frame = raster::render(cornell, settings).image;
    const bench::ExrWriteCheck w = bench::check_exr_write(frame, std::max(runs, 3));
    std::printf("EXR write (%dx%d, %d float channels, %s compression): ours %.1f ms", w.width, w.height, w.channels,
                w.compression.c_str(), w.ours_ms.median);
    if (w.oiiotool_ms)
      std::printf(", oiiotool's -o %.1f ms: %.2fx %s\n", w.oiiotool_ms->median, w.ratio(),
                  w.ratio() <= 1.0 ? "(no slower)" : "(SLOWER)");
    else
      std::printf(" (oiiotool not found: no comparison)\n");
    out["exr_write"] = {{"width", w.width}, {"channels", w.channels}, {"compression", w.compression},
                        {"ours_ms", stats_json(w.ours_ms)}};
    if (w.oiiotool_ms) out["exr_write"]["oiiotool_ms"] = stats_json(*w.oiiotool_ms);
  }
  out["raster"]["device"] = raster.device;
  out["raster"]["pass_clock"] = raster.pass_clock;
  out["raster"]["runs"] = runs;
  out["raster"]["target_frame"] = {{"configuration", "cornell-box 1024^2, shadow.resolution=2048"},
                                   {"frame_ms", stats_json(raster.frame_ms)},
                                   {"total_ms", stats_json(raster.total_ms)},
                                   {"target_ms", bench::RasterPassBench::kTargetMs},
                                   {"meets_target", raster.meets_target()}};
  if (!args.json.empty()) write_text_atomically(args.json, out.dump(2) + "\n");
  return 0;
}

}  // namespace

Subcommand add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Measure what the project's passes cost, side by side in one run");
  cmd->add_option("scene", args->scene, "Bench scene (a sphere of 81,920 triangles is added)")->capture_default_str();
  cmd->add_option("--json", args->json, "Write the figures as JSON");
  cmd->add_flag("--quick", args->quick, "Fewer repeats");
  cmd->add_flag("--tutorial", args->tutorial, "Only the path tracer against Embree's tutorial path tracer");
  cmd->add_flag("--scaling", args->scaling,
                "Scaling curves instead: both backends against triangles (10k-10M), pixels (256²-2048²) and lights "
                "(1-16), with peak memory, fitted exponents and a log-log SVG");
  cmd->add_option("--out", args->out, "Where --scaling writes its scenes, timings and scaling.svg")->capture_default_str();
  return {cmd, [args] { return run_bench(*args); }};
}

}  // namespace duo::app
