#include "suite/job_runner.h"

#include <algorithm>
#include <cmath>
#include <regex>

#include "common/image/image_io.h"
#include "common/report/comparison_page.h"
#include "common/util/atomic_file.h"
#include "common/metrics/comparison.h"
#include "common/render/scene_description.h"
#include "common/report/comparison_report.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "common/util/settings.h"
#include "suite/backend.h"
#include "suite/results_store.h"
#include "suite/run_files.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

Scene load_job_scene(const Job& job) {
  std::vector<SceneOverride> overrides;
  for (const auto& [k, v] : job.settings.items())
    if (is_scene_key(k)) overrides.push_back({k, v.dump()});
  overrides.push_back({"camera.width", std::to_string(job.width)});
  overrides.push_back({"camera.height", std::to_string(job.height)});
  return load_scene(job.scene_file, overrides);
}

RenderResult render_once(const Job& job, const Scene& scene) {
  Settings settings;
  for (const auto& [k, v] : job.settings.items())
    if (!is_scene_key(k)) settings.set(k, v);
  return render_with(job.backend, scene, settings, {.progress = false});
}

fs::path reference_image(const RunDirectory& dir, const std::string& id) { return dir.cache / (id + ".exr"); }

SuiteRecord base_record(const Manifest& m, const Job& job) {
  SuiteRecord r;
  r.job = job.index;
  r.id = job.id;
  r.manifest = m.hash;
  r.study = job.study;
  r.effect = job.effect;
  r.scene = job.scene;
  r.family = job.family;
  r.label = job.label;
  r.curve = job.curve;
  r.backend = job.backend;
  r.settings = job.settings;
  r.width = job.width;
  r.height = job.height;
  r.error_metric = job.error_metric;
  r.error = std::nan("");
  return r;
}

void flatten(const Json& j, const std::string& prefix, std::map<std::string, double>& out) {
  for (const auto& [k, v] : j.items()) {
    std::string key = prefix;
    if (!key.empty()) key += '.';
    key += k;
    if (v.is_number()) out[key] = v.get<double>();
    else if (v.is_object()) flatten(v, key, out);
  }
}

std::vector<std::string> segments(const std::string& key) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) out.push_back(key.substr(start, dot - start));
  out.push_back(key.substr(start));
  return out;
}

// Records `file` (under the run directory) with its size and hash, so a reader can tell it is whole.
void record_output(SuiteRecord& r, const RunDirectory& dir, const fs::path& file) {
  r.files[fs::relative(file, dir.root).generic_string()] = digest_file(file);
}

bool within(const fs::path& file, const fs::path& root) {
  const fs::path relative = fs::relative(file, root);
  return !relative.empty() && *relative.begin() != "..";
}

SuiteRecord run_reference(const Manifest& m, const Job& job, const RunDirectory& dir) {
  SuiteRecord r = base_record(m, job);
  r.repeats = 1;
  const fs::path exr = reference_image(dir, job.id);
  const fs::path png = dir.cache / (job.id + ".png");
  if (fs::is_regular_file(exr) && fs::is_regular_file(png)) {
    r.device = "cached: " + exr.string();  // rendered before, by this or another run sharing the cache
  } else {
    const Scene scene = load_job_scene(job);
    RenderResult result = render_once(job, scene);
    describe_scene(scene, result.image);  // the shadow metrics read the lights from the reference
    fs::create_directories(dir.cache);
    write_image(result.image, exr);
    write_image(result.image, png);
    r.total_ms = r.cost_ms = {result.total_ms, result.total_ms, result.total_ms};
    for (const PassTime& p : result.passes) r.passes.push_back({p.name, {p.ms, p.ms, p.ms}});
    r.device = result.device;
  }
  // Records name files inside their run directory only (run_files.h): a shared
  // cache elsewhere lends the run a copy of the PNG, which the report shows.
  fs::path shown = png;
  if (within(exr, dir.root)) {
    record_output(r, dir, exr);
  } else {
    shown = dir.root / "references" / png.filename();
    fs::create_directories(shown.parent_path());
    const std::optional<std::string> bytes = read_bounded(png, kMaxRunFileBytes, "the reference cache");
    if (!bytes) throw RuntimeFailure(png.string() + ": the cached reference image vanished");
    write_text_atomically(shown, *bytes);
  }
  record_output(r, dir, shown);
  r.image = fs::relative(shown, dir.root).generic_string();
  return r;
}

