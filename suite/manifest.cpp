#include "suite/manifest.h"

#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "common/scene/scene_loader.h"
#include "common/util/atomic_file.h"
#include "common/util/error.h"
#include "common/util/frame_range.h"
#include "suite/content_hash.h"
#include "suite/run_files.h"
#include "suite/scene_hash.h"

#ifndef DUO_VERSION
#define DUO_VERSION "unknown"
#endif

namespace duo::suite {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// a ∪ b, b's values winning.
Json merged(Json a, const Json& b) {
  for (const auto& [k, v] : b.items()) a[k] = v;
  return a;
}

Json scene_keys(const Json& settings, bool want) {
  Json out = Json::object();
  for (const auto& [k, v] : settings.items())
    if (is_scene_key(k) == want) out[k] = v;
  return out;
}

// The Cartesian product of the sweep's lists, the first key varying slowest.
std::vector<Json> configurations(const Family& f) {
  std::vector<Json> out{Json::object()};
  for (const auto& [key, values] : f.sweep) {
    std::vector<Json> next;
    for (const Json& partial : out)
      for (const Json& v : values) {
        Json c = partial;
        c[key] = v;
        next.push_back(std::move(c));
      }
    out = std::move(next);
  }
  return out;
}

std::string value_text(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// "pcf · shadow.pcf_size=3 · shadow.resolution=512": the family, then the swept values in sweep order.
std::string label(const std::string& family, const Family* f, const Json& combo) {
  std::string s = family;
  if (f)
    for (const auto& [key, values] : f->sweep) s += " · " + key + "=" + value_text(combo.at(key));
  return s;
}

class Planner {
 public:
  Planner(const Suite& suite, bool quick) : suite_(suite) {
    manifest_.suite = suite.name;
    manifest_.description = suite.description;
    manifest_.source = suite.source;
    manifest_.quick = quick;
  }

  // The reference job for these settings (added on first use), its id.
  std::string reference(const Study& study, const SuiteScene& scene, const RenderSpec& spec, const Json& test_settings) {
    Job j;
    j.reference = true;
    frames_of(study, scene, j);
    j.scene = scene.name;
    j.family = "reference";
    j.backend = spec.backend;
    j.settings = merged(merged(scene.set, scene_keys(test_settings, true)), spec.set);
    finish(j, scene, nullptr);
    j.label = "reference · " + spec.backend + (spec.set.empty() ? "" : " " + spec.set.dump());
    if (j.sequence()) j.label += " · frames " + std::to_string(j.first_frame) + ".." + std::to_string(j.last_frame);
    std::string id = j.id;
    if (seen_.insert(id).second) references_.push_back(std::move(j));
    return id;
  }

  void test(const Study& study, const SuiteScene& scene, Job j, int repeats, const RenderSpec& reference_spec) {
    j.study = study.name;
    j.effect = study.effect;
    j.scene = scene.name;
    j.repeats = repeats ? repeats : suite_.repeats;
    j.error_metric = study.error;
    j.cost_excludes = study.cost_excludes;
    j.reference_id = reference(study, scene, reference_spec, j.settings);
    frames_of(study, scene, j);
    finish(j, scene, &study);
    tests_.push_back(std::move(j));
  }

  Manifest done() {
    for (Job& j : references_) manifest_.jobs.push_back(std::move(j));
    for (Job& j : tests_) manifest_.jobs.push_back(std::move(j));
    for (std::size_t i = 0; i < manifest_.jobs.size(); ++i) manifest_.jobs[i].index = i;
    ContentHash h;
    h.text("duorender manifest 1").text(manifest_.suite).integer(manifest_.quick);
    for (const Job& j : manifest_.jobs) h.text(j.id);
    manifest_.hash = h.hex();
    return std::move(manifest_);
  }

 private:
  // A sequence study's frames of the scene's animation.
  void frames_of(const Study& study, const SuiteScene& scene, Job& j) {
    if (study.frames.empty()) return;
    try {
      std::tie(j.first_frame, j.last_frame) = frame_range(study.frames, scene_frame_count(scene.file));
    } catch (const InputError& e) {
      throw InputError(suite_.source.string() + ": study '" + study.name + "': scene '" + scene.name + "': " + e.what());
    }
  }

  // Size, scene content hash (of every frame, for a sequence) and id.
  void finish(Job& j, const SuiteScene& scene, const Study* study) {
    j.scene_file = scene.file;
    const Json overrides = scene_keys(j.settings, true);
    const std::string key = scene.file.string() + "\n" + overrides.dump() + "\n" + std::to_string(scene.width) + "x" +
                            std::to_string(scene.height) + "\n" + std::to_string(j.first_frame) + ".." +
                            std::to_string(j.last_frame);
    auto it = scenes_.find(key);
    if (it == scenes_.end()) {
      std::vector<SceneOverride> list;
      for (const auto& [k, v] : overrides.items()) list.push_back({k, v.dump()});
      if (scene.width) list.push_back({"camera.width", std::to_string(scene.width)});
      if (scene.height) list.push_back({"camera.height", std::to_string(scene.height)});
      try {
        // A still frame is the scene unposed; a sequence, each of its frames posed.
        ContentHash frames;
        frames.text("frames").integer(j.first_frame).integer(j.last_frame);
        LoadedScene loaded;
        for (int f = j.first_frame; f <= j.last_frame; ++f) {
          const Scene frame = load_scene(scene.file, list, f);
          loaded = {scene_hash(frame), frame.camera.width, frame.camera.height};
          frames.text(loaded.hash);
        }
        if (j.sequence()) loaded.hash = frames.hex();
        it = scenes_.emplace(key, loaded).first;
      } catch (const InputError& e) {
        throw InputError(suite_.source.string() + ": scene '" + scene.name + "'" +
                         (study ? " in study '" + study->name + "'" : "") + ": " + e.what());
      }
    }
    j.width = it->second.width;
    j.height = it->second.height;
    ContentHash h;
    h.text("duorender job 1 " DUO_VERSION).text(it->second.hash).text(j.backend);
    h.text(scene_keys(j.settings, false).dump()).text(j.reference_id).text(j.error_metric);
    for (const std::string& e : j.cost_excludes) h.text(e);
    h.integer(j.repeats);
    j.id = h.hex();
  }

  const Suite& suite_;
  Manifest manifest_;
  std::vector<Job> references_, tests_;
  std::set<std::string> seen_;
  // What planning needs of a loaded scene, by file, overrides and size: each is loaded once.
  struct LoadedScene {
    std::string hash;
    int width, height;
  };
  std::map<std::string, LoadedScene> scenes_;
};

}  // namespace

const Job* Manifest::reference(const std::string& id) const {
  for (const Job& j : jobs)
    if (j.reference && j.id == id) return &j;
  return nullptr;
}

Manifest plan(const Suite& input, bool quick) {
  const Suite suite = quick ? quick_variant(input) : input;
  Planner planner(suite, quick);
  for (const Study& study : suite.studies)
    for (const std::string& scene_name : study.scenes) {
      const SuiteScene& scene = suite.scene(scene_name);
      for (const Family& f : study.families)
        for (const Json& combo : configurations(f)) {
          Job j;
          j.family = f.name;
          j.label = label(f.name, &f, combo);
          j.backend = f.render.backend;
          j.settings = merged(merged(scene.set, f.render.set), combo);
          planner.test(study, scene, std::move(j), f.render.repeats, f.has_reference ? f.reference : study.reference);
        }
      if (!study.has_curve) continue;
      for (int spp : study.curve.spp) {
        Job j;
        j.family = study.curve.name;
        j.curve = true;
        j.label = study.curve.name + " · spp=" + std::to_string(spp);
        j.backend = study.curve.render.backend;
        // Seed 1 unless the curve sets one: its samples independent of the
        // reference's (seed 0), so a curve point with the reference's spp
        // scores that noise, not a copy's 0.
        j.settings = merged(merged(Json{{"seed", 1}}, merged(scene.set, study.curve.render.set)), Json{{"spp", spp}});
        planner.test(study, scene, std::move(j), study.curve.render.repeats, study.reference);
      }
    }
  return planner.done();
}

Json to_json(const Manifest& m) {
  Json jobs = Json::array();
  for (const Job& j : m.jobs) {
    jobs.push_back({{"index", j.index},         {"id", j.id},
                    {"reference", j.reference}, {"study", j.study},
                    {"effect", j.effect},       {"scene", j.scene},
                    {"family", j.family},       {"label", j.label},
                    {"curve", j.curve},         {"scene_file", j.scene_file.string()},
                    {"backend", j.backend},     {"settings", j.settings},
                    {"width", j.width},         {"height", j.height},
                    {"repeats", j.repeats},     {"error_metric", j.error_metric},
                    {"cost_excludes", j.cost_excludes}, {"reference_id", j.reference_id}});
    if (j.sequence()) jobs.back()["frames"] = Json::array({j.first_frame, j.last_frame});
  }
  return {{"format", "duorender-suite-manifest"}, {"version", 1}, {"suite", m.suite},
          {"description", m.description},         {"source", m.source.string()},
          {"quick", m.quick},                     {"hash", m.hash},
          {"jobs", jobs}};
}

Manifest manifest_from_json(const Json& j, const std::string& where) {
  try {
    if (j.at("format") != "duorender-suite-manifest" || j.at("version") != 1)
      throw InputError(where + ": not a duorender-suite-manifest, version 1");
    Manifest m;
    m.suite = j.at("suite").get<std::string>();
    m.description = j.at("description").get<std::string>();
    m.source = j.at("source").get<std::string>();
    m.quick = j.at("quick").get<bool>();
    m.hash = j.at("hash").get<std::string>();
    for (const Json& e : j.at("jobs")) {
      Job job;
      job.index = e.at("index").get<std::size_t>();
      job.id = e.at("id").get<std::string>();
      job.reference = e.at("reference").get<bool>();
      job.study = e.at("study").get<std::string>();
      job.effect = e.at("effect").get<std::string>();
      job.scene = e.at("scene").get<std::string>();
      job.family = e.at("family").get<std::string>();
      job.label = e.at("label").get<std::string>();
      job.curve = e.at("curve").get<bool>();
      job.scene_file = e.at("scene_file").get<std::string>();
      job.backend = e.at("backend").get<std::string>();
      job.settings = e.at("settings");
      job.width = e.at("width").get<int>();
      job.height = e.at("height").get<int>();
      job.repeats = e.at("repeats").get<int>();
      job.error_metric = e.at("error_metric").get<std::string>();
      job.cost_excludes = e.at("cost_excludes").get<std::vector<std::string>>();
      job.reference_id = e.at("reference_id").get<std::string>();
      if (e.contains("frames")) {
        job.first_frame = e.at("frames").at(0).get<int>(), job.last_frame = e.at("frames").at(1).get<int>();
        if (job.first_frame < 0 || job.last_frame < job.first_frame)
          throw InputError(where + ": /jobs/" + std::to_string(m.jobs.size()) + "/frames: expected [first, last], 0 <= first <= last");
      }
      // Ids name files (images/<id>.png, references/<id>.exr): no path may hide in one.
      const std::string at = where + ": /jobs/" + std::to_string(m.jobs.size());
      check_job_id(job.id, at + "/id");
      if (!job.reference_id.empty()) check_job_id(job.reference_id, at + "/reference_id");
      if (job.index != m.jobs.size()) throw InputError(where + ": job " + std::to_string(m.jobs.size()) + " has index " + std::to_string(job.index));
      m.jobs.push_back(std::move(job));
    }
    return m;
  } catch (const Json::exception& e) {
    throw InputError(where + ": malformed manifest (" + e.what() + ")");
  }
}

Manifest read_manifest(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read the manifest");
  const Json j = Json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError(path.string() + ": not valid JSON");
  return manifest_from_json(j, path.string());
}

void write_manifest(const Manifest& m, const fs::path& path) { write_text_atomically(path, to_json(m).dump(1) + "\n"); }

std::vector<std::size_t> parse_job_list(const std::string& text, std::size_t count) {
  std::vector<std::size_t> out;
  std::set<std::size_t> seen;
  auto fail = [&](const std::string& what) -> void {
    throw InputError("--run-jobs " + text + ": " + what + " (the manifest has jobs 0.." + std::to_string(count ? count - 1 : 0) + ")");
  };
  auto number = [&](const std::string& s) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 12) fail("'" + s + "' is not a job index");
    return std::size_t(std::stoull(s));
  };
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    const std::size_t dots = part.find("..");
    const std::size_t a = number(dots == std::string::npos ? part : part.substr(0, dots));
    const std::size_t b = dots == std::string::npos ? a : number(part.substr(dots + 2));
    if (a > b) fail("range " + part + " runs backwards");
    if (b >= count) fail("job " + std::to_string(b) + " does not exist");
    for (std::size_t i = a; i <= b; ++i)
      if (seen.insert(i).second) out.push_back(i);
    start = comma + 1;
  }
  return out;
}

std::string format_job_list(const std::vector<std::size_t>& jobs) {
  std::string s;
  for (std::size_t i = 0; i < jobs.size();) {
    std::size_t end = i;
    while (end + 1 < jobs.size() && jobs[end + 1] == jobs[end] + 1) ++end;
    s += (s.empty() ? "" : ",") + std::to_string(jobs[i]);
    if (end > i) s += ".." + std::to_string(jobs[end]);
    i = end + 1;
  }
  return s;
}

}  // namespace duo::suite
