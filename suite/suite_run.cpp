#include "suite/suite_run.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "common/util/atomic_file.h"
#include "common/util/error.h"
#include "common/util/interrupt_cleanup.h"
#include "common/util/subprocess.h"
#include "suite/results_store.h"
#include "suite/run_files.h"
#include "suite/suite_report.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

RunDirectory run_directory(const RunOptions& o) {
  return {o.out, o.out / "results.jsonl", o.cache.empty() ? o.out / "references" : o.cache};
}

// "suite: 12/140 jobs  35 s elapsed, ETA 6 min" on stderr, rewritten in place, on a terminal only.
class ProgressLine {
 public:
  explicit ProgressLine(std::size_t total) : total_(total), on_(total > 0 && ::isatty(STDERR_FILENO)) {}
  ~ProgressLine() {
    if (on_ && shown_) std::fprintf(stderr, "\r%70s\r", "");
  }
  void show(std::size_t done, const std::string& now) {
    if (!on_) return;
    const double s = seconds_since(start_);
    const double eta = done ? s * double(total_ - done) / double(done) : 0.0;
    std::fprintf(stderr, "\rsuite: %zu/%zu jobs  %.0f s elapsed, ETA %.0f s  %-30.30s", done, total_, s, eta, now.c_str());
    shown_ = true;
  }

 private:
  const std::size_t total_;
  const bool on_;
  bool shown_ = false;
  const Clock::time_point start_ = Clock::now();
};

std::size_t count_lines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

// Copies the outputs of `r` from run directory `from` into `to`, so the merged
// report shows them; every path checked (run_files.h). What `to` holds as
// recorded already stays.
void copy_outputs(const SuiteRecord& r, const fs::path& from, const fs::path& to) {
  const std::string where = from.string() + ": the record of job " + std::to_string(r.job);
  std::vector<std::pair<std::string, std::optional<FileDigest>>> files(r.files.begin(), r.files.end());
  if (r.files.empty() && !r.image.empty())  // a record from before digests: its image and heat map, unverified
    for (const fs::path& f : {fs::path(r.image), flip_heatmap_path(r.image)})
      files.emplace_back(f.generic_string(), std::nullopt);
  for (const auto& [file, digest] : files) {
    const fs::path source = inside(from, file, where), target = inside(to, file, where);
    if (source == target || (digest ? digest_mismatch(target, *digest).empty() : fs::exists(target))) continue;
    const std::optional<std::string> bytes = read_bounded(source, kMaxRunFileBytes, where);
    if (!bytes) continue;  // an old record's heat map that was never written (a reference's)
    fs::create_directories(target.parent_path());
    write_text_atomically(target, *bytes);
  }
}

// One phase on `workers` processes: job k goes to worker k mod workers.
void run_phase(const Manifest& m, const std::vector<std::size_t>& jobs, const RunOptions& o, const fs::path& manifest_path,
               ProgressLine& progress, std::size_t done_before) {
  if (jobs.empty()) return;
  const RunDirectory dir = run_directory(o);
  if (o.workers <= 1) {
    std::size_t done = done_before;
    for (std::size_t j : jobs) {
      progress.show(done, m.jobs[j].label);
      run_job(m, m.jobs[j], dir);
      ++done;
    }
    return;
  }
  const std::size_t lines_before = count_lines(dir.results_file);
  std::map<pid_t, ForwardedInterrupt> running;  // the workers; a SIGTERM to this process ends them too
  for (int w = 0; w < o.workers && std::size_t(w) < jobs.size(); ++w) {
    std::vector<std::size_t> mine;
    for (std::size_t k = std::size_t(w); k < jobs.size(); k += std::size_t(o.workers)) mine.push_back(jobs[k]);
    const DeferredInterrupts deferred;  // a signal between the start and the registration waits for both
    const pid_t pid = start_process({o.executable.string(), "suite", "--manifest", manifest_path.string(), "--run-jobs",
                                     format_job_list(mine), "-o", o.out.string(), "--cache", dir.cache.string()},
                                    {}, ParentDeath::terminate);  // a SIGKILLed suite takes its workers with it
    running.try_emplace(pid, pid);
  }
  int failed = 0;
  while (!running.empty()) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      running.erase(pid);  // reaped: its pid may be reused
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed;
      continue;
    }
    progress.show(done_before + count_lines(dir.results_file) - lines_before, "");
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  if (failed) throw RuntimeFailure(std::to_string(failed) + " suite worker process(es) failed (their errors are above)");
}

}  // namespace