SuiteRecord run_test(const Manifest& m, const Job& job, const RunDirectory& dir) {
  SuiteRecord r = base_record(m, job);
  r.reference = job.reference_id;
  const fs::path ref_path = reference_image(dir, job.reference_id);
  if (!fs::exists(ref_path)) {
    const Job* ref = m.reference(job.reference_id);
    throw InputError("job " + std::to_string(job.index) + " (" + job.label + "): its reference " +
                     (ref ? "(job " + std::to_string(ref->index) + ") " : "") + "is not in " + dir.cache.string() +
                     ": run the reference jobs first");
  }
  const Scene scene = load_job_scene(job);
  std::vector<std::regex> excluded;
  for (const std::string& e : job.cost_excludes) excluded.emplace_back(e);
  std::vector<double> costs, totals;
  std::map<std::string, std::vector<double>> pass_times;
  std::vector<std::string> pass_order;
  Image image;
  // The rasterizer's first frame of a configuration builds and JIT-compiles
  // its shader variants (llvmpipe compiles at first draw): one untimed frame
  // first, so the repeats time the frame itself.
  if (job.backend == "raster") render_once(job, scene);
  for (int run = 0; run < job.repeats; ++run) {
    RenderResult result = render_once(job, scene);
    double cost = 0.0;
    for (const PassTime& p : result.passes) {
      if (!pass_times.count(p.name)) pass_order.push_back(p.name);
      pass_times[p.name].push_back(p.ms);
      if (std::none_of(excluded.begin(), excluded.end(), [&](const std::regex& e) { return std::regex_search(p.name, e); }))
        cost += p.ms;
    }
    costs.push_back(cost);
    totals.push_back(result.total_ms);
    r.device = result.device;
    if (const auto clock = result.image.metadata.find("raster.pass_clock"); clock != result.image.metadata.end())
      r.pass_clock = clock->second;
    image = std::move(result.image);
  }
  r.repeats = job.repeats;
  r.cost_ms = spread_of(costs);
  r.total_ms = spread_of(totals);
  for (const std::string& name : pass_order) r.passes.push_back({name, spread_of(pass_times[name])});

  const Image reference = read_image(ref_path);
  const Comparison c = compare_images(reference, image);
  r.metrics = flatten_metrics(comparison_json(c, reference, image));
  r.error = metric_value(r.metrics, job.error_metric);
  if (!std::isfinite(r.error)) {
    std::string keys;
    for (const auto& [k, v] : r.metrics) keys += (keys.empty() ? "" : ", ") + k;
    throw InputError(m.source.string() + ": study '" + job.study + "': error '" + job.error_metric +
                     "' is no number of the comparison of job " + std::to_string(job.index) + " (" + job.label +
                     "); it has: " + keys);
  }
  const fs::path png = dir.root / "images" / (job.id + ".png");
  fs::create_directories(png.parent_path());
  write_image(image, png);
  // The FLIP heat map against the reference, which the report shows beside the image.
  const std::vector<std::uint8_t> heatmap = flip_heatmap_png(c);
  write_text_atomically(flip_heatmap_path(png), std::string_view(reinterpret_cast<const char*>(heatmap.data()), heatmap.size()));
  record_output(r, dir, png);
  record_output(r, dir, flip_heatmap_path(png));
  r.image = fs::relative(png, dir.root).generic_string();
  return r;
}

}  // namespace

std::map<std::string, double> flatten_metrics(const Json& comparison) {
  Json j = comparison;
  for (const char* drop : {"definitions", "reference", "test", "files", "width", "height"}) j.erase(drop);
  std::map<std::string, double> out;
  flatten(j, "", out);
  return out;
}

double metric_value(const std::map<std::string, double>& metrics, const std::string& key) {
  const std::vector<std::string> want = segments(key);
  double sum = 0.0;
  int n = 0;
  for (const auto& [name, value] : metrics) {
    const std::vector<std::string> have = segments(name);
    if (have.size() != want.size()) continue;
    bool match = true;
    for (std::size_t i = 0; i < want.size() && match; ++i) match = want[i] == "*" || want[i] == have[i];
    if (match && std::isfinite(value)) sum += value, ++n;
  }
  return n ? sum / n : std::nan("");
}

SuiteRecord run_job(const Manifest& manifest, const Job& job, const RunDirectory& dir) {
  SuiteRecord r = job.reference ? run_reference(manifest, job, dir) : run_test(manifest, job, dir);
  append_record(dir.results_file, r);
  return r;
}

}  // namespace duo::suite
