// duorender suite from the command line: the tiny CI suite run, killed and
// resumed, planned and run in slices, and merged.
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <map>
#include <set>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/util/subprocess.h"
#include "common/util/text_file.h"
#include "tests/app/run_cli.h"
#include "tests/app/suite_results.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kTiny = std::string(DUO_SUITES_DIR) + "/tiny.json";

using test::records;
using test::results_set;

class SuiteCli : public test::TempDirTest {};

TEST_F(SuiteCli, KilledRunResumesToTheSameResults) {
  const test::Outcome whole = test::run("suite " + kTiny + " -o " + (dir / "whole").string());
  ASSERT_EQ(whole.status, 0) << whole.output;
  const auto expected = results_set(dir / "whole");
  ASSERT_EQ(expected.size(), 12u);

  // Start a run and kill it once it has recorded 3 jobs: SIGTERM (what a
  // scheduler sends) and SIGKILL (nothing can be cleaned up).
  for (const int signal : {SIGTERM, SIGKILL}) {
    const fs::path run = dir / ("killed-" + std::to_string(signal));
    const pid_t pid = start_process({DUORENDER, "suite", kTiny, "-o", run.string()});
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (records(run / "results.jsonl").size() < 3 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ::kill(pid, signal);
    const int status = wait_for_process(pid);
    const std::size_t recorded = records(run / "results.jsonl").size();
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed (" << recorded << " records)";
    if (signal == SIGTERM) {  // SIGKILL may leave a hidden temporary (never a partial output); SIGTERM may not
      for (const auto& e : fs::recursive_directory_iterator(run))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "SIGTERM left " << e.path();
    }
    EXPECT_LT(recorded, expected.size());
    EXPECT_FALSE(fs::exists(run / "report.html")) << "the report is written only when the run completes";

    const test::Outcome resumed = test::run("suite " + kTiny + " -o " + run.string() + " --resume");
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    EXPECT_NE(resumed.output.find(std::to_string(recorded) + " kept from before"), std::string::npos) << resumed.output;
    EXPECT_EQ(results_set(run), expected);
    EXPECT_TRUE(fs::exists(run / "report.html"));
    for (const auto& e : fs::recursive_directory_iterator(run))  // a resume removes the temporaries SIGKILL left
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left after --resume: " << e.path();
  }
}

// The processes whose command line contains `text` (/proc/<pid>/cmdline).
std::vector<pid_t> processes_naming(const std::string& text) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string line = read_text(e.path() / "cmdline");
    std::replace(line.begin(), line.end(), '\0', ' ');
    if (line.find(text) != std::string::npos) out.push_back(pid_t(std::stoi(name)));
  }
  return out;
}

