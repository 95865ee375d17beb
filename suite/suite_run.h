#pragma once
// Running a manifest locally: the references first, then the test jobs, each
// phase on `workers` processes (this executable again, `duorender suite
// --manifest M --run-jobs LIST`, jobs dealt round-robin) or in this process
// when workers = 1; then the merge. --resume keeps the valid records of the
// run directory (their outputs whole, as recorded: results_store.h) and runs
// only the jobs that have none, removing a damaged output first. Every run
// starts by removing the temporaries of killed runs (run_files.h). The
// workers are tied to this process: SIGTERM forwarded, and sent to them when
// it dies, even by SIGKILL.
#include <filesystem>
#include <string>
#include <vector>

#include "suite/job_runner.h"
#include "suite/manifest.h"

namespace duo::suite {

struct RunOptions {
  std::filesystem::path out;              // the run directory
  std::filesystem::path cache;            // reference cache; empty: out/references
  int workers = 1;                        // processes; 1 = this one (timings are then undisturbed)
  bool resume = false;
  std::filesystem::path executable;       // this program, for the worker processes
};

struct RunSummary {
  std::size_t jobs = 0, ran = 0, kept = 0;  // kept: records found by --resume
  double seconds = 0.0;                     // wall clock of the whole run
};

// Throws InputError when `out` holds a run of another manifest, or (without
// resume) when a job fails; RuntimeFailure when a worker process fails.
RunSummary run_suite(const Manifest& manifest, const RunOptions& options);

// Runs the listed jobs here, appending their records (--run-jobs). Shows a
// progress line with ETA on stderr when it is a terminal.
void run_jobs(const Manifest& manifest, const std::vector<std::size_t>& jobs, const RunDirectory& dir);

// The run directories' records (every directory's manifest must have the same
// hash), written to `out` as results.jsonl, results.csv and report.html, with
// the outputs they list copied along; a job whose outputs are damaged is left
// out (said on stderr). InputError for a record naming a path outside its run.
// Returns the number of records; the report's run time is `seconds` (< 0:
// unknown). Throws InputError for a missing or different manifest.
std::size_t merge_runs(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out,
                       double seconds = -1.0);

}  // namespace duo::suite
