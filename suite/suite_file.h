#pragma once
// A suite file (suites/*.json, "format": "duorender-suite"): which scenes, and
// per study the technique families swept over them, the reference each is
// judged against, the error that judges it and the ray-traced curve drawn on
// the same axes. suite/manifest.h expands it into jobs.
//
//   {"format": "duorender-suite", "version": 1, "name": "default", "description": "…",
//    "repeats": 3,                                  timed runs per job (median, min, max)
//    "scenes": {"acne-grazing": {"file": "../scenes/acne-grazing.json",   relative to the suite file
//                                "width": 256, "height": 256, "set": {KEY: VALUE}}},
//    "studies": [{
//      "name": "shadow", "effect": "shadow",        effect: shadow | ao | reflection | beauty
//      "scenes": ["acne-grazing"],
//      "error": "shadow.*.visibility_rmse",          a compare.json number; * = the mean over lights
//      "cost_excludes": [regex, …],                  pass names left out of the cost (default below)
//      "reference": {"backend": "raytrace", "set": {…}},
//      "families": [{"name": "pcf", "backend": "raster", "set": {"shadow.filter": "pcf"},
//                    "sweep": {"shadow.pcf_size": [3, 5], "shadow.resolution": [512, 2048]},
//                    "reference": {…},           optional, replaces the study's
//                    "repeats": 1}],              optional, replaces the suite's (long renders)
//      "curve": {"name": "pathtrace", "backend": "pathtrace", "set": {…}, "spp": [1, 4, 16], "repeats": 1},
//      "frames": "all"}]}                            optional: a sequence study (below)
//
// A sequence study ("frames": all, N or A..B of its scenes' animation) renders
// every job as those frames, reference and test alike, and judges the pair of
// sequences (common/report/sequence_comparison.h): its error may be
// temporal.instability, temporal.ao_instability, shadow.*.flip_rate,
// shadow.*.missed_flip_rate, their reprojected forms (temporal.reprojected.…,
// shadow.*.reprojected_flip_rate: common/metrics/temporal.h) or a frame
// metric's mean over the frames (mean.beauty.flip); its cost is the
// mean frame's; a curve's points are sequences too.
//
// A curve renders with seed 1 unless its `set` names one, so its samples are
// independent of its reference's (seed 0). A shadow study takes no curve: every
// integrator traces visibility exactly, so it would score 0 there.
//
// KEY is a renderer setting (shadow.resolution) or a scene value (lights.sun.angular_radius_deg),
// as `duorender render --set` takes them. A sweep is the Cartesian product of its lists.
// --quick keeps the first and last value of every list (sweep and spp), halves image
// sizes (at least 16 pixels), runs each job once and divides a reference's spp by 4.
//
// Every field is declared once (suite_file.cpp) and read through its
// declaration, so the errors share --set's words and `duorender settings
// --suite` lists each field with its type, range and default.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/util/setting_spec.h"

namespace duo::suite {

struct RenderSpec {
  std::string backend = "raster";  // raster | raytrace | ao | pathtrace
  nlohmann::json set = nlohmann::json::object();
  int repeats = 0;                 // timed runs; 0: the suite's
};

struct SuiteScene {
  std::string name;
  std::filesystem::path file;  // absolute
  int width = 0, height = 0;   // 0: the scene file's
  nlohmann::json set = nlohmann::json::object();
};

struct Family {
  std::string name;
  RenderSpec render;  // backend and the settings every configuration shares
  std::vector<std::pair<std::string, std::vector<nlohmann::json>>> sweep;  // in file order
  bool has_reference = false;
  RenderSpec reference;
};

struct Curve {
  std::string name;
  RenderSpec render;
  std::vector<int> spp;
};

struct Study {
  std::string name, effect, error;
  std::vector<std::string> scenes;
  // The cost is the per-frame work: one-time preparation (shader builds and
  // warm-ups, *_setup; the BVH build) and the image's readback are left out.
  std::vector<std::string> cost_excludes{"_setup$", "^readback$", "^bvh_build$"};
  RenderSpec reference;
  std::vector<Family> families;
  bool has_curve = false;
  Curve curve;
  std::string frames;  // a sequence study's frames (all, N or A..B); empty: one still frame
};

struct Suite {
  std::filesystem::path source;
  std::string name, description;
  int repeats = 3;
  std::vector<SuiteScene> scenes;
  std::vector<Study> studies;

  const SuiteScene& scene(const std::string& name) const;
};

// Throws InputError naming the file and the JSON path for anything malformed:
// unknown keys, a study naming a scene the suite lacks, an empty sweep list,
// an unknown backend or effect, a repeat count outside 1…100.
Suite load_suite(const std::filesystem::path& path);

// The suite with only the studies named (in the suite's order): --studies.
// Throws InputError naming an unknown study and listing the suite's.
Suite only_studies(Suite suite, const std::vector<std::string>& names);

// The --quick variant, as described above.
Suite quick_variant(Suite suite);

// The fields of a suite file, by the JSON path of the object that holds them.
std::vector<SettingGroup> suite_fields();

}  // namespace duo::suite
