#pragma once
// Runs one job of a manifest and records it (suite/results_store.h).
//   reference: renders once (unless references/<id>.exr is already cached),
//     writes the EXR (every channel, with the scene description the shadow
//     metrics need) and a PNG; its record has family "reference" and no error.
//   test: renders `repeats` times (each a complete frame: for the rasterizer,
//     upload and every pass, after one untimed warm-up frame; the passes are
//     timed by raster.pass_clock, the wall clock by default), compares the
//     last image with the reference (common/metrics/comparison.h) and records
//     the median, min and max of each pass, of the cost (the passes the study
//     counts) and of the wall clock, every compare.json number, and the
//     study's error; its image goes to images/<id>.png, with its FLIP heat map
//     against the reference beside it (flip_heatmap_path).
//   a sequence study's job (Job::sequence): the same over its frames. A
//     reference caches references/<id>.<ffff>.exr a frame and an animated
//     PNG; a test's runs each render every frame and time the mean frame,
//     the last run is judged on the pair of sequences
//     (common/report/sequence_comparison.h), its image is the animated PNG
//     and its heat map the temporal instability's (the AO's in an AO study).
#include <filesystem>
#include <map>
#include <string>

#include "suite/manifest.h"
#include "suite/record.h"

namespace duo::suite {

struct RunDirectory {
  std::filesystem::path root;          // the run directory
  std::filesystem::path results_file;  // where records are appended (root/results.jsonl by default)
  std::filesystem::path cache;         // reference images by id (root/references by default)
};

// Throws InputError when the job's reference image is missing (run the
// reference jobs first) or the study's error metric names no number of the
// comparison; what the renderers and loaders throw passes through.
SuiteRecord run_job(const Manifest& manifest, const Job& job, const RunDirectory& dir);

// A test job's FLIP heat map beside its image: images/<id>.flip.png.
inline std::filesystem::path flip_heatmap_path(const std::filesystem::path& image) {
  return std::filesystem::path(image).replace_extension(".flip.png");
}

// A sequence job's heat map (at flip_heatmap_path): the instability its
// study is judged by, the AO's in an AO study and the reprojected one when its
// error is: "temporal[.reprojected].[ao_]instability".
std::string instability_map_key(const std::string& effect, const std::string& error_metric);

// The compare.json numbers as "a.b.c" keys (arrays, definitions and the
// images' metadata left out; nulls dropped).
std::map<std::string, double> flatten_metrics(const nlohmann::json& comparison);
// The value of `key` in `metrics`; a "*" segment matches any one segment and
// the matches are averaged. NaN when nothing matches.
double metric_value(const std::map<std::string, double>& metrics, const std::string& key);

}  // namespace duo::suite
