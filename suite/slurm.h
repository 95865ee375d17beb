#pragma once
// A suite on a Slurm cluster (duorender suite --slurm): a self-describing run
// directory on a file system every node sees, and Slurm's own job arrays and
// dependencies in place of a scheduler of ours.
//   OUT/manifest.json                 the jobs (suite/manifest.h)
//   OUT/slurm/round-R/                one submission (R = 1, then +1 per --resume)
//     references.txt, tests.txt       one slice per line (a --run-jobs list): array task i runs line i + 1
//     references.sbatch, tests.sbatch the arrays; each task runs
//                                     `duorender suite --manifest … --run-jobs SLICE --resume --results
//                                     OUT/results/rR-PHASE-i.jsonl --cache OUT/references`
//     merge.sbatch                    `duorender suite --merge OUT -o OUT`: results.csv, report.html
//     submit.sh                       sbatch references → tests (afterok) → merge (afterok); writes jobs.txt
//     jobs.txt                        after submitting: "references|tests|merge JOBID"
//     logs/                           each task's output, %x-%A_%a.out
// References are an array of their own and the test array depends on it, so
// no two tasks render one reference; tests read them from the cache by
// content hash. A resumed round slices only the jobs without a valid record,
// and a task run again (a requeue) skips the jobs it has already recorded.
#include <filesystem>
#include <string>
#include <vector>

#include "suite/manifest.h"

namespace duo::suite {

struct SlurmOptions {
  std::filesystem::path out;         // the run directory, on a shared file system
  std::string partition;             // sbatch --partition; empty: the cluster's default
  int jobs_per_task = 4;             // manifest jobs per array task
  int max_running = 0;               // array tasks running at once (--array=0-N%M); 0: no limit
  int cpus_per_task = 2;             // sbatch --cpus-per-task (both backends use every CPU they are given)
  std::string time = "01:00:00";     // per task, sbatch --time: [D-]HH:MM:SS, MM:SS or MM
  std::string mem;                   // per task, sbatch --mem, e.g. 4G; empty: the cluster's default
  bool resume = false;               // a new round for the jobs without a record, in an existing run directory
  std::filesystem::path executable;  // this program, as the tasks will run it
  std::filesystem::path working_dir; // where the tasks start (sbatch --chdir)
};

struct SlurmRound {
  int round = 0;
  std::filesystem::path dir;                   // OUT/slurm/round-R
  std::vector<std::string> reference_slices;   // one --run-jobs list per array task
  std::vector<std::string> test_slices;
  std::size_t jobs = 0, recorded = 0;          // the manifest's jobs, and those already recorded
  std::filesystem::path submit_script() const { return dir / "submit.sh"; }
};

// Writes the manifest (or checks it against OUT's) and the round's scripts.
// Throws InputError for a bad option, a run directory of another manifest, or
// an existing Slurm run without `resume`.
SlurmRound write_slurm_round(const Manifest& manifest, const SlurmOptions& options);

// Runs the round's submit.sh (sbatch must be on PATH); returns what it printed.
// Throws RuntimeFailure, with sbatch's own message, when a submission fails.
std::string submit_slurm_round(const SlurmRound& round);

// duorender suite --status: the latest round's tasks, done (every job of the
// slice recorded) or as squeue/sacct report them where those are on PATH,
// and what to run next.
std::string slurm_status(const std::filesystem::path& out);

}  // namespace duo::suite
