#include "suite/results_store.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

#include "common/util/atomic_file.h"
#include "common/util/error.h"
#include "suite/run_files.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;

// An RFC 4180 field (quoted when it holds a comma, a quote, CR or LF), made
// safe for spreadsheets (OWASP "CSV Injection"): a text starting with = + - @,
// a tab or CR is run as a formula by Excel, LibreOffice and Sheets, so it is
// prefixed with ' (shown as text) and quoted.
std::string csv_field(const std::string& s) {
  const bool formula = !s.empty() && std::string_view("=+-@\t\r").find(s[0]) != std::string_view::npos;
  if (!formula && s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = formula ? "\"'" : "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_number(double x) {
  if (!std::isfinite(x)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// The outputs `r` lists under `run_dir` that are missing or not what it
// recorded, each with why; for a record from before digests, its image unless
// it is a regular file.
std::vector<std::pair<fs::path, std::string>> damaged_outputs(const fs::path& run_dir, const SuiteRecord& r,
                                                              const std::string& where) {
  std::vector<std::pair<fs::path, std::string>> bad;
  for (const auto& [file, digest] : r.files) {
    const fs::path p = inside(run_dir, file, where + ": files");
    if (std::string why = digest_mismatch(p, digest); !why.empty()) bad.emplace_back(p, std::move(why));
  }
  if (r.files.empty() && !r.image.empty()) {
    const fs::path p = inside(run_dir, r.image, where + ": image");
    if (!fs::is_regular_file(p)) bad.emplace_back(p, "missing or not a regular file");
  }
  return bad;
}

// A job's first damaged record: what is wrong, and its damaged outputs.
using Damage = std::map<std::size_t, std::pair<std::string, std::vector<fs::path>>>;

void read_file(const fs::path& run_dir, const fs::path& path, const std::string& hash,
               std::map<std::size_t, SuiteRecord>& out, Damage& damage, LoadedRecords& loaded) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) {
      ++loaded.torn_lines;
      continue;
    }
    const std::string where = path.string() + ":" + std::to_string(n);
    SuiteRecord r;
    try {
      r = record_from_json(j, where);
    } catch (const InputError&) {
      ++loaded.torn_lines;
      continue;
    }
    if (r.manifest != hash) {
      ++loaded.other_manifest;
      continue;
    }
    if (out.count(r.job)) continue;  // the first valid record of a job wins
    // A path that leaves the run directory is refused (InputError), not skipped: no run writes one.
    check_job_id(r.id, where + ": id");
    if (!r.image.empty()) relative_run_path(r.image, where + ": image");
    for (const auto& [file, digest] : r.files) relative_run_path(file, where + ": files");
    if (const auto bad = damaged_outputs(run_dir, r, where); !bad.empty()) {
      auto& [why, files] = damage[r.job];
      if (why.empty()) why = where + ": " + bad.front().first.string() + ": " + bad.front().second;
      for (const auto& [file, reason] : bad) files.push_back(file);
      continue;
    }
    out.emplace(r.job, std::move(r));
  }
}

}  // namespace

void append_record(const fs::path& file, const SuiteRecord& record) {
  std::string line = to_json(record).dump() + "\n";
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw RuntimeFailure(file.string() + ": cannot open for appending: " + std::strerror(errno));
  ::flock(fd, LOCK_EX);
  // After a torn last line (a run killed mid-write) start a new line, so this record stays whole.
  char last = '\n';
  const off_t size = ::lseek(fd, 0, SEEK_END);
  if (size > 0 && ::pread(fd, &last, 1, size - 1) == 1 && last != '\n') line.insert(line.begin(), '\n');
  const ssize_t written = ::write(fd, line.data(), line.size());
  const bool ok = written == ssize_t(line.size()) && ::fsync(fd) == 0;
  const int error = errno;
  ::flock(fd, LOCK_UN);
  ::close(fd);
  if (!ok) throw RuntimeFailure(file.string() + ": cannot append a result: " + std::strerror(error));
}

