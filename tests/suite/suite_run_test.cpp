// The suite's plan, run and results (suite/manifest.h, suite/suite_run.h) on
// the bundled CI suite, suites/tiny.json: 2 scenes, 8 rasterizer
// configurations, a ray-traced AO curve of 2 points, 2 references.
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "common/util/error.h"
#include "suite/job_runner.h"
#include "suite/manifest.h"
#include "suite/results_store.h"
#include "suite/suite_file.h"
#include "suite/suite_run.h"
#include "tests/support/chromium.h"
#include "tests/support/temp_dir.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;

const fs::path kTiny = fs::path(DUO_SUITES_DIR) / "tiny.json";

std::size_t lines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

TEST(SuitePlan, TinySuiteExpandsToReferencesFirstThenEveryConfiguration) {
  const Manifest m = plan(load_suite(kTiny), false);
  ASSERT_EQ(m.jobs.size(), 12u);  // 2 references, 6 + 2 raster configurations, 2 curve points
  EXPECT_TRUE(m.jobs[0].reference);
  EXPECT_TRUE(m.jobs[1].reference);
  std::set<std::string> ids;
  int raster = 0, curve = 0;
  for (const Job& j : m.jobs) {
    EXPECT_TRUE(ids.insert(j.id).second) << "job " << j.index << " repeats an id";
    EXPECT_EQ(j.index, std::size_t(&j - m.jobs.data()));
    if (j.reference) continue;
    raster += j.backend == "raster";
    curve += j.curve;
    if (j.curve) {
      EXPECT_EQ(j.settings["seed"], 1) << j.label << ": independent of the reference's samples";
    }
    ASSERT_NE(m.reference(j.reference_id), nullptr) << j.label;
    EXPECT_EQ(m.reference(j.reference_id)->scene, j.scene);
  }
  EXPECT_EQ(raster, 8);
  EXPECT_EQ(curve, 2);
  EXPECT_EQ(m.jobs[2].label, "hard · shadow.bias=none");
  EXPECT_EQ(m.jobs[2].width, 48);
  EXPECT_EQ(m.jobs[2].settings["shadow.resolution"], 512);
}

TEST(SuitePlan, HashesAreStableAndFollowTheContent) {
  const Suite suite = load_suite(kTiny);
  const Manifest a = plan(suite, false), b = plan(suite, false);
  EXPECT_EQ(a.hash, b.hash);
  Suite edited = suite;
  edited.scenes[0].set["lights.sun.elevation_deg"] = 7;  // the scene's content changes
  const Manifest c = plan(edited, false);
  EXPECT_NE(c.hash, a.hash);
  EXPECT_NE(c.jobs[0].id, a.jobs[0].id) << "the acne-grazing reference must be re-rendered";
  EXPECT_EQ(c.jobs[1].id, a.jobs[1].id) << "the ao-crevices reference is untouched";
  const Manifest quick = plan(suite, true);
  EXPECT_NE(quick.hash, a.hash);
  EXPECT_EQ(quick.jobs[2].width, 24);
  EXPECT_EQ(quick.jobs[2].repeats, 1);
}

TEST(SuitePlan, JobListsAreParsedAndChecked) {
  EXPECT_EQ(parse_job_list("0..2,5", 8), (std::vector<std::size_t>{0, 1, 2, 5}));
  EXPECT_EQ(parse_job_list("3,1..3", 8), (std::vector<std::size_t>{3, 1, 2}));
  EXPECT_THROW(parse_job_list("2..9", 8), InputError);
  EXPECT_THROW(parse_job_list("3..1", 8), InputError);
  EXPECT_THROW(parse_job_list("a", 8), InputError);
  EXPECT_THROW(parse_job_list("", 8), InputError);
  EXPECT_EQ(format_job_list({0, 1, 2, 5, 7, 8}), "0..2,5,7..8");
  EXPECT_EQ(format_job_list({4}), "4");
  EXPECT_EQ(parse_job_list(format_job_list({3, 4, 9}), 10), (std::vector<std::size_t>{3, 4, 9}));
}

TEST(SuiteMetrics, StarSegmentsAverageOverTheirMatches) {
  const std::map<std::string, double> m = {{"shadow.sun.acne_rate", 0.25}, {"shadow.lamp.acne_rate", 0.75},
                                           {"shadow.sun.leak_rate", 9.0}, {"ao.rmse", 0.5}};
  EXPECT_DOUBLE_EQ(metric_value(m, "shadow.*.acne_rate"), 0.5);
  EXPECT_DOUBLE_EQ(metric_value(m, "ao.rmse"), 0.5);
  EXPECT_TRUE(std::isnan(metric_value(m, "reflection.flip")));
}

class SuiteRun : public test::TempDirTest {};

