#include "suite/slurm.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "common/util/atomic_file.h"
#include "common/util/error.h"
#include "common/util/subprocess.h"
#include "suite/results_store.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPhases[] = {"references", "tests"};

// 'text' for bash: single quotes, each ' as '\''.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void check(const SlurmOptions& o) {
  auto bad = [](const std::string& option, const std::string& value, const std::string& why) {
    throw InputError("--" + option + " " + value + ": " + why);
  };
  if (o.jobs_per_task < 1) bad("jobs-per-task", std::to_string(o.jobs_per_task), "must be at least 1");
  if (o.max_running < 0) bad("max-running", std::to_string(o.max_running), "must be 0 (no limit) or more");
  if (o.cpus_per_task < 1) bad("cpus-per-task", std::to_string(o.cpus_per_task), "must be at least 1");
  // sbatch's own time formats: MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS.
  static const std::regex time(R"(\d+(:\d{1,2}){0,2}|\d+-\d{1,2}(:\d{1,2}){0,2})");
  if (!std::regex_match(o.time, time)) bad("time", o.time, "is not a Slurm time ([D-]HH:MM:SS, MM:SS or MM)");
  static const std::regex mem(R"(\d+[KMGT]?)");
  if (!o.mem.empty() && !std::regex_match(o.mem, mem)) bad("mem", o.mem, "is not a Slurm size (e.g. 4096, 4G)");
  static const std::regex name(R"([A-Za-z0-9_.,-]+)");
  if (!o.partition.empty() && !std::regex_match(o.partition, name))
    bad("partition", o.partition, "is not a partition name (letters, digits, _ . , -)");
}

// The jobs of `indices` in slices of `per_task`.
std::vector<std::string> slices(const std::vector<std::size_t>& indices, int per_task) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < indices.size(); i += std::size_t(per_task)) {
    const auto end = std::min(indices.size(), i + std::size_t(per_task));
    out.push_back(format_job_list({indices.begin() + std::ptrdiff_t(i), indices.begin() + std::ptrdiff_t(end)}));
  }
  return out;
}

int next_round(const fs::path& slurm_dir) {
  int round = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(slurm_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("round-", 0) == 0 && name.size() > 6 && name.find_first_not_of("0123456789", 6) == std::string::npos)
      round = std::max(round, std::stoi(name.substr(6)));
  }
  return round + 1;
}

// A job name sbatch takes on an #SBATCH line: "duo-<suite>-<what>", other characters as _.
std::string job_name(const Manifest& m, const std::string& what) {
  std::string name = "duo-" + m.suite + "-" + what;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return name;
}

// The #SBATCH lines every script of the round shares.
std::string header(const SlurmOptions& o, const std::string& name, const fs::path& log) {
  std::string s = "#!/usr/bin/env bash\n";
  s += "#SBATCH --job-name=" + name + "\n";
  s += "#SBATCH --output=" + log.string() + "\n";
  s += "#SBATCH --chdir=" + o.working_dir.string() + "\n";
  s += "#SBATCH --time=" + o.time + "\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n";
  s += "#SBATCH --ntasks=1\n";
  if (!o.mem.empty()) s += "#SBATCH --mem=" + o.mem + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  return s;
}

std::string array_script(const Manifest& m, const SlurmOptions& o, const SlurmRound& r, const std::string& phase,
                         std::size_t tasks) {
  const fs::path slices_file = r.dir / (phase + ".txt");
  std::string s = header(o, job_name(m, phase), r.dir / "logs" / "%x-%A_%a.out");
  s += "#SBATCH --array=0-" + std::to_string(tasks - 1) +
       (o.max_running > 0 ? "%" + std::to_string(o.max_running) : std::string()) + "\n";
  s += "set -euo pipefail\n";  // after the last #SBATCH line: sbatch reads none past the first command
  s += "# Round " + std::to_string(r.round) + " of suite '" + m.suite + "' (manifest " + m.hash + "), " + phase +
       ": array task i runs line i + 1 of " + slices_file.filename().string() + ".\n";
  s += "slice=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + quoted(slices_file.string()) + ")\n";
  s += "[[ -n $slice ]] || { echo \"no slice for array task $SLURM_ARRAY_TASK_ID\" >&2; exit 2; }\n";
  // --resume: a requeued task skips the jobs it recorded before it was stopped.
  s += "exec " + quoted(o.executable.string()) + " suite --manifest " + quoted((o.out / "manifest.json").string()) +
       " --run-jobs \"$slice\" --resume -o " + quoted(o.out.string()) + " --cache " +
       quoted((o.out / "references").string()) + " --results " +
       quoted((o.out / "results").string()) + "/r" + std::to_string(r.round) + "-" + phase +
       "-\"$SLURM_ARRAY_TASK_ID\".jsonl\n";
  return s;
}

