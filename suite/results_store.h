#pragma once
// Where a suite run keeps its results (a run directory):
//   manifest.json            the jobs (suite/manifest.h)
//   results.jsonl            one SuiteRecord per line, appended as each job ends
//   results/*.jsonl          the same, one file per task when tasks name their own (--results)
//   references/<id>.exr|png  reference images by content hash (the cache)
//   images/<id>.png          each test job's tone-mapped image
//   results.csv, report.html written by the merge
// An append is one write(2) of the whole line under an exclusive flock, so
// concurrent local workers never interleave, and a run killed mid-write
// leaves at most one torn last line, which readers skip (and --resume redoes;
// the next append starts a new line after it).
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "suite/manifest.h"
#include "suite/record.h"

namespace duo::suite {

void append_record(const std::filesystem::path& file, const SuiteRecord& record);

struct LoadedRecords {
  std::vector<SuiteRecord> records;  // by job index, one per job (the first valid one found)
  int torn_lines = 0;                // lines that were not a record (an interrupted write)
  int other_manifest = 0;            // records of another manifest, left out
  // Jobs whose records were all left out because an output they list is missing
  // or not what they recorded (suite/run_files.h): job → "file:line: path:
  // why", and those outputs.
  std::map<std::size_t, std::string> damage;
  std::vector<std::filesystem::path> damaged_files;
};

// Every valid record under `run_dir` (results.jsonl and results/*.jsonl) whose
// manifest hash is `manifest_hash`: its outputs re-verified (size, then hash).
// InputError naming the file, line and field for a record whose id or paths
// are not safe (suite/run_files.h).
LoadedRecords load_records(const std::filesystem::path& run_dir, const std::string& manifest_hash);
// The job indices of those records: what --resume keeps.
std::set<std::size_t> recorded_jobs(const std::filesystem::path& run_dir, const std::string& manifest_hash);

// The jobs of `manifest` without a record under `run_dir`, references and tests apart, in manifest order.
struct UnrecordedJobs {
  std::vector<std::size_t> references, tests;
  std::size_t recorded = 0;  // the jobs that have one
  std::vector<std::filesystem::path> damaged;  // the damaged outputs of the others (to remove before they run again)
};
UnrecordedJobs unrecorded_jobs(const Manifest& manifest, const std::filesystem::path& run_dir);

// Whether `run_dir` holds a run of `manifest` already (its manifest.json);
// InputError when it holds a run of another manifest: results never mix.
bool holds_run_of(const Manifest& manifest, const std::filesystem::path& run_dir);

// results.jsonl and results.csv of `records`, written atomically (the merge).
void write_results(const std::filesystem::path& run_dir, const std::vector<SuiteRecord>& records);

}  // namespace duo::suite
