// A sequence study (suite_file.h: "frames") on acne-sweep at 32 × 24: every
// job renders the animation's 8 frames, the reference's are cached one EXR a
// frame, and a test is judged on the pair of sequences. An unbiased map's
// acne swims as the sun sweeps (compare --frames at the scene's size: 45 % of
// pixels flip a frame, against 0.03 % with the slope bias), so its flip rate
// must exceed the slope bias's many times over; both are the study's error.
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "common/util/error.h"
#include "suite/manifest.h"
#include "suite/results_store.h"
#include "suite/suite_file.h"
#include "suite/suite_run.h"
#include "tests/support/temp_dir.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

class SequenceStudy : public test::TempDirTest {
 protected:
  Json suite_json(const std::string& frames) const {
    return {{"format", "duorender-suite"}, {"version", 1}, {"name", "sequence"}, {"repeats", 1},
            {"scenes", {{"acne-sweep", {{"file", (fs::path(DUO_SCENES_DIR) / "acne-sweep.json").string()},
                                        {"width", 32}, {"height", 24}}}}},
            {"studies", Json::array({{{"name", "temporal"}, {"effect", "shadow"}, {"scenes", {"acne-sweep"}},
                                      {"error", "shadow.*.flip_rate"}, {"frames", frames},
                                      {"reference", {{"backend", "raytrace"}}},
                                      {"families", Json::array({{{"name", "hard"},
                                                                 {"sweep", {{"shadow.bias", {"none", "slope"}}}}}})}}})}};
  }
  fs::path write(const Json& doc, const std::string& name) const {
    const fs::path file = dir / name;
    std::ofstream(file) << doc.dump();
    return file;
  }
};

// The acTL chunk's frame count of an animated PNG, 0 when it has none.
std::uint32_t apng_frames(const fs::path& png) {
  std::ifstream in(png, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = bytes.find("acTL");
  if (at == std::string::npos || at + 8 > bytes.size()) return 0;
  std::uint32_t n = 0;
  for (int i = 0; i < 4; ++i) n = n << 8 | std::uint8_t(bytes[at + 4 + std::size_t(i)]);
  return n;
}

TEST_F(SequenceStudy, JudgesThePairOfSequences) {
  const Manifest m = plan(load_suite(write(suite_json("all"), "s.json")), false);
  ASSERT_EQ(m.jobs.size(), 3u);
  for (const Job& j : m.jobs) {
    EXPECT_EQ(j.first_frame, 0) << j.label;
    EXPECT_EQ(j.last_frame, 7) << j.label;
  }
  const Manifest round_trip = manifest_from_json(to_json(m), "manifest");
  EXPECT_EQ(round_trip.jobs[1].last_frame, 7);
  EXPECT_EQ(round_trip.jobs[1].id, m.jobs[1].id);

  run_suite(m, {.out = dir / "run", .cache = {}, .workers = 1, .resume = false, .executable = {}});
  const LoadedRecords loaded = load_records(dir / "run", m.hash);
  ASSERT_EQ(loaded.records.size(), 3u);
  for (int f = 0; f < 8; ++f) {
    char name[64];
    std::snprintf(name, sizeof name, "%s.%04d.exr", m.jobs[0].id.c_str(), f);
    EXPECT_TRUE(fs::is_regular_file(dir / "run" / "references" / name)) << name;
  }
  std::map<std::string, const SuiteRecord*> by_label;
  for (const SuiteRecord& r : loaded.records) {
    by_label[r.label] = &r;
    EXPECT_EQ(r.frames, 8) << r.label;
    std::set<std::string> names;
    for (const PassSpread& p : r.passes) EXPECT_TRUE(names.insert(p.name).second) << r.label << ": " << p.name << " twice";
    EXPECT_EQ(apng_frames(dir / "run" / r.image), 8u) << r.label << ": its preview plays every frame";
  }
  const SuiteRecord& none = *by_label.at("hard · shadow.bias=none");
  const SuiteRecord& slope = *by_label.at("hard · shadow.bias=slope");
  for (const SuiteRecord* r : {&none, &slope}) {
    EXPECT_DOUBLE_EQ(r->error, r->metrics.at("shadow.sun.flip_rate")) << r->label;
    EXPECT_TRUE(r->metrics.count("temporal.instability")) << r->label;
    EXPECT_TRUE(r->metrics.count("mean.shadow.sun.acne_rate")) << r->label << ": each frame's, averaged";
    EXPECT_EQ(r->metrics.at("temporal.steps"), 7.0);
  }
  EXPECT_GT(none.error, 0.1) << "an unbiased map's acne swims";
  EXPECT_GT(none.error, 20.0 * slope.error);
  EXPECT_GT(none.metrics.at("temporal.instability"), 20.0 * slope.metrics.at("temporal.instability"));
}

TEST_F(SequenceStudy, BadFramesAreRefusedNamingThePlace) {
  const auto refused = [&](const Json& doc, const std::string& where, bool at_plan) {
    try {
      const Suite s = load_suite(write(doc, "bad.json"));
      if (at_plan) plan(s, false);
      ADD_FAILURE() << where << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  };
  refused(suite_json("3..1"), "/studies/0/frames", false);
  refused(suite_json("some"), "/studies/0/frames", false);
  refused(suite_json("0..99"), "frames 0..7", true);  // the scene has 8
}

// --studies keeps the named studies in the suite's order and names an unknown one.
TEST(SuiteStudies, OnlyTheNamedStudiesAreKept) {
  const Suite tiny = load_suite(fs::path(DUO_SUITES_DIR) / "tiny.json");
  ASSERT_EQ(tiny.studies.size(), 2u);
  const Suite ao = only_studies(tiny, {"ao"});
  ASSERT_EQ(ao.studies.size(), 1u);
  EXPECT_EQ(ao.studies[0].name, "ao");
  EXPECT_EQ(only_studies(tiny, {"ao", "shadow"}).studies[0].name, "shadow") << "the suite's order";
  try {
    only_studies(tiny, {"sadow"});
    ADD_FAILURE() << "an unknown study was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sadow"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("shadow, ao"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace duo::suite
