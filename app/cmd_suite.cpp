// duorender suite: the comparison suite (suite/). Six ways in:
//   suite [SUITE] -o OUT [--quick] [--workers N] [--resume] [--cache DIR]   plan, run, merge, report
//   suite [SUITE] --plan MANIFEST.json [--quick]                           the job manifest only
//   suite --manifest MANIFEST.json --run-jobs LIST -o OUT [--results F]    some jobs (workers, cluster tasks)
//        [--resume]                                                        (skipping those OUT has recorded)
//   suite --merge DIR... -o OUT                                            results and report from run directories
//   suite [SUITE] --slurm OUT [--partition P] [--jobs-per-task K] [--time T] [--mem M] [--resume] [--submit]
//                                                                          a Slurm run directory (suite/slurm.h)
//   suite --status OUT                                                     a Slurm run's progress

#include <cstdio>
#include <memory>
#include <set>

#include "app/commands.h"
#include "common/util/error.h"
#include "common/util/subprocess.h"
#include "suite/manifest.h"
#include "suite/results_store.h"
#include "suite/slurm.h"
#include "suite/suite_file.h"
#include "suite/suite_run.h"

namespace duo::app {
namespace {

namespace fs = std::filesystem;

struct SuiteArgs {
  std::string suite;
  std::string out;
  bool quick = false, resume = false;
  int workers = 1;
  std::string cache;
  std::string plan;
  std::string manifest;
  std::string run_jobs;
  std::string results;
  std::vector<std::string> merge;
  std::string slurm, status;
  suite::SlurmOptions slurm_options;
  bool submit = false;
  std::vector<std::string> studies;  // --studies: only these
};

suite::Manifest planned(const SuiteArgs& a) {
  const fs::path file = a.suite.empty() ? fs::path(DUO_SUITES_DIR) / "default.json" : fs::path(a.suite);
  suite::Suite suite = suite::load_suite(file);
  if (!a.studies.empty()) suite = suite::only_studies(std::move(suite), a.studies);
  return suite::plan(suite, a.quick);
}

int run_suite_command(const SuiteArgs& a) {
  if (!a.merge.empty()) {
    if (a.out.empty()) throw InputError("--merge needs -o OUT_DIR");
    std::vector<fs::path> dirs(a.merge.begin(), a.merge.end());
    const std::size_t n = suite::merge_runs(dirs, a.out);
    std::printf("suite: merged %zu records into %s (results.jsonl, results.csv, report.html)\n", n, a.out.c_str());
    return 0;
  }
  if (!a.run_jobs.empty()) {
    if (a.manifest.empty() || a.out.empty()) throw InputError("--run-jobs needs --manifest MANIFEST.json and -o OUT_DIR");
    const suite::Manifest m = suite::read_manifest(a.manifest);
    const fs::path out(a.out);
    const fs::path results = a.results.empty() ? out / "results.jsonl" : fs::path(a.results);
    fs::create_directories(results.parent_path().empty() ? fs::path(".") : results.parent_path());
    std::vector<std::size_t> jobs = suite::parse_job_list(a.run_jobs, m.jobs.size());
    if (a.resume) {  // a task run again (a requeue) skips what it recorded the first time
      const std::set<std::size_t> have = suite::recorded_jobs(out, m.hash);
      std::erase_if(jobs, [&](std::size_t j) { return have.count(j) > 0; });
    }
    suite::run_jobs(m, jobs, {out, results, a.cache.empty() ? out / "references" : fs::path(a.cache)});
    return 0;
  }
  if (!a.status.empty()) {
    std::fputs(suite::slurm_status(a.status).c_str(), stdout);
    return 0;
  }
  if (a.submit && a.slurm.empty()) throw InputError("--submit needs --slurm OUT_DIR");
  const suite::Manifest m = planned(a);
  std::size_t references = 0;
  for (const suite::Job& j : m.jobs) references += j.reference;
  if (!a.plan.empty()) {
    suite::write_manifest(m, a.plan);
    std::printf("suite '%s'%s: %zu jobs (%zu references, %zu tests), manifest %s written to %s\n", m.suite.c_str(),
                m.quick ? " (quick)" : "", m.jobs.size(), references, m.jobs.size() - references, m.hash.c_str(),
                a.plan.c_str());
    return 0;
  }
  if (!a.slurm.empty()) {
    suite::SlurmOptions o = a.slurm_options;
    o.out = fs::absolute(a.slurm);
    o.resume = a.resume;
    o.executable = this_executable();
    o.working_dir = fs::current_path();
    const suite::SlurmRound r = suite::write_slurm_round(m, o);
    std::printf("suite '%s'%s: %zu jobs, %zu recorded before; round %d: %zu reference task(s), %zu test task(s), "
                "then the merge, in %s\n",
                m.suite.c_str(), m.quick ? " (quick)" : "", r.jobs, r.recorded, r.round, r.reference_slices.size(),
                r.test_slices.size(), r.dir.c_str());
    if (a.submit)
      std::fputs(suite::submit_slurm_round(r).c_str(), stdout);
    else
      std::printf("submit with: %s\n", r.submit_script().c_str());
    std::printf("progress: duorender suite --status %s\n", o.out.c_str());
    return 0;
  }
  if (a.out.empty()) throw InputError("suite: -o OUT_DIR is required (or --plan MANIFEST.json, or --slurm OUT_DIR)");
  const suite::RunSummary s = suite::run_suite(
      m, {.out = a.out, .cache = a.cache, .workers = a.workers, .resume = a.resume, .executable = this_executable()});
  std::printf("suite '%s'%s: %zu jobs (%zu run, %zu kept from before) in %.1f s; %s/report.html\n", m.suite.c_str(),
              m.quick ? " (quick)" : "", s.jobs, s.ran, s.kept, s.seconds, a.out.c_str());
  return 0;
}

}  // namespace

Subcommand add_suite_command(CLI::App& app) {
  auto a = std::make_shared<SuiteArgs>();
  CLI::App* cmd = app.add_subcommand("suite", "Render scenes with many rasterizer configurations and ray-traced "
                                              "references; time, compare and report speed against error");
  cmd->add_option("suite", a->suite, "Suite file (duorender-suite JSON; default: the bundled suites/default.json)");
  cmd->add_option("-o,--output", a->out, "Run directory: manifest, results.jsonl, results.csv, images, report.html");
  cmd->add_option("--studies", a->studies, "Only these studies of the suite, by name (comma-separated)")->delimiter(',');
  cmd->add_flag("--quick", a->quick, "The quick variant: each sweep's first and last values, half-size images, one run per job");
  cmd->add_option("--workers", a->workers, "Worker processes (default 1: timings undisturbed by one another)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--resume", a->resume, "Keep the run directory's valid results and run only the jobs without one "
                                      "(with --slurm: a new round of them; with --run-jobs: the listed ones without one)");
  cmd->add_option("--cache", a->cache, "Reference image cache (default OUT/references); shared by runs that name it");
  cmd->add_option("--plan", a->plan, "Write the job manifest to this file and stop");
  cmd->add_option("--manifest", a->manifest, "The manifest the --run-jobs indices refer to");
  cmd->add_option("--run-jobs", a->run_jobs, "Run these jobs of --manifest: indices and ranges, e.g. 0..9,12");
  cmd->add_option("--results", a->results, "With --run-jobs: append records to this file (default OUT/results.jsonl)");
  cmd->add_option("--merge", a->merge, "Merge the results of these run directories into -o OUT")->expected(1, -1);
  cmd->add_option("--slurm", a->slurm, "Write a Slurm run directory (manifest, job-array scripts, merge job) here");
  cmd->add_option("--partition", a->slurm_options.partition, "--slurm: the partition (default: the cluster's)");
  cmd->add_option("--jobs-per-task", a->slurm_options.jobs_per_task, "--slurm: manifest jobs per array task")
      ->capture_default_str();
  cmd->add_option("--max-running", a->slurm_options.max_running,
                  "--slurm: array tasks running at once (0: no limit)")->capture_default_str();
  cmd->add_option("--cpus-per-task", a->slurm_options.cpus_per_task, "--slurm: CPUs per task")->capture_default_str();
  cmd->add_option("--time", a->slurm_options.time, "--slurm: each task's time limit, [D-]HH:MM:SS")->capture_default_str();
  cmd->add_option("--mem", a->slurm_options.mem, "--slurm: each task's memory, e.g. 4G (default: the cluster's)");
  cmd->add_flag("--submit", a->submit, "--slurm: submit with sbatch and print the job ids");
  cmd->add_option("--status", a->status, "A Slurm run directory's progress: tasks done, running, failed");
  return {cmd, [a] { return run_suite_command(*a); }};
}

}  // namespace duo::app
