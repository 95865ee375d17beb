#pragma once
// The job manifest: a suite expanded into independent jobs (duorender suite
// --plan). References come first, one per distinct (scene, backend, settings)
// by content hash, then every configuration of every family on every scene of
// its study, then the study's curve. A job needs nothing but the manifest and,
// for a test job, its reference's image: no shared mutable state, so any
// subset runs anywhere (--run-jobs) and results merge by job index.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "suite/suite_file.h"

namespace duo::suite {

struct Job {
  std::size_t index = 0;
  std::string id;          // content hash of the scene's content, backend, settings and size
  bool reference = false;  // a reference render (its image is what test jobs compare with)
  std::string study, effect, scene, family, label;
  bool curve = false;
  std::filesystem::path scene_file;
  std::string backend;
  nlohmann::json settings = nlohmann::json::object();  // renderer settings and scene overrides (--set keys)
  int width = 0, height = 0;
  int repeats = 1;
  std::string error_metric;
  std::vector<std::string> cost_excludes;
  std::string reference_id;  // test jobs: the reference job's id
  // A sequence study's job: the animation's frames first_frame..last_frame,
  // both inclusive; -1: one still frame (the scene unposed).
  int first_frame = -1, last_frame = -1;
  bool sequence() const { return first_frame >= 0; }
  int frame_count() const { return sequence() ? last_frame - first_frame + 1 : 1; }
};

struct Manifest {
  std::string suite, description;
  std::filesystem::path source;  // the suite file
  bool quick = false;
  std::string hash;              // over every job: records carry it, the merge checks it
  std::vector<Job> jobs;

  const Job* reference(const std::string& id) const;  // null when no reference job has this id
};

// Expands the suite; loads each scene (with its overrides) once per distinct
// override set to hash its content. Throws InputError for a scene that does
// not load, naming the suite, the study and the scene.
Manifest plan(const Suite& suite, bool quick);

nlohmann::json to_json(const Manifest& m);
Manifest manifest_from_json(const nlohmann::json& j, const std::string& where);  // InputError when malformed
Manifest read_manifest(const std::filesystem::path& path);
void write_manifest(const Manifest& m, const std::filesystem::path& path);  // atomically

// "0..9,12,15..20" → indices (each < count, in the order given, no repeats).
// Throws InputError naming the text.
std::vector<std::size_t> parse_job_list(const std::string& text, std::size_t count);
// The inverse, with runs of consecutive indices as ranges: {0,1,2,5} → "0..2,5".
std::string format_job_list(const std::vector<std::size_t>& jobs);

}  // namespace duo::suite