std::string merge_script(const Manifest& m, const SlurmOptions& o, const SlurmRound& r) {
  std::string s = header(o, job_name(m, "merge"), r.dir / "logs" / "%x-%j.out");
  s += "set -euo pipefail\n";
  s += "exec " + quoted(o.executable.string()) + " suite --merge " + quoted(o.out.string()) + " -o " +
       quoted(o.out.string()) + "\n";
  return s;
}

// sbatch each script in turn, each after the one before succeeded
// (--kill-on-invalid-dep: a failed array cancels what waits on it, so
// --status shows it and --resume can take over).
std::string submit_script(const SlurmRound& r) {
  std::string s = "#!/usr/bin/env bash\n"
                  "# Submits round " + std::to_string(r.round) + ": references, then tests, then the merge.\n"
                  "set -euo pipefail\n"
                  "cd \"$(dirname \"$0\")\"\n"
                  ": > jobs.txt  # a line per job submitted, so --status knows even a partial submission\n"
                  "after=\n"
                  "submit() {  # NAME SCRIPT: prints and records the job id\n"
                  "  local id\n"
                  "  id=$(sbatch --parsable ${after:+--dependency=afterok:$after --kill-on-invalid-dep=yes} \"$2\")\n"
                  "  id=${id%%;*}\n"
                  "  echo \"$1 $id\" >> jobs.txt\n"
                  "  echo \"submitted $1: job $id\"\n"
                  "  after=$id\n"
                  "}\n";
  if (!r.reference_slices.empty()) s += "submit references references.sbatch\n";
  if (!r.test_slices.empty()) s += "submit tests tests.sbatch\n";
  s += "submit merge merge.sbatch\n";
  return s;
}

void write_executable(const fs::path& path, const std::string& text) {
  write_text_atomically(path, text);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
}

std::vector<std::string> read_lines(const fs::path& file) {
  std::vector<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

// What `argv` prints on stdout and stderr; empty when it cannot run or fails.
std::string output_of(const std::vector<std::string>& argv, const fs::path& scratch) {
  try {
    ProcessRun run = run_process(argv, scratch);
    return run.succeeded() ? std::move(run.output) : std::string();
  } catch (const RuntimeFailure&) {
    return {};
  }
}

// Each array task's state ("JOBID_TASK" → RUNNING, PENDING, FAILED, …) from
// squeue (live tasks) and sacct (finished ones, when accounting is on).
std::map<std::string, std::string> task_states(const std::vector<std::string>& job_ids, const fs::path& scratch) {
  std::map<std::string, std::string> states;
  if (job_ids.empty()) return states;
  std::string ids;
  for (const std::string& id : job_ids) ids += (ids.empty() ? "" : ",") + id;
  auto read = [&](const std::string& text, char separator) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      const std::size_t at = line.find(separator);
      if (at == std::string::npos) continue;
      std::string state = line.substr(at + 1);
      if (const std::size_t end = state.find_first_of(" \t"); end != std::string::npos) state.resize(end);
      states.emplace(line.substr(0, at), state);  // squeue first: a live state wins
    }
  };
  if (const fs::path squeue = find_program("squeue"); !squeue.empty())
    read(output_of({squeue.string(), "-h", "-r", "-j", ids, "-o", "%i|%T"}, scratch), '|');
  if (const fs::path sacct = find_program("sacct"); !sacct.empty())
    read(output_of({sacct.string(), "-n", "-X", "-P", "-j", ids, "-o", "JobID,State"}, scratch), '|');
  return states;
}

}  // namespace

SlurmRound write_slurm_round(const Manifest& m, const SlurmOptions& o) {
  check(o);
  const fs::path slurm_dir = o.out / "slurm";
  if (holds_run_of(m, o.out)) {
    if (!o.resume && fs::exists(slurm_dir))
      throw InputError(o.out.string() + " already holds a Slurm run of this suite: add --resume to submit the "
                       "jobs it has not recorded, or choose another directory");
  } else if (o.resume) {
    throw InputError(o.out.string() + ": no run to resume (no manifest.json)");
  }
  fs::create_directories(o.out / "results");
  write_manifest(m, o.out / "manifest.json");

  SlurmRound r;
  r.round = next_round(slurm_dir);
  r.dir = slurm_dir / ("round-" + std::to_string(r.round));
  r.jobs = m.jobs.size();
  const UnrecordedJobs todo = unrecorded_jobs(m, o.out);
  r.recorded = todo.recorded;
  r.reference_slices = slices(todo.references, o.jobs_per_task);
  r.test_slices = slices(todo.tests, o.jobs_per_task);

  fs::create_directories(r.dir / "logs");
  const std::vector<std::string>* phase_slices[] = {&r.reference_slices, &r.test_slices};
  for (int p = 0; p < 2; ++p) {
    const std::vector<std::string>& s = *phase_slices[p];
    if (s.empty()) continue;
    std::string lines;
    for (const std::string& slice : s) lines += slice + "\n";
    write_text_atomically(r.dir / (std::string(kPhases[p]) + ".txt"), lines);
    write_executable(r.dir / (std::string(kPhases[p]) + ".sbatch"), array_script(m, o, r, kPhases[p], s.size()));
  }
  write_executable(r.dir / "merge.sbatch", merge_script(m, o, r));
  write_executable(r.submit_script(), submit_script(r));
  return r;
}

