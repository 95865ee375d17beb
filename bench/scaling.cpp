#include "bench/scaling.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "common/util/atomic_file.h"
#include "common/util/error.h"
#include "common/util/subprocess.h"
#include "bench/raster_passes.h"

namespace duo::bench {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

struct Config {
  std::string axis;
  double x;
  std::string backend;
  fs::path scene;
  long long triangles;
  int size;  // square image side
};

struct Measured {
  double ms = 0.0, secondary_ms = 0.0, rss_mib = 0.0;
};

// One `duorender render` process; its pass times and its own peak RSS.
Measured render_process(const fs::path& exe, const Config& c, const fs::path& out, int run) {
  const std::string stem = c.axis + "-" + c.backend + "-" + std::to_string(static_cast<long long>(c.x)) + "-" +
                           std::to_string(run);
  const fs::path timing = out / (stem + ".json"), image = out / (stem + ".png"), log = out / (stem + ".log");
  std::vector<std::string> args = {exe.string(), "render", c.scene.string(), "--backend", c.backend,
                                   "--width", std::to_string(c.size), "--height", std::to_string(c.size),
                                   "--set", "shapes.spheres.triangles=" + std::to_string(c.triangles),
                                   "-o", image.string(), "--json", timing.string(), "--warmup"};
  struct rusage usage {};
  const ProcessRun render = run_process(args, log, &usage);
  if (!render.succeeded()) throw RuntimeFailure("bench --scaling: " + stem + " failed: " + render.output);
  const Json t = Json::parse(std::ifstream(timing));
  Measured m;
  m.rss_mib = double(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
  std::vector<PassTime> passes;
  for (const Json& p : t.at("passes")) passes.push_back({p.at("name").get<std::string>(), p.at("ms").get<double>()});
  if (c.backend == "raster") m.ms = frame_ms(passes);
  for (const PassTime& p : passes) {
    if (c.backend == "raytrace") {
      if (p.name == "trace") m.ms += p.ms;
      if (p.name == "bvh_build") m.secondary_ms += p.ms;
    } else if (p.name.rfind("shadow.", 0) == 0) {
      m.secondary_ms += p.ms;
    }
  }
  fs::remove(image);
  return m;
}

// scenes/complex.json with `n` suns around the sky (irradiance split between them).
fs::path lights_variant(const fs::path& complex, int n, const fs::path& out) {
  Json doc = Json::parse(std::ifstream(complex));
  Json lights = Json::array();
  for (int k = 0; k < n; ++k)
    lights.push_back({{"type", "directional"}, {"name", "sun" + std::to_string(k)}, {"elevation_deg", 40},
                      {"azimuth_deg", std::fmod(30 + 360.0 * k / n, 360.0)}, {"irradiance", {3.0 / n, 3.0 / n, 3.0 / n}}});
  doc["lights"] = lights;
  fs::path path = out / ("complex-lights-" + std::to_string(n) + ".json");
  write_text_atomically(path, doc.dump(1));
  return path;
}

// The least-squares line y = a + b·x: its slope b and R² (0 without spread).
struct Line {
  double slope = 0.0, r2 = 0.0;
};
Line least_squares(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i], syy += y[i] * y[i];
  const double cov = sxy - sx * sy / n, vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
  return {cov / vx, vx > 0 && vy > 0 ? cov * cov / (vx * vy) : 0.0};
}

}  // namespace

Fit fit(const std::vector<double>& x, const std::vector<double>& ms) {
  Fit f;
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] > 0 && ms[i] > 0) lx.push_back(std::log(x[i])), ly.push_back(std::log(ms[i]));
  if (lx.size() >= 2) {
    f.exponent = least_squares(lx, ly).slope;
    const std::size_t a = lx.size() - 2, b = lx.size() - 1;
    f.last_exponent = (ly[b] - ly[a]) / (lx[b] - lx[a]);
  }
  f.r2_linear = least_squares(x, ms).r2;
  return f;
}

ScalingResult run_scaling(const fs::path& exe, const fs::path& scenes_dir, const fs::path& out, bool quick) {
  fs::create_directories(out);
  const fs::path complex = scenes_dir / "complex.json";
  const int runs = quick ? 1 : 3;
  std::vector<Config> configs;
  const std::vector<long long> triangles = quick ? std::vector<long long>{10'000, 100'000, 1'000'000}
                                                 : std::vector<long long>{10'000, 100'000, 1'000'000, 10'000'000};
  for (const char* backend : {"raytrace", "raster"}) {
    for (long long n : triangles) configs.push_back({"triangles", double(n), backend, complex, n, 1024});
    for (int size : {256, 512, 1024, 2048}) configs.push_back({"pixels", double(size) * size, backend, complex, 100'000, size});
    for (int n : {1, 2, 4, 8, 16}) {
      if (std::string(backend) == "raster" && n > 8) continue;  // the rasterizer's limit, shading::DUO_MAX_LIGHTS
      configs.push_back({"lights", double(n), backend, lights_variant(complex, n, out), 100'000, 512});
    }
  }
  ScalingResult result;
  std::size_t done = 0;
  const bool terminal = ::isatty(STDERR_FILENO);
  for (const Config& c : configs) {
    std::vector<double> ms, secondary;
    double rss = 0.0;
    for (int run = 0; run < runs; ++run) {
      const Measured m = render_process(exe, c, out, run);
      ms.push_back(m.ms);
      secondary.push_back(m.secondary_ms);
      rss = std::max(rss, m.rss_mib);
    }
    result.points.push_back({c.axis, c.x, c.backend, run_stats(ms), run_stats(secondary), rss, std::size_t(c.triangles)});
    if (c.axis == "triangles" && c.triangles == 10'000'000)
      (c.backend == "raster" ? result.rss_10m_raster_mib : result.rss_10m_raytrace_mib) = rss;
    ++done;
    if (terminal) std::fprintf(stderr, "\rbench --scaling: %zu/%zu configurations", done, configs.size());
  }
  if (terminal) std::fprintf(stderr, "\r%50s\r", "");

  // The fits and the expectations of the header comment.
  const std::map<std::pair<std::string, std::string>, std::string> expected = {
      {{"triangles", "trace"}, "log"},    {{"triangles", "frame"}, "linear"}, {{"triangles", "shadow"}, "linear"},
      {{"pixels", "trace"}, "linear"},    {{"pixels", "frame"}, "linear"},    {{"lights", "trace"}, "linear"},
      {{"lights", "frame"}, "linear"},    {{"lights", "shadow"}, "linear"}};
  for (const char* axis : {"triangles", "pixels", "lights"})
    for (const char* backend : {"raytrace", "raster"})
      for (int which = 0; which < 2; ++which) {
        std::vector<double> x, y;
        for (const ScalingPoint& p : result.points)
          if (p.axis == axis && p.backend == backend) x.push_back(p.x), y.push_back(which ? p.secondary_ms.median : p.ms.median);
        const std::string measure = std::string(backend) == "raytrace" ? (which ? "bvh_build" : "trace") : (which ? "shadow" : "frame");
        Fit f = fit(x, y);
        f.axis = axis;
        f.backend = backend;
        f.measure = measure;
        const auto e = expected.find({axis, measure});
        f.expectation = e == expected.end() ? "" : e->second;
        if (f.expectation == "log") f.meets = f.exponent < 0.35;
        // Linear means ms = a + b·x: a fixed part (per-pixel work on the triangle axis) bends the
        // log-log line, so the straight-line fit judges it.
        if (f.expectation == "linear") f.meets = f.r2_linear >= 0.95;
        result.fits.push_back(f);
      }
  return result;
}

}  // namespace duo::bench
