// duorender suite --slurm through a real single-node Slurm (scripts/slurm-local:
// munged, slurmctld and slurmd on 127.0.0.1, non-default ports, every file in
// the test's directory, stopped by their pids). Skipped, saying why, where the
// Slurm packages are missing, or where the test runs neither as root nor with
// passwordless sudo (slurmd starts each job as its owner, so it runs as root). The tiny suite goes through as job arrays, one test
// task is cancelled before it starts, --status reports it, --resume submits only
// its jobs, and the merged results equal a local run of the suite.
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <thread>

#include <gtest/gtest.h>

#include "common/util/subprocess.h"
#include "common/util/text_file.h"
#include "tests/app/run_cli.h"
#include "tests/app/suite_results.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kTiny = std::string(DUO_SUITES_DIR) + "/tiny.json";
const std::string kSlurmLocal = std::string(DUO_SCRIPTS_DIR) + "/slurm-local";

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

class SlurmSuite : public test::TempDirTest {
 protected:
  fs::path cluster;
  bool started = false;

  void SetUp() override {
    TempDirTest::SetUp();
    cluster = dir / "cluster";
    const ProcessRun start = run_process({"/bin/bash", kSlurmLocal, "start", cluster.string()}, dir / "slurm-local.log");
    const int status = start.status;
    if (WIFEXITED(status) && (WEXITSTATUS(status) == 3 || WEXITSTATUS(status) == 4))
      GTEST_SKIP() << "no single-node Slurm here (scripts/install-deps installs slurm-wlm and munge; the daemons "
                      "need root or passwordless sudo): "
                   << start.output;
    ASSERT_TRUE(start.succeeded()) << start.output;
    started = true;
    ::setenv("SLURM_CONF", (cluster / "slurm.conf").c_str(), 1);  // for sbatch, squeue and scancel below
  }

  void TearDown() override {
    if (started) wait_for_process(start_process({"/bin/bash", kSlurmLocal, "stop", cluster.string()}));
    ::unsetenv("SLURM_CONF");
    TempDirTest::TearDown();
  }

  // What `squeue` lists; bounded by its own timeout.
  std::string queue() {
    return run_process({"/usr/bin/timeout", "30", "squeue", "-h", "-o", "%i %T"}, dir / "squeue.txt").output;
  }
  // Until the queue is empty, at most `seconds`; false on timeout. The rounds
  // below took 11 s and 6 s here: 300 s is for a loaded 2-core CI machine.
  bool wait_for_empty_queue(double seconds) {
    const Clock::time_point start = Clock::now();
    while (seconds_since(start) < seconds) {
      if (queue().empty()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return false;
  }
};

TEST_F(SlurmSuite, TinySuiteThroughJobArraysMatchesALocalRun) {
  Clock::time_point start = Clock::now();
  ASSERT_EQ(test::run("suite " + kTiny + " -o " + (dir / "local").string()).status, 0);
  const double local_s = seconds_since(start);
  const auto expected = test::results_set(dir / "local");
  ASSERT_EQ(expected.size(), 12u);

  // Round 1: 1 reference task (jobs 0..1), 4 test tasks of 3 jobs; test task 1 (jobs 5..7) is
  // cancelled while its array waits on the references.
  const fs::path run = dir / "slurm";
  const std::string options = " --slurm " + run.string() + " --partition duo --jobs-per-task 3 --cpus-per-task 1";
  start = Clock::now();
  const test::Outcome submitted = test::run("suite " + kTiny + options + " --submit");
  ASSERT_EQ(submitted.status, 0) << submitted.output;
  std::smatch tests_job;
  ASSERT_TRUE(std::regex_search(submitted.output, tests_job, std::regex("submitted tests: job (\\d+)"))) << submitted.output;
  // The test array waits on the references (seconds of rendering), so its tasks are still pending.
  test::Outcome status = test::run("suite --status " + run.string());
  EXPECT_NE(status.output.find("tests: 4 task(s), 4 PENDING"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("still queued or running"), std::string::npos) << status.output;
  ASSERT_EQ(wait_for_process(start_process({"/usr/bin/timeout", "30", "scancel", tests_job[1].str() + "_1"})), 0);
  ASSERT_TRUE(wait_for_empty_queue(300)) << "round 1 still queued after 300 s:\n" << queue();
  const double round1_s = seconds_since(start);

  EXPECT_EQ(test::results_set(run).size(), 0u) << "the merge waits on every test task, so it must not have run";
  EXPECT_FALSE(fs::exists(run / "report.html"));
  status = test::run("suite --status " + run.string());
  ASSERT_EQ(status.status, 0) << status.output;
  EXPECT_NE(status.output.find("9 of 12 jobs recorded"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("task 1 (jobs 5..7)"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("--resume --submit"), std::string::npos) << status.output;

  // Round 2: only the cancelled slice, then the merge.
  start = Clock::now();
  const test::Outcome resumed = test::run("suite " + kTiny + options + " --resume --submit");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("9 recorded before; round 2: 0 reference task(s), 1 test task(s)"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(read_text(run / "slurm" / "round-2" / "tests.txt"), "5..7\n");
  ASSERT_TRUE(wait_for_empty_queue(300)) << "round 2 still queued after 300 s:\n" << queue();
  const double round2_s = seconds_since(start);

  EXPECT_EQ(test::results_set(run), expected);
  EXPECT_TRUE(fs::exists(run / "report.html"));
  status = test::run("suite --status " + run.string());
  EXPECT_NE(status.output.find("12 of 12 jobs recorded"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("complete:"), std::string::npos) << status.output;
  std::printf("tiny suite: local %.1f s; Slurm round 1 (one task cancelled) %.1f s, round 2 %.1f s\n", local_s,
              round1_s, round2_s);
}

}  // namespace
}  // namespace duo
