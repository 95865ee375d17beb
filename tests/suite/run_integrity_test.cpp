// What a run directory's files may make the suite do (issue 21), on copies of
// one run of suites/tiny.json: a damaged image is run again, not kept; a path
// or id from a record or the manifest cannot reach outside the run; a FIFO in
// place of an image hangs nothing; the CSV defuses formulas; a killed run's
// temporaries are cleaned up, and nothing else is.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <functional>
#include <thread>

#include <gtest/gtest.h>

#include "common/util/error.h"
#include "common/util/text_file.h"
#include "suite/manifest.h"
#include "suite/results_store.h"
#include "suite/suite_file.h"
#include "suite/suite_report.h"
#include "suite/suite_run.h"
#include "tests/support/temp_dir.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Rewrites each record line of `file` through `edit`.
void edit_records(const fs::path& file, const std::function<void(Json&)>& edit) {
  std::ifstream in(file);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    Json j = Json::parse(line);
    edit(j);
    out += j.dump() + "\n";
  }
  std::ofstream(file, std::ios::trunc) << out;
}

// A pid no process has: a child's, once reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

class RunIntegrity : public test::TempDirTest {
 protected:
  static inline Manifest manifest;
  static inline fs::path whole;  // one complete run, copied for each test

  static void SetUpTestSuite() {
    manifest = plan(load_suite(fs::path(DUO_SUITES_DIR) / "tiny.json"), false);
    whole = fs::temp_directory_path() / ("duo_test_" + std::to_string(::getpid()) + "_integrity_whole");
    fs::remove_all(whole);
    run_suite(manifest, options(whole, false));
  }
  static void TearDownTestSuite() { fs::remove_all(whole); }
  static RunOptions options(const fs::path& out, bool resume) {
    return {.out = out, .cache = {}, .workers = 1, .resume = resume, .executable = {}};
  }

  void SetUp() override {
    TempDirTest::SetUp();
    fs::copy(whole, run, fs::copy_options::recursive);
  }
  // The image of job `job`, as its record names it.
  fs::path image_of(std::size_t job) const {
    return run / load_records(run, manifest.hash).records.at(job).image;
  }

  fs::path run = dir / "run";
};

// A 0-byte image (what a full disk once left) and an image changed in place
// are not a job done: --resume runs those jobs again and rewrites the images.
TEST_F(RunIntegrity, ResumeRunsAgainTheJobsWhoseImagesAreNotAsRecorded) {
  const fs::path truncated = image_of(2), reference = run / "references" / (manifest.jobs[0].id + ".exr");
  const std::uintmax_t size = fs::file_size(truncated);
  std::ofstream(truncated, std::ios::trunc).close();
  std::fstream flip(reference, std::ios::in | std::ios::out | std::ios::binary);  // one byte changed, same size
  flip.seekp(100);
  flip.put('\x5a');
  flip.close();
  const RunSummary s = run_suite(manifest, options(run, true));
  EXPECT_EQ(s.ran, 2u) << "job 2 (truncated image) and job 0 (changed EXR) run again";
  EXPECT_EQ(fs::file_size(truncated), size);
  EXPECT_EQ(load_records(run, manifest.hash).records.size(), manifest.jobs.size());
  EXPECT_EQ(run_suite(manifest, options(run, true)).ran, 0u) << "and then they are whole";
}

// Records from before digests (no "files") still read back; their images are
// checked to exist as regular files, and a job whose image is gone runs again.
TEST_F(RunIntegrity, RecordsWithoutDigestsAreCheckedForTheirImageOnly) {
  edit_records(run / "results.jsonl", [](Json& j) { j.erase("files"); });
  EXPECT_EQ(load_records(run, manifest.hash).records.size(), manifest.jobs.size());
  fs::remove(image_of(3));
  const LoadedRecords loaded = load_records(run, manifest.hash);
  EXPECT_EQ(loaded.records.size(), manifest.jobs.size() - 1);
  ASSERT_EQ(loaded.damage.size(), 1u);
  EXPECT_NE(loaded.damage.begin()->second.find("results.jsonl:4"), std::string::npos) << loaded.damage.begin()->second;
  EXPECT_EQ(run_suite(manifest, options(run, true)).ran, 1u);
}

// The merge leaves out a damaged job (its report shows no stale image) and says so.
TEST_F(RunIntegrity, MergeLeavesOutJobsWhoseImagesAreDamaged) {
  std::ofstream(image_of(4), std::ios::trunc) << "x";
  EXPECT_EQ(merge_runs({run}, dir / "merged"), manifest.jobs.size() - 1);
}

// A record's image naming a file outside its run (by "..", an absolute path or
// a link) is refused, naming the results file, line and field; nothing is copied.
TEST_F(RunIntegrity, MergeRefusesRecordsNamingFilesOutsideTheirRun) {
  std::ofstream(dir / "outside.png") << "secret";
  fs::create_directory_symlink(dir, run / "images" / "link");
  for (const std::string& image : {std::string("../outside.png"), (dir / "outside.png").string(),
                                  std::string("images/link/outside.png")}) {
    fs::remove_all(dir / "merged");
    fs::copy_file(whole / "results.jsonl", run / "results.jsonl", fs::copy_options::overwrite_existing);
    edit_records(run / "results.jsonl", [&](Json& j) {
      if (j["job"] != 5) return;
      j["image"] = image;
      j["files"] = Json::object();
    });
    try {
      merge_runs({run}, dir / "merged" / "sub");
      ADD_FAILURE() << image << ": merged";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("results.jsonl:6: image"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "merged" / "outside.png")) << image;
  }
}

