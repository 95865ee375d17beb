#include "suite/job_runner.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <regex>

#include "common/image/image_io.h"
#include "common/report/comparison_page.h"
#include "common/util/atomic_file.h"
#include "common/metrics/comparison.h"
#include "common/render/scene_description.h"
#include "common/report/animated_png.h"
#include "common/report/comparison_report.h"
#include "common/report/png_codec.h"
#include "common/report/sequence_comparison.h"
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

// The frames a job renders: -1 (the scene unposed) for a still frame.
std::vector<int> frames_of(const Job& job) {
  if (!job.sequence()) return {-1};
  std::vector<int> frames;
  for (int f = job.first_frame; f <= job.last_frame; ++f) frames.push_back(f);
  return frames;
}

Scene load_job_scene(const Job& job, int frame) {
  std::vector<SceneOverride> overrides;
  for (const auto& [k, v] : job.settings.items())
    if (is_scene_key(k)) overrides.push_back({k, v.dump()});
  overrides.push_back({"camera.width", std::to_string(job.width)});
  overrides.push_back({"camera.height", std::to_string(job.height)});
  return load_scene(job.scene_file, overrides, frame);
}

RenderResult render_once(const Job& job, const Scene& scene) {
  Settings settings;
  for (const auto& [k, v] : job.settings.items())
    if (!is_scene_key(k)) settings.set(k, v);
  return render_with(job.backend, scene, settings, {.progress = false});
}

// A reference's EXR: <id>.exr, or a sequence's frame f: <id>.<ffff>.exr.
fs::path reference_image(const RunDirectory& dir, const std::string& id, int frame) {
  char suffix[24];
  std::snprintf(suffix, sizeof suffix, ".%04d.exr", frame);
  return dir.cache / (id + (frame < 0 ? std::string(".exr") : suffix));
}

// A sequence's preview: the animated PNG of its frames at the scene's rate.
void write_preview(const std::vector<Rgb8Image>& frames, const Job& job, const fs::path& png) {
  const double fps = scene_frame_rate(job.scene_file);
  write_bytes_atomically(png, encode_animated_png(frames, fps > 0.0 ? std::min(fps, 1000.0) : kPreviewFallbackFps));
}

