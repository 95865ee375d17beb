#pragma once
// One job's result: a line of results.jsonl. Written by the job runner
// (suite/job_runner.h), read by the merge, the analysis and the report.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/util/spread.h"
#include "suite/run_files.h"

namespace duo::suite {

// A time over the job's repeated runs (common/util/spread.h), milliseconds.
using duo::Spread;

struct PassSpread {
  std::string name;  // the renderer's pass name ("gbuffer", "shadow.sun", "trace", …)
  Spread ms;
};

struct SuiteRecord {
  std::size_t job = 0;       // index in the manifest
  std::string id;            // the job's content hash (32 hex digits)
  std::string manifest;      // the manifest's hash: records of different suites never mix
  std::string study;         // the study it belongs to ("shadow", "ao", …)
  std::string effect;        // what the study's error measures: "shadow", "ao", "reflection", "beauty"
  std::string scene;         // the scene's name in the suite ("acne-grazing")
  std::string family;        // the technique family ("pcf", "ssao", "pathtrace")
  std::string label;         // the configuration, readable ("pcf · shadow.pcf_size=3 · shadow.resolution=1024")
  bool curve = false;        // a point of the study's ray-traced error-vs-time curve (e.g. the path tracer's spp)
  std::string backend;       // "raster", "raytrace", "ao", "pathtrace"
  nlohmann::json settings = nlohmann::json::object();  // the renderer settings and scene overrides it ran with
  int width = 0, height = 0;
  int repeats = 0;           // timed runs
  Spread cost_ms;            // the study's cost: the sum of its counted passes per run (setup passes excluded)
  Spread total_ms;           // the renderer's wall clock per run, everything included
  std::vector<PassSpread> passes;
  std::map<std::string, double> metrics;  // flattened compare.json numbers: "beauty.flip", "shadow.sun.acne_rate", …
  std::string error_metric;  // the study's error key ("shadow.*.visibility_rmse": the mean over lights)
  double error = 0.0;        // that key's value here; lower is better
  std::string image;         // the image's tone-mapped PNG, relative to the run directory (run_files.h)
  // Every output the job left in the run directory (its image, a test's FLIP
  // heat map, a reference's EXR when the cache is the run's own), by path
  // relative to it: size and hash, so --resume and the report can tell the
  // files are whole. Empty in records from before this field ("files" absent):
  // their image is then only checked to be a regular file.
  std::map<std::string, FileDigest> files;
  std::string reference;     // the reference job's id
  int frames = 0;            // a sequence study's frames (its image an animated PNG, its heat map the
                             // temporal instability's, its times the mean frame's); 0: a still frame
  std::string device;        // the renderer's device string
  // How the passes were timed: "wall" (the steady clock, closed by glFinish on
  // the rasterizer: raster/gl/timer.h) or "gpu_query" (GL timer queries).
  std::string pass_clock = "wall";
};

nlohmann::json to_json(const SuiteRecord& r);
// Throws InputError naming `where` for a malformed record.
SuiteRecord record_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace duo::suite