// A manifest job id that is a path ("../../x" would write ../../x.exr) is refused.
TEST_F(RunIntegrity, ManifestJobIdsThatAreNoSafeNamesAreRefused) {
  for (const char* id : {"../../x", "a/b", ".hidden", ""}) {
    Json j = to_json(manifest);
    j["jobs"][1]["id"] = id;
    try {
      manifest_from_json(j, "m.json");
      ADD_FAILURE() << "id '" << id << "' accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("m.json: /jobs/1/id"), std::string::npos) << e.what();
    }
  }
}

// A FIFO in place of a reference image: --resume runs the job again and the
// report is written; nothing opens the FIFO. (Should something block on it, a
// watchdog opens it for writing after 20 s, so the test fails instead of hanging.)
TEST_F(RunIntegrity, AFifoInPlaceOfAnImageHangsNothing) {
  const fs::path png = image_of(0);
  fs::remove(png);
  ASSERT_EQ(::mkfifo(png.c_str(), 0644), 0);
  std::atomic<bool> done{false}, unblocked{false};
  std::thread watchdog([&] {
    for (int i = 0; i < 2000 && !done; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    for (; !done; std::this_thread::sleep_for(std::chrono::milliseconds(10))) {
      const int fd = ::open(png.c_str(), O_WRONLY | O_NONBLOCK);  // a reader blocked on it gets EOF
      if (fd < 0) continue;
      unblocked = true;
      ::close(fd);
    }
  });
  SuiteReportInput report;
  report.records = load_records(whole, manifest.hash).records;
  report.run_dir = run;
  EXPECT_NE(suite_report_html(report).find("image not shown"), std::string::npos);
  const RunSummary s = run_suite(manifest, options(run, true));
  done = true;
  watchdog.join();
  EXPECT_FALSE(unblocked) << "something blocked on the FIFO";
  EXPECT_EQ(s.ran, 1u);
  EXPECT_TRUE(fs::is_regular_file(png));
}

// results.csv: fields a spreadsheet would run as formulas get a leading ' and
// quotes (OWASP); commas, quotes and newlines are quoted per RFC 4180.
TEST_F(RunIntegrity, CsvFieldsAreDefusedAndQuoted) {
  std::vector<SuiteRecord> records = load_records(run, manifest.hash).records;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"=HYPERLINK(\"http://x\")", "\"'=HYPERLINK(\"\"http://x\"\")\""}, {"+1", "\"'+1\""}, {"-2+3", "\"'-2+3\""},
      {"@SUM(A1)", "\"'@SUM(A1)\""}, {"\tx", "\"'\tx\""}, {"\rx", "\"'\rx\""}, {"a,b", "\"a,b\""},
      {"say \"hi\"", "\"say \"\"hi\"\"\""}, {"two\nlines", "\"two\nlines\""}, {"plain · x=1", "plain · x=1"}};
  for (std::size_t i = 0; i < cases.size(); ++i) records[i].label = cases[i].first;
  fs::create_directories(dir / "csv");
  write_results(dir / "csv", records);
  const std::string csv = read_text(dir / "csv" / "results.csv");
  for (const auto& [label, field] : cases) EXPECT_NE(csv.find("," + field + ","), std::string::npos) << field;
}

// A run starts by removing the temporaries of killed runs (.<name>.tmp<pid>
// whose process is gone), anywhere in its directory; a live process's, and
// anything not of exactly that pattern, stay.
TEST_F(RunIntegrity, ARunRemovesOnlyTheTemporariesOfDeadProcesses) {
  const std::string dead = std::to_string(dead_pid()), live = std::to_string(::getpid());
  const std::vector<fs::path> stale = {run / (".gone.png.tmp" + dead), run / "images" / (".x.png.tmp" + dead)};
  const std::vector<fs::path> kept = {run / (".live.png.tmp" + live), run / ("gone.png.tmp" + dead),
                                      run / ".gone.png.tmp", run / (".gone.png.tmp" + dead + "x"),
                                      run / (".tmp" + dead), run / "notes.txt"};
  for (const fs::path& p : stale) std::ofstream(p) << "partial";
  for (const fs::path& p : kept) std::ofstream(p) << "keep";
  fs::create_directory(run / (".dir.tmp" + dead));
  run_suite(manifest, options(run, true));
  for (const fs::path& p : stale) EXPECT_FALSE(fs::exists(p)) << p;
  for (const fs::path& p : kept) EXPECT_TRUE(fs::exists(p)) << p;
  EXPECT_TRUE(fs::is_directory(run / (".dir.tmp" + dead))) << "only regular files are removed";
}

}  // namespace
}  // namespace duo::suite