LoadedRecords load_records(const fs::path& run_dir, const std::string& manifest_hash) {
  std::vector<fs::path> files;
  if (fs::exists(run_dir / "results.jsonl")) files.push_back(run_dir / "results.jsonl");
  if (fs::is_directory(run_dir / "results")) {
    std::vector<fs::path> task_files;
    for (const auto& e : fs::directory_iterator(run_dir / "results"))
      if (e.is_regular_file() && e.path().extension() == ".jsonl") task_files.push_back(e.path());
    std::sort(task_files.begin(), task_files.end());
    files.insert(files.end(), task_files.begin(), task_files.end());
  }
  LoadedRecords loaded;
  std::map<std::size_t, SuiteRecord> by_job;
  Damage damage;
  for (const fs::path& f : files) read_file(run_dir, f, manifest_hash, by_job, damage, loaded);
  // A damaged record that a later valid one replaced (the job run again) is no damage: its files are the new ones.
  for (auto& [job, d] : damage) {
    if (by_job.count(job)) continue;
    loaded.damage.emplace(job, std::move(d.first));
    loaded.damaged_files.insert(loaded.damaged_files.end(), d.second.begin(), d.second.end());
  }
  for (auto& [job, r] : by_job) loaded.records.push_back(std::move(r));
  return loaded;
}

std::set<std::size_t> recorded_jobs(const fs::path& run_dir, const std::string& manifest_hash) {
  std::set<std::size_t> jobs;
  for (const SuiteRecord& r : load_records(run_dir, manifest_hash).records) jobs.insert(r.job);
  return jobs;
}

UnrecordedJobs unrecorded_jobs(const Manifest& m, const fs::path& run_dir) {
  LoadedRecords loaded = load_records(run_dir, m.hash);
  std::set<std::size_t> have;
  for (const SuiteRecord& r : loaded.records) have.insert(r.job);
  UnrecordedJobs out;
  out.recorded = have.size();
  out.damaged = std::move(loaded.damaged_files);
  for (const Job& j : m.jobs)
    if (!have.count(j.index)) (j.reference ? out.references : out.tests).push_back(j.index);
  return out;
}

bool holds_run_of(const Manifest& m, const fs::path& run_dir) {
  const fs::path path = run_dir / "manifest.json";
  if (!fs::exists(path)) return false;
  const Manifest old = read_manifest(path);
  if (old.hash != m.hash)
    throw InputError(run_dir.string() + " holds a run of another manifest (suite '" + old.suite + "', " + old.hash +
                     "): choose another directory or remove it");
  return true;
}

void write_results(const fs::path& run_dir, const std::vector<SuiteRecord>& records) {
  std::string jsonl;
  for (const SuiteRecord& r : records) jsonl += to_json(r).dump() + "\n";
  write_text_atomically(run_dir / "results.jsonl", jsonl);

  // The CSV: one row per job, the fixed columns then every metric any record has.
  std::set<std::string> metric_names;
  for (const SuiteRecord& r : records)
    for (const auto& [name, value] : r.metrics) metric_names.insert(name);
  std::string csv =
      "job,id,study,effect,scene,family,label,image,curve,backend,width,height,repeats,cost_ms_median,cost_ms_min,"
      "cost_ms_max,total_ms_median,error_metric,error";
  for (const std::string& m : metric_names) csv += "," + csv_field(m);
  csv += "\n";
  for (const SuiteRecord& r : records) {
    csv += std::to_string(r.job) + "," + csv_field(r.id) + "," + csv_field(r.study) + "," + csv_field(r.effect) + "," +
           csv_field(r.scene) + "," + csv_field(r.family) + "," + csv_field(r.label) + "," + csv_field(r.image) + "," +
           (r.curve ? "1" : "0") + "," + csv_field(r.backend) + "," +
           std::to_string(r.width) + "," + std::to_string(r.height) + "," + std::to_string(r.repeats) + "," +
           csv_number(r.cost_ms.median) + "," + csv_number(r.cost_ms.min) + "," + csv_number(r.cost_ms.max) + "," +
           csv_number(r.total_ms.median) + "," + csv_field(r.error_metric) + "," + csv_number(r.error);
    for (const std::string& m : metric_names) {
      const auto it = r.metrics.find(m);
      csv += "," + (it == r.metrics.end() ? std::string() : csv_number(it->second));
    }
    csv += "\n";
  }
  write_text_atomically(run_dir / "results.csv", csv);
}

}  // namespace duo::suite