// One valid record per job, of this manifest; each test job has a finite
// error and its image; the CSV has a row per job; the report exists.
TEST_F(SuiteRun, TinySuiteRecordsEveryJobOnceAndReusesItsReferences) {
  const Manifest m = plan(load_suite(kTiny), false);
  const RunSummary s = run_suite(m, {.out = dir / "run", .cache = {}, .workers = 1, .resume = false, .executable = {}});
  EXPECT_EQ(s.ran, m.jobs.size());
  EXPECT_EQ(lines(dir / "run" / "results.jsonl"), m.jobs.size());
  const LoadedRecords loaded = load_records(dir / "run", m.hash);
  ASSERT_EQ(loaded.records.size(), m.jobs.size());
  EXPECT_EQ(loaded.torn_lines, 0);
  for (const SuiteRecord& r : loaded.records) {
    EXPECT_EQ(r.id, m.jobs[r.job].id);
    EXPECT_TRUE(fs::exists(dir / "run" / r.image)) << r.image;
    if (m.jobs[r.job].reference) continue;
    EXPECT_TRUE(std::isfinite(r.error)) << r.label;
    EXPECT_GT(r.cost_ms.median, 0.0) << r.label;
    EXPECT_LE(r.cost_ms.min, r.cost_ms.median);
    EXPECT_LE(r.cost_ms.median, r.cost_ms.max);
    EXPECT_FALSE(r.passes.empty());
  }
  EXPECT_EQ(lines(dir / "run" / "results.csv"), m.jobs.size() + 1);
  ASSERT_TRUE(fs::exists(dir / "run" / "report.html"));
  // The tiny suite's own report loads headless with no console error or blocked fetch.
  if (const fs::path chromium = test::find_chromium(); !chromium.empty()) {
    const std::string log = test::load_in_chromium(chromium, dir / "run" / "report.html", dir / "report.png");
    EXPECT_EQ(test::console_lines(log), "");
    EXPECT_TRUE(fs::exists(dir / "report.png"));
  }

  // Run again: the references come from the cache, untouched.
  const fs::path exr = dir / "run" / "references" / (m.jobs[0].id + ".exr");
  const auto written = fs::last_write_time(exr);
  run_suite(m, {.out = dir / "run", .cache = {}, .workers = 1, .resume = false, .executable = {}});
  EXPECT_EQ(fs::last_write_time(exr), written);
  const LoadedRecords again = load_records(dir / "run", m.hash);
  ASSERT_EQ(again.records.size(), m.jobs.size());
  EXPECT_EQ(again.records[0].device.rfind("cached: ", 0), 0u) << again.records[0].device;
}

// A ray-traced curve on a shadow study would be scored on visibility, which
// every integrator traces exactly (error 0, advised as free and perfect):
// the suite file is refused, naming the curve and the remedy.
TEST_F(SuiteRun, ACurveOnAShadowStudyIsRefused) {
  nlohmann::json doc = nlohmann::json::parse(std::ifstream(kTiny));
  doc["studies"][0]["curve"] = {{"name", "pathtrace"}, {"backend", "pathtrace"}, {"spp", {1, 4}}};
  for (auto& [name, scene] : doc["scenes"].items())  // relative to tiny.json
    scene["file"] = (kTiny.parent_path() / scene["file"].get<std::string>()).string();
  const fs::path file = dir / "curve-on-shadow.json";
  std::ofstream(file) << doc.dump();
  try {
    load_suite(file);
    ADD_FAILURE() << "a curve on a shadow study must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/studies/0/curve"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"beauty\""), std::string::npos) << e.what();
  }
}

// A torn last line (a write cut short) is skipped, and --resume redoes only
// that job; another manifest's directory is refused.
TEST_F(SuiteRun, ResumeRedoesOnlyJobsWithoutAValidRecord) {
  const Manifest m = plan(load_suite(kTiny), false);
  const RunOptions options{.out = dir / "run", .cache = {}, .workers = 1, .resume = false, .executable = {}};
  run_suite(m, options);
  // Drop the last record and leave half a line in its place.
  const fs::path results = dir / "run" / "results.jsonl";
  std::ifstream in(results);
  std::vector<std::string> kept;
  for (std::string line; std::getline(in, line);) kept.push_back(line);
  in.close();
  const std::string last = kept.back();
  kept.pop_back();
  std::ofstream out(results, std::ios::trunc);
  for (const std::string& line : kept) out << line << "\n";
  out << last.substr(0, last.size() / 2);
  out.close();
  const LoadedRecords torn = load_records(dir / "run", m.hash);
  EXPECT_EQ(torn.torn_lines, 1);
  EXPECT_EQ(torn.records.size(), m.jobs.size() - 1);

  RunOptions resume = options;
  resume.resume = true;
  const RunSummary s = run_suite(m, resume);
  EXPECT_EQ(s.ran, 1u);
  EXPECT_EQ(s.kept, m.jobs.size() - 1);
  EXPECT_EQ(load_records(dir / "run", m.hash).records.size(), m.jobs.size());

  Suite other = load_suite(kTiny);
  other.repeats = 1;
  EXPECT_THROW(run_suite(plan(other, false), options), InputError);
}

}  // namespace
}  // namespace duo::suite