void run_jobs(const Manifest& manifest, const std::vector<std::size_t>& jobs, const RunDirectory& dir) {
  ProgressLine progress(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    progress.show(i, manifest.jobs[jobs[i]].label);
    run_job(manifest, manifest.jobs[jobs[i]], dir);
  }
}

RunSummary run_suite(const Manifest& m, const RunOptions& o) {
  const Clock::time_point start = Clock::now();
  fs::create_directories(o.out);
  const fs::path manifest_path = o.out / "manifest.json";
  holds_run_of(m, o.out);
  remove_stale_temporaries(o.out);  // of killed runs (SIGKILL cleans up nothing); a live writer's stay
  write_manifest(m, manifest_path);
  const RunDirectory dir = run_directory(o);
  if (!o.resume) {  // a fresh run of the same manifest: new records, the cached references kept
    fs::remove(dir.results_file);
    fs::remove_all(o.out / "results");
  }
  const UnrecordedJobs todo = unrecorded_jobs(m, o.out);
  std::error_code ignored;
  // Damaged outputs go before their jobs run again: a reference would take a truncated EXR for cached.
  for (const fs::path& file : todo.damaged) fs::remove(file, ignored);

  RunSummary summary;
  summary.jobs = m.jobs.size();
  summary.kept = todo.recorded;
  summary.ran = todo.references.size() + todo.tests.size();
  {
    ProgressLine progress(summary.ran);
    run_phase(m, todo.references, o, manifest_path, progress, 0);
    run_phase(m, todo.tests, o, manifest_path, progress, todo.references.size());
  }
  summary.seconds = seconds_since(start);
  merge_runs({o.out}, o.out, summary.seconds);
  return summary;
}

std::size_t merge_runs(const std::vector<fs::path>& dirs, const fs::path& out, double seconds) {
  if (dirs.empty()) throw InputError("--merge: no run directory given");
  const Manifest m = read_manifest(dirs.front() / "manifest.json");
  fs::create_directories(out);
  std::vector<SuiteRecord> records;
  std::set<std::size_t> have;
  int torn = 0;
  std::map<std::size_t, std::string> damage;  // job left out → why (unless another directory has it whole)
  for (const fs::path& d : dirs) {
    if (d != dirs.front() && read_manifest(d / "manifest.json").hash != m.hash)
      throw InputError(d.string() + ": a run of another manifest than " + dirs.front().string() +
                       "'s (results of different suite versions never mix)");
    LoadedRecords loaded = load_records(d, m.hash);
    torn += loaded.torn_lines;
    damage.insert(loaded.damage.begin(), loaded.damage.end());
    for (SuiteRecord& r : loaded.records) {
      if (!have.insert(r.job).second) continue;
      copy_outputs(r, d, out);  // the images (and heat maps) travel with their records
      records.push_back(std::move(r));
    }
  }
  std::sort(records.begin(), records.end(), [](const SuiteRecord& a, const SuiteRecord& b) { return a.job < b.job; });
  if (torn) std::fprintf(stderr, "suite: %d unreadable result line(s) skipped (an interrupted write; --resume redoes the job)\n", torn);
  std::erase_if(damage, [&](const auto& d) { return have.count(d.first) > 0; });
  if (!damage.empty())
    std::fprintf(stderr, "suite: %zu job(s) left out, an output missing or not as recorded (--resume runs them again), "
                 "first %s\n", damage.size(), damage.begin()->second.c_str());
  fs::create_directories(out);
  if (!fs::exists(out / "manifest.json")) write_manifest(m, out / "manifest.json");
  write_results(out, records);
  SuiteReportInput input;
  input.name = m.suite;
  input.description = m.description;
  input.manifest = m.hash;
  input.records = records;
  input.run_dir = out;
  if (seconds >= 0.0) input.run_s = seconds;
  write_text_atomically(out / "report.html", suite_report_html(input));
  return records.size();
}

}  // namespace duo::suite
