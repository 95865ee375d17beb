// duorender bench [SCENE] [--json OUT] [--quick]: what the project's passes cost,
// side by side in one run (bench/): Embree's raw ray throughput on the bench
// scene's own rays, the ray tracer's integrators against those ceilings, the path
// tracer against Embree's tutorial path tracer, and every beauty metric at 1080p.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "bench/embree_ceilings.h"
#include "bench/integrator_throughput.h"
#include "bench/metric_throughput.h"
#include "common/util/atomic_file.h"

namespace duo::app {
namespace {

struct BenchArgs {
  std::string scene = "scenes/cornell-box.json";
  std::string json;
  bool quick = false;
};

nlohmann::json stats_json(const bench::RunStats& s) {
  return {{"median", s.median}, {"min", s.min}, {"max", s.max}};
}

int run_bench(const BenchArgs& args) {
  const int runs = args.quick ? 3 : 7, spp = args.quick ? 4 : 16;
  nlohmann::json out = nlohmann::json::object();

  const Scene scene = bench::bench_scene(args.scene);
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

  std::printf("%-10s %10s %10s %10s %12s   (1920x1080, %d runs)\n", "metric", "median ms", "min ms", "max ms",
              "Mpixels/s", runs);
  for (const bench::MetricThroughput& m : bench::metric_throughput(runs)) {
    std::printf("%-10s %10.2f %10.2f %10.2f %12.1f\n", m.metric.c_str(), m.ms.median, m.ms.min, m.ms.max,
                m.megapixels_per_s);
    out["metrics"][m.metric] = {{"ms", stats_json(m.ms)}, {"megapixels_per_s", m.megapixels_per_s}, {"runs", runs}};
  }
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
  return {cmd, [args] { return run_bench(*args); }};
}

}  // namespace duo::app