std::string submit_slurm_round(const SlurmRound& r) {
  if (find_program("sbatch").empty()) throw RuntimeFailure("--submit: sbatch is not on PATH (run " + r.submit_script().string() + " where it is)");
  ProcessRun run = run_process({"/bin/bash", r.submit_script().string()}, r.dir / "submit.log");
  if (!run.succeeded()) throw RuntimeFailure(r.submit_script().string() + " failed: " + run.output);
  return std::move(run.output);
}

std::string slurm_status(const fs::path& out) {
  const Manifest m = read_manifest(out / "manifest.json");
  const int round = next_round(out / "slurm") - 1;
  if (round < 1) throw InputError(out.string() + ": no Slurm run here (no slurm/round-*)");
  const fs::path dir = out / "slurm" / ("round-" + std::to_string(round));
  const std::set<std::size_t> have = recorded_jobs(out, m.hash);

  std::map<std::string, std::string> job_of;  // phase → Slurm job id
  for (const std::string& line : read_lines(dir / "jobs.txt")) {
    const std::size_t space = line.find(' ');
    if (space != std::string::npos) job_of[line.substr(0, space)] = line.substr(space + 1);
  }
  std::vector<std::string> ids;
  ids.reserve(job_of.size());
  for (const auto& [phase, id] : job_of) ids.push_back(id);
  const std::map<std::string, std::string> states = task_states(ids, dir / "status.scratch");
  std::error_code ec;
  fs::remove(dir / "status.scratch", ec);

  std::ostringstream s;
  s << "suite '" << m.suite << "' (manifest " << m.hash << "), round " << round << ": " << have.size() << " of "
    << m.jobs.size() << " jobs recorded" << (job_of.empty() ? " (this round is not submitted)" : "") << "\n";
  std::size_t live = 0, lost = 0;  // unrecorded tasks Slurm still runs or queues, and the others
  for (const char* phase : kPhases) {
    const std::vector<std::string> slices = read_lines(dir / (std::string(phase) + ".txt"));
    if (slices.empty()) continue;
    std::map<std::string, int> count;
    std::string failed;
    for (std::size_t t = 0; t < slices.size(); ++t) {
      bool done = true;
      for (std::size_t j : parse_job_list(slices[t], m.jobs.size())) done = done && have.count(j);
      std::string state = "DONE";
      if (!done) {
        const auto found = job_of.count(phase) ? states.find(job_of.at(phase) + "_" + std::to_string(t)) : states.end();
        state = found != states.end() ? found->second : "NOT RECORDED";
        if (state == "RUNNING" || state == "PENDING" || state == "COMPLETING" || state == "CONFIGURING" ||
            state == "REQUEUED") {
          ++live;
        } else if (!job_of.empty()) {
          ++lost;
          failed += "    task " + std::to_string(t) + " (jobs " + slices[t] + "): " + state + "\n";
        }
      }
      ++count[state];
    }
    s << "  " << phase << ": " << slices.size() << " task(s)";
    for (const auto& [state, n] : count) s << ", " << n << " " << state;
    s << "\n" << failed;
  }
  if (job_of.count("merge")) {
    const auto found = states.find(job_of.at("merge"));
    s << "  merge: job " << job_of.at("merge") << " "
      << (found != states.end() ? found->second : fs::exists(out / "report.html") ? "finished" : "not known to Slurm")
      << "\n";
  }
  if (have.size() == m.jobs.size() && fs::exists(out / "report.html"))
    s << "complete: " << (out / "report.html").string() << "\n";
  else if (job_of.empty())
    s << "submit it with: " << (dir / "submit.sh").string() << "\n";
  else if (live)
    s << live << " task(s) still queued or running\n";
  else if (lost)
    s << "to submit only the jobs without a record: duorender suite " << m.source.string() << (m.quick ? " --quick" : "")
      << " --slurm " << out.string() << " --resume --submit\n";
  return s.str();
}

}  // namespace duo::suite
