// The Slurm run directory (suite/slurm.h) without a cluster: its slices, its
// scripts' #SBATCH lines, the resumed round and the refusals. The real
// submission is tests/app/slurm_test.cpp.
#include <gtest/gtest.h>

#include "common/util/error.h"
#include "common/util/text_file.h"
#include "suite/manifest.h"
#include "suite/record.h"
#include "suite/results_store.h"
#include "suite/slurm.h"
#include "suite/suite_file.h"
#include "tests/support/temp_dir.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;

class SlurmRoundTest : public test::TempDirTest {
 protected:
  Manifest manifest = plan(load_suite(fs::path(DUO_SUITES_DIR) / "tiny.json"), false);
  SlurmOptions options() const {
    SlurmOptions o;
    o.out = dir / "run";
    o.jobs_per_task = 3;
    o.max_running = 2;
    o.mem = "2G";
    o.executable = "/opt/duo render/duorender";  // a space: the scripts quote it
    o.working_dir = dir;
    return o;
  }
};

TEST_F(SlurmRoundTest, SlicesReferencesAndTestsIntoArraysWithDirectivesBeforeTheFirstCommand) {
  const SlurmRound r = write_slurm_round(manifest, options());
  EXPECT_EQ(r.round, 1);
  EXPECT_EQ(r.reference_slices, (std::vector<std::string>{"0..1"}));
  EXPECT_EQ(r.test_slices, (std::vector<std::string>{"2..4", "5..7", "8..10", "11"}));
  EXPECT_EQ(read_text(r.dir / "tests.txt"), "2..4\n5..7\n8..10\n11\n");
  EXPECT_EQ(read_manifest(dir / "run" / "manifest.json").hash, manifest.hash);

  const std::string tests = read_text(r.dir / "tests.sbatch");
  EXPECT_NE(tests.find("#SBATCH --array=0-3%2\n"), std::string::npos) << tests;
  EXPECT_NE(tests.find("#SBATCH --mem=2G\n"), std::string::npos);
  EXPECT_NE(tests.find("'/opt/duo render/duorender' suite --manifest"), std::string::npos) << tests;
  // sbatch reads #SBATCH lines only up to the first command.
  EXPECT_LT(tests.rfind("#SBATCH"), tests.find("set -euo pipefail"));
  EXPECT_LT(read_text(r.dir / "merge.sbatch").rfind("#SBATCH"), read_text(r.dir / "merge.sbatch").find("set -euo"));
  const std::string submit = read_text(r.submit_script());
  EXPECT_LT(submit.find("submit references"), submit.find("submit tests"));
  EXPECT_LT(submit.find("submit tests"), submit.find("submit merge"));
}

TEST_F(SlurmRoundTest, ResumedRoundSlicesOnlyTheUnrecordedJobs) {
  write_slurm_round(manifest, options());
  for (std::size_t job : {0, 1, 2, 3, 4, 8}) {
    SuiteRecord r;
    r.manifest = manifest.hash;
    r.job = job;
    r.id = manifest.jobs[job].id;
    append_record(dir / "run" / "results" / "r1-task.jsonl", r);
  }
  SlurmOptions o = options();
  o.resume = true;
  const SlurmRound r = write_slurm_round(manifest, o);
  EXPECT_EQ(r.round, 2);
  EXPECT_EQ(r.recorded, 6u);
  EXPECT_TRUE(r.reference_slices.empty());
  EXPECT_EQ(r.test_slices, (std::vector<std::string>{"5..7", "9..11"}));
  EXPECT_FALSE(fs::exists(r.dir / "references.sbatch")) << "no reference left to render";
  EXPECT_EQ(read_text(r.submit_script()).find("submit references"), std::string::npos);
}

TEST_F(SlurmRoundTest, RefusesBadOptionsAndAnotherRunsDirectory) {
  auto refused = [&](SlurmOptions o, const std::string& says) {
    try {
      write_slurm_round(manifest, o);
      ADD_FAILURE() << "accepted; expected: " << says;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  SlurmOptions o = options();
  o.time = "1h";
  refused(o, "--time 1h");
  o = options();
  o.mem = "lots";
  refused(o, "--mem lots");
  o = options();
  o.partition = "a;rm -rf";
  refused(o, "--partition");
  o = options();
  o.jobs_per_task = 0;
  refused(o, "--jobs-per-task 0");
  o = options();
  o.resume = true;
  refused(o, "no run to resume");
  write_slurm_round(manifest, options());
  refused(options(), "add --resume");
  Manifest other = manifest;
  other.hash = "another";
  refused(options(), "add --resume");
  try {
    write_slurm_round(other, options());
    ADD_FAILURE() << "a run directory of another manifest was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another manifest"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace duo::suite