// Starts a run with two worker processes that are still rendering seconds
// later: the suite's two references are path traced at 16384 spp (each ~15 s
// here). Returns the suite's pid once it and both workers are up.
pid_t start_slow_run_with_workers(const fs::path& dir, const fs::path& run) {
  const std::string scenes = std::string(DUO_SCENES_DIR) + "/";
  const Json slow = {
      {"format", "duorender-suite"}, {"version", 1}, {"name", "slow"}, {"repeats", 1},
      {"scenes", {{"a", {{"file", scenes + "acne-grazing.json"}, {"width", 64}, {"height", 48}}},
                  {"b", {{"file", scenes + "ao-crevices.json"}, {"width", 64}, {"height", 48}}}}},
      {"studies", Json::array({{{"name", "beauty"}, {"effect", "beauty"}, {"scenes", {"a", "b"}}, {"error", "rmse"},
                                {"reference", {{"backend", "pathtrace"}, {"set", {{"spp", 16384}}}}},
                                {"families", Json::array({{{"name", "hard"}}})}}})}};
  const fs::path suite = dir / "slow.json";
  std::ofstream(suite) << slow.dump(2);
  const pid_t pid = start_process({DUORENDER, "suite", suite.string(), "-o", run.string(), "--workers", "2"});
  // Waits for the workers' own command lines: a worker still between fork and
  // exec shows the suite's, and one inside exec may briefly show none.
  const std::string worker = "-o " + run.string() + " --cache";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (processes_naming(worker).size() < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return pid;
}

// Whether every process naming `run` is gone within `seconds`.
bool all_gone_within(const fs::path& run, int seconds) {
  const auto bound = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (!processes_naming("-o " + run.string()).empty() && std::chrono::steady_clock::now() < bound)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return processes_naming("-o " + run.string()).empty();
}

// A SIGTERM to a run with worker processes ends the workers too (each
// removing its own temporaries), not only the process it was sent to; left to
// themselves they would outlive the 5 s allowed.
TEST_F(SuiteCli, SignalledRunEndsItsWorkers) {
  const fs::path run = dir / "workers";
  const pid_t pid = start_slow_run_with_workers(dir, run);
  ASSERT_EQ(processes_naming("-o " + run.string()).size(), 3u) << "the suite and its two workers";
  ::kill(pid, SIGTERM);
  const int status = wait_for_process(pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  EXPECT_TRUE(all_gone_within(run, 5)) << "a worker outlived its suite";
  EXPECT_TRUE(records(run / "results.jsonl").empty()) << "the references could not have finished";
  for (const auto& e : fs::recursive_directory_iterator(run))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "SIGTERM left " << e.path();
}

// SIGKILL cannot be passed on, but the workers are tied to their suite
// (PR_SET_PDEATHSIG): they get SIGTERM when it dies. Whatever outlives the
// 5 s allowed is killed here, so the test leaves no process behind.
TEST_F(SuiteCli, SigkilledRunTakesItsWorkersWithIt) {
  const fs::path run = dir / "workers";
  const pid_t pid = start_slow_run_with_workers(dir, run);
  ASSERT_EQ(processes_naming("-o " + run.string()).size(), 3u) << "the suite and its two workers";
  ::kill(pid, SIGKILL);
  wait_for_process(pid);
  EXPECT_TRUE(all_gone_within(run, 5)) << "a worker outlived its SIGKILLed suite";
  for (const pid_t left : processes_naming("-o " + run.string())) ::kill(left, SIGKILL);
}

// Two worker processes give the same results as one (jobs share nothing but
// the appended results file, and rendering is deterministic).
TEST_F(SuiteCli, WorkersGiveTheSameResultsAsOneProcess) {
  ASSERT_EQ(test::run("suite " + kTiny + " -o " + (dir / "one").string()).status, 0);
  const test::Outcome two = test::run("suite " + kTiny + " -o " + (dir / "two").string() + " --workers 2");
  ASSERT_EQ(two.status, 0) << two.output;
  EXPECT_EQ(results_set(dir / "two"), results_set(dir / "one"));
}

// --plan, then the references and the test jobs in separate invocations (as
// separate cluster tasks would, each with its own results file), then --merge:
// the same results as one run.
TEST_F(SuiteCli, PlannedSlicesMergeToTheSameResultsAsOneRun) {
  ASSERT_EQ(test::run("suite " + kTiny + " -o " + (dir / "whole").string()).status, 0);
  const fs::path manifest = dir / "manifest.json";
  const test::Outcome planned = test::run("suite " + kTiny + " --plan " + manifest.string());
  ASSERT_EQ(planned.status, 0) << planned.output;
  EXPECT_NE(planned.output.find("12 jobs (2 references, 10 tests)"), std::string::npos) << planned.output;
  const fs::path a = dir / "a", b = dir / "b";
  const std::string common = " --manifest " + manifest.string() + " --cache " + (dir / "cache").string();
  ASSERT_EQ(test::run("suite --run-jobs 0..1 -o " + a.string() + common).status, 0);
  ASSERT_EQ(test::run("suite --run-jobs 2..6 -o " + a.string() + common + " --results " + (a / "results" / "t1.jsonl").string()).status, 0);
  ASSERT_EQ(test::run("suite --run-jobs 7..11 -o " + b.string() + common).status, 0);
  fs::copy_file(manifest, a / "manifest.json");
  fs::copy_file(manifest, b / "manifest.json");
  const test::Outcome merged = test::run("suite --merge " + a.string() + " " + b.string() + " -o " + (dir / "merged").string());
  ASSERT_EQ(merged.status, 0) << merged.output;
  EXPECT_EQ(results_set(dir / "merged"), results_set(dir / "whole"));
  EXPECT_TRUE(fs::exists(dir / "merged" / "report.html"));
  EXPECT_TRUE(fs::exists(dir / "merged" / "results.csv"));

  // A test job whose reference is not cached is refused, naming the reference job.
  const test::Outcome orphan = test::run("suite --run-jobs 2 --manifest " + manifest.string() + " -o " + (dir / "c").string());
  EXPECT_EQ(orphan.status, 2) << orphan.output;
  EXPECT_NE(orphan.output.find("run the reference jobs first"), std::string::npos) << orphan.output;
}

TEST_F(SuiteCli, BadSuiteFilesAreInputErrorsNamingThePlace) {
  const fs::path bad = dir / "bad.json";
  std::ofstream(bad) << R"({"format": "duorender-suite", "version": 1, "name": "x", "scenes": {},
                           "studies": []})";
  const test::Outcome o = test::run("suite " + bad.string() + " --plan " + (dir / "m.json").string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find(bad.string()), std::string::npos) << o.output;
  const fs::path typo = dir / "typo.json";
  std::string text = read_text(kTiny);
  text.replace(text.find("\"families\""), 10, "\"familys\"");
  std::ofstream(typo) << text;
  const test::Outcome t = test::run("suite " + typo.string() + " --plan " + (dir / "m.json").string());
  EXPECT_EQ(t.status, 2) << t.output;
  EXPECT_NE(t.output.find("/studies/0"), std::string::npos) << t.output;
}

// The default suite --quick end to end (about 30 s on 2 cores): every study's
// error means the same for every configuration it plots (issue 19), so no
// ray-traced configuration scores exactly 0 by reproducing its reference (its
// curves render with their own seed, and shadow studies take none), every
// test record has a finite error, and the advice names only measured
// configurations. A rasterizer's 0 is a perfect score (thin-wall's 2048² hard
// map at 240 × 160, measured when written) and may be advised.
TEST_F(SuiteCli, QuickDefaultSuiteAdvisesOnlyHonestErrors) {
  const test::Outcome run = test::run("suite --quick -o " + (dir / "quick").string());
  ASSERT_EQ(run.status, 0) << run.output;
  const std::vector<Json> all = records(dir / "quick" / "results.jsonl");
  std::set<std::string> references;
  for (const Json& r : all)
    if (r.contains("reference") && !r["reference"].get<std::string>().empty()) references.insert(r["reference"]);
  std::size_t tests = 0;
  for (const Json& r : all) {
    if (references.count(r["id"].get<std::string>())) continue;  // a reference record
    ++tests;
    ASSERT_TRUE(r["error"].is_number()) << r["label"];
    EXPECT_TRUE(std::isfinite(r["error"].get<double>())) << r["label"];
    if (r["backend"] != "raster") {
      EXPECT_GT(r["error"].get<double>(), 0.0) << r["study"] << " " << r["label"] << ": a copy of its reference";
    }
  }
  EXPECT_GT(tests, 60u);
  const std::string report = read_text(dir / "quick" / "report.html");
  EXPECT_EQ(report.find("identical to the reference"), std::string::npos) << "nothing copies its reference";
}

}  // namespace
}  // namespace duo