// Each pass's time summed over a job's frames, in the order the passes first ran.
struct PassSums {
  std::vector<std::pair<std::string, double>> sums;
  void add(const std::vector<PassTime>& passes) {
    for (const PassTime& p : passes) {
      auto it = std::find_if(sums.begin(), sums.end(), [&](const auto& s) { return s.first == p.name; });
      if (it == sums.end()) sums.emplace_back(p.name, p.ms);
      else it->second += p.ms;
    }
  }
};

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
  r.frames = job.sequence() ? job.frame_count() : 0;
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
  const std::vector<int> frames = frames_of(job);
  const fs::path png = dir.cache / (job.id + ".png");
  const bool cached = fs::is_regular_file(png) && std::all_of(frames.begin(), frames.end(), [&](int f) {
                        return fs::is_regular_file(reference_image(dir, job.id, f));
                      });
  if (cached) {
    r.device = "cached: " + reference_image(dir, job.id, frames.front()).string();  // rendered before, by this or another run sharing the cache
  } else {
    fs::create_directories(dir.cache);
    // A sequence's time is its mean frame's, as its tests' costs are.
    double total = 0.0;
    PassSums passes;
    std::vector<Rgb8Image> preview;
    for (int frame : frames) {
      const Scene scene = load_job_scene(job, frame);
      RenderResult result = render_once(job, scene);
      describe_scene(scene, result.image);  // the shadow metrics read the lights from the reference
      write_image(result.image, reference_image(dir, job.id, frame));
      if (job.sequence()) preview.push_back(tonemapped_beauty(result.image));
      else write_image(result.image, png);
      total += result.total_ms;
      passes.add(result.passes);
      r.device = result.device;
    }
    if (job.sequence()) write_preview(preview, job, png);
    const double n = double(frames.size());
    r.total_ms = r.cost_ms = {total / n, total / n, total / n};
    for (const auto& [name, ms] : passes.sums) r.passes.push_back({name, {ms / n, ms / n, ms / n}});
  }
  // Records name files inside their run directory only (run_files.h): a shared
  // cache elsewhere lends the run a copy of the PNG, which the report shows.
  fs::path shown = png;
  if (within(png, dir.root)) {
    for (int frame : frames) record_output(r, dir, reference_image(dir, job.id, frame));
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

// A test's frame(s) judged against its reference's: a still frame by its
// comparison, a sequence by the pair of sequences (sequence_comparison.h),
// the temporal metrics and every frame metric's mean.
struct Judged {
  Json comparison;
  std::vector<std::uint8_t> heatmap;  // the still's FLIP heat map, a sequence's instability map
};

SuiteRecord run_test(const Manifest& m, const Job& job, const RunDirectory& dir) {
  SuiteRecord r = base_record(m, job);
  r.reference = job.reference_id;
  const std::vector<int> frames = frames_of(job);
  for (int frame : frames)
    if (!fs::exists(reference_image(dir, job.reference_id, frame))) {
      const Job* ref = m.reference(job.reference_id);
      throw InputError("job " + std::to_string(job.index) + " (" + job.label + "): its reference " +
                       (ref ? "(job " + std::to_string(ref->index) + ") " : "") + "is not in " + dir.cache.string() +
                       ": run the reference jobs first");
    }
  std::vector<std::regex> excluded;
  for (const std::string& e : job.cost_excludes) excluded.emplace_back(e);
  const auto counted = [&](const std::string& pass) {
    return std::none_of(excluded.begin(), excluded.end(), [&](const std::regex& e) { return std::regex_search(pass, e); });
  };
  std::vector<double> costs, totals;
  std::vector<std::pair<std::string, std::vector<double>>> pass_times;  // each pass's mean frame per run, first-run order
  // The last run's images, judged as they come: a sequence holds one frame pair at a time.
  Image still;
  SequenceComparison sequence;
  std::vector<Rgb8Image> preview;
  // The rasterizer's first frame of a configuration builds and JIT-compiles
  // its shader variants (llvmpipe compiles at first draw): one untimed frame
  // first, so the repeats time the frame itself.
  if (job.backend == "raster") render_once(job, load_job_scene(job, frames.front()));
  for (int run = 0; run < job.repeats; ++run) {
    // Each run renders every frame; its times are the mean frame's.
    double cost = 0.0, total = 0.0;
    PassSums run_passes;
    for (int frame : frames) {
      RenderResult result = render_once(job, load_job_scene(job, frame));
      run_passes.add(result.passes);
      for (const PassTime& p : result.passes)
        if (counted(p.name)) cost += p.ms;
      total += result.total_ms;
      r.device = result.device;
      if (const auto clock = result.image.metadata.find("raster.pass_clock"); clock != result.image.metadata.end())
        r.pass_clock = clock->second;
      if (run + 1 < job.repeats) continue;
      if (!job.sequence()) {
        still = std::move(result.image);
        continue;
      }
      const fs::path ref_path = reference_image(dir, job.reference_id, frame);
      const Image reference = read_image(ref_path);
      try {
        sequence.add(frame, compare_images(reference, result.image), reference, result.image);
      } catch (const InputError& e) {
        throw InputError(ref_path.string() + " vs job " + std::to_string(job.index) + "'s frame " + std::to_string(frame) + ": " + e.what());
      }
      preview.push_back(tonemapped_beauty(result.image));
    }
    const double n = double(frames.size());
    costs.push_back(cost / n);
    totals.push_back(total / n);
    for (const auto& pass : run_passes.sums) {
      auto it = std::find_if(pass_times.begin(), pass_times.end(), [&](const auto& t) { return t.first == pass.first; });
      if (it == pass_times.end()) it = pass_times.insert(pass_times.end(), {pass.first, {}});
      it->second.push_back(pass.second / n);
    }
  }
  r.repeats = job.repeats;
  r.cost_ms = spread_of(costs);
  r.total_ms = spread_of(totals);
  for (const auto& [name, runs] : pass_times) r.passes.push_back({name, spread_of(runs)});

  Judged judged;
  if (job.sequence()) {
    judged.comparison = sequence.json();
    const std::string key = instability_map_key(job.effect, job.error_metric);
    const TemporalResult t = sequence.temporal();
    const TemporalMeasures& measures = key.find(".reprojected.") != std::string::npos && t.reprojected ? *t.reprojected : t.on_screen;
    const bool ao = key.ends_with("ao_instability") && !measures.ao_instability_map.empty();
    judged.heatmap = instability_png(ao ? measures.ao_instability_map : measures.instability_map, t.width, t.height);
  } else {
    const Image reference = read_image(reference_image(dir, job.reference_id, -1));
    const Comparison c = compare_images(reference, still);
    judged.comparison = comparison_json(c, reference, still);
    judged.heatmap = flip_heatmap_png(c);
  }
  r.metrics = flatten_metrics(judged.comparison);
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
  if (job.sequence()) write_preview(preview, job, png);
  else write_image(still, png);
  // The heat map against the reference, which the report shows beside the image.
  write_bytes_atomically(flip_heatmap_path(png), judged.heatmap);
  record_output(r, dir, png);
  record_output(r, dir, flip_heatmap_path(png));
  r.image = fs::relative(png, dir.root).generic_string();
  return r;
}

}  // namespace

std::string instability_map_key(const std::string& effect, const std::string& error_metric) {
  const bool reprojected = error_metric.find("reprojected") != std::string::npos;
  return std::string("temporal.") + (reprojected ? "reprojected." : "") + (effect == "ao" ? "ao_instability" : "instability");
}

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
