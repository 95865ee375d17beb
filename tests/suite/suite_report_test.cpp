// The suite's HTML page on records built in code: its sections, its escaping,
// which images it embeds (and that they decode to the pixels written), the
// note for a missing image, and a real browser loading it cleanly. The page
// goes to $DUO_TEST_OUTPUT when it is set.
#include "suite/suite_report.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/image/image_io.h"
#include "common/report/base64.h"
#include "common/report/png_codec.h"
#include "tests/support/chromium.h"
#include "tests/support/temp_dir.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;

const char* const kEvil = "<script>alert(1)</script>";
const char* const kEvilEscaped = "&lt;script&gt;alert(1)&lt;/script&gt;";

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

// A flat-coloured 8 x 6 PNG at run_dir/name.
void write_png(const fs::path& run_dir, const std::string& name, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Rgb8Image image{8, 6, {}};
  for (int i = 0; i < 8 * 6; ++i) image.rgb.insert(image.rgb.end(), {r, g, b});
  const std::vector<std::uint8_t> png = encode_png(image);
  fs::create_directories((run_dir / name).parent_path());
  std::ofstream(run_dir / name, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
}

SuiteRecord rec(const std::string& study, const std::string& scene, const std::string& family,
                const std::string& label, double ms, double error, bool curve = false) {
  SuiteRecord r;
  r.study = study;
  r.scene = scene;
  r.family = family;
  r.label = label;
  r.curve = curve;
  r.backend = curve ? "pathtrace" : "raster";
  r.cost_ms = {ms, 0.9 * ms, 1.3 * ms};
  r.total_ms = {2 * ms, 2 * ms, 2 * ms};
  r.repeats = 3;
  r.error = error;
  r.error_metric = study == "ao" ? "ao.rmse" : "shadow.*.visibility_rmse";
  r.metrics = {{"beauty.flip", error / 2}, {"beauty.rmse", error / 3}, {"beauty.psnr", 30.0}};
  r.id = study + "/" + scene + "/" + label;
  r.reference = study + "/" + scene + "/ref";
  r.device = "test GPU";
  r.pass_clock = "wall";
  return r;
}

class SuiteReport : public test::TempDirTest {
 protected:
  // Two studies, two scenes; shadow has a curve and a reference record, ao neither.
  SuiteReportInput input() const {
    SuiteReportInput in;
    in.name = std::string("nightly ") + kEvil;
    in.description = "every family on every scene";
    in.manifest = "0123456789abcdef0123456789abcdef";
    in.run_dir = dir;
    in.run_s = 12.5;
    SuiteRecord ref = rec("shadow", "grazing", "raytrace", "reference rt", 80, NAN);
    ref.id = "shadow/grazing/ref";
    ref.reference.clear();
    ref.backend = "raytrace";
    ref.image = "images/ref.png";
    std::vector<SuiteRecord>& r = in.records;
    r = {rec("shadow", "grazing", "hard", "hard · res=512", 1, 0.3),
         rec("shadow", "grazing", "pcf", kEvil, 3, 0.1),
         rec("shadow", "grazing", "pcf", "pcf · slow", 9, 0.2),  // beaten by the evil label: not on the front
         rec("shadow", "grazing", "pathtrace", "pt · spp=4", 20, 0.15, true),
         rec("shadow", "grazing", "pathtrace", "pt · spp=64", 200, 0.01, true),
         ref,
         rec("shadow", "contact", "hard", "hard · res=512", 2, 0.4),
         rec("shadow", "contact", "pcf", "pcf · size=5", 4, 0.2),
         rec("shadow", "contact", "pathtrace", "pt · spp=4", 30, 0.5, true),
         rec("ao", "grazing", "ssao", "ssao · r=1", 0.5, 0.2),
         rec("ao", "grazing", "gtao", "gtao · r=1", 0.8, 0.1),
         rec("ao", "grazing", "gtao", "gtao · broken", 0.9, NAN)};
    r[0].image = "images/hard.png";
    r[1].image = "images/evil.png";
    r[2].image = "images/slow.png";     // exists, but not Pareto-optimal
    r[4].image = "images/missing.png";  // on the front, never written
    return in;
  }
  void SetUp() override {
    TempDirTest::SetUp();
    write_png(dir, "images/ref.png", 250, 250, 250);
    write_png(dir, "images/hard.png", 200, 10, 10);
    write_png(dir, "images/evil.png", 10, 200, 10);
    write_png(dir, "images/slow.png", 10, 10, 200);
  }
};

// The decoded colour of every embedded image, in page order.
std::vector<std::array<std::uint8_t, 3>> embedded_colours(const std::string& html) {
  std::vector<std::array<std::uint8_t, 3>> out;
  const std::string prefix = "data:image/png;base64,";
  for (std::size_t at = html.find(prefix); at != std::string::npos; at = html.find(prefix, at + 1)) {
    const std::size_t start = at + prefix.size(), end = html.find('"', start);
    const Rgb8Image image = decode_png(base64_decode(html.substr(start, end - start)));
    out.push_back({image.rgb[0], image.rgb[1], image.rgb[2]});
  }
  return out;
}

TEST_F(SuiteReport, EverySectionPerStudyAndScene) {
  const std::string html = suite_report_html(input());
  EXPECT_EQ(count(html, "<section class=\"group\""), 3u);
  for (const char* id : {"id=\"g0\"", "id=\"g1\"", "id=\"g2\"", "href=\"#g2\""}) EXPECT_EQ(count(html, id), 1u) << id;
  EXPECT_NE(html.find("<h2>shadow &rsaquo; grazing</h2>"), std::string::npos);
  EXPECT_NE(html.find("<h2>ao &rsaquo; grazing</h2>"), std::string::npos);
  for (const char* h : {"<h3>Pareto-optimal configurations</h3>", "<h3>What to pick</h3>", "<h3>Equal time</h3>",
                        "<h3>Equal error</h3>", "<h3>Crossover</h3>", "<h3>Every job</h3>"})
    EXPECT_EQ(count(html, h), 3u) << h;
  // Pictures first: the plot, then the images, before the tables.
  EXPECT_LT(html.find("<svg class=\"plot\""), html.find("<h3>Pareto-optimal"));
  EXPECT_LT(html.find("<h3>What to pick"), html.find("<h3>Equal time"));
  EXPECT_EQ(count(html, "<svg class=\"plot\""), 3u);
  EXPECT_EQ(count(html, "<polyline class=\"curve\""), 1u);  // only shadow/grazing has a curve of two points
  EXPECT_EQ(count(html, "<table class=\"equal-time\">"), 3u);
  EXPECT_EQ(count(html, "<table class=\"jobs\">"), 3u);
  EXPECT_NE(html.find("Content-Security-Policy\" content=\"default-src 'none'; img-src data:;"), std::string::npos);
  EXPECT_NE(html.find("run time 12.5&nbsp;s"), std::string::npos);
  EXPECT_NE(html.find("0123456789abcdef0123456789abcdef"), std::string::npos);
  // What to pick, with its numbers: hard at 1 ms is the fastest; pt · spp=64 the least error;
  // pathtrace beats hard at 20 ms (0.15 against 0.3) but never pcf's 0.1 on "contact".
  EXPECT_NE(html.find("Fastest: <b>hard · res=512</b> (hard), 1&nbsp;ms, error 0.3."), std::string::npos);
  EXPECT_NE(html.find("Least error: <b>pt · spp=64</b> (pathtrace), error 0.01 in 200&nbsp;ms."), std::string::npos);
  EXPECT_NE(html.find("pathtrace is as good as hard at equal time from 20&nbsp;ms: pt · spp=4 reaches 0.15 where "
                      "hard's best within that time is 0.3"), std::string::npos);
  // On grazing the least raster error (the evil label's 0.1) has nothing cheaper within 2x; on
  // contact hard's 0.4 is within 2x pcf's 0.2, at half the cost.
  EXPECT_NE(html.find(std::string("Least raster error: <b>") + kEvilEscaped + "</b> (pcf), error 0.1 in 3&nbsp;ms; "
                      "nothing within 2&times; its error is cheaper."), std::string::npos);
  EXPECT_NE(html.find("Good enough: <b>hard · res=512</b> (hard), 2&nbsp;ms, error 0.4, within 2&times; the least "
                      "raster error (0.2, <b>pcf · size=5</b> (pcf) in 4&nbsp;ms): 2&times; cheaper."),
            std::string::npos);
  EXPECT_NE(html.find("pathtrace never matches pcf at equal time within the measured range"), std::string::npos);
  EXPECT_NE(html.find("never within the measured range</td>"), std::string::npos);
  // Every job is listed, the unmeasured one too, with its cost spread and the key metrics.
  EXPECT_NE(html.find("<td class=\"left\">gtao · broken</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>2.7&ndash;3.9</td>"), std::string::npos);  // the evil label's 3 ms spread
  EXPECT_NE(html.find("<th>beauty.flip</th><th>beauty.rmse</th></tr>"), std::string::npos);  // psnr is no key metric
  EXPECT_NE(html.find("1 without a finite error or cost"), std::string::npos);
}

// Where compare broke the error down per material, a table gives the study's
// metric per material and job, names in natural order (r2 before r10); a study
// without a breakdown has none.
TEST_F(SuiteReport, ByMaterialWhereCompareBrokeTheErrorDown) {
  SuiteReportInput in = input();
  for (SuiteRecord& r : in.records) {
    if (r.study != "ao") continue;
    r.error_metric = "beauty.flip";
    r.metrics["materials.metal_r10.flip"] = 0.25;
    r.metrics["materials.metal_r2.flip"] = 0.125;
    r.metrics["materials.metal_r2.mae"] = 0.5;  // another metric: not this table's
  }
  const std::string html = suite_report_html(in);
  EXPECT_EQ(count(html, "<h3>By material</h3>"), 1u) << "only the ao study has a breakdown";
  EXPECT_NE(html.find("<th>cost (median)</th><th>metal_r2</th><th>metal_r10</th></tr>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"left\">ssao · r=1</td><td>0.5&nbsp;ms</td><td>0.125</td><td>0.25</td></tr>"),
            std::string::npos);
  EXPECT_LT(html.find("<h3>By material</h3>"), html.rfind("<h3>Every job</h3>")) << "before the jobs of its section";
}

TEST_F(SuiteReport, StatesTheClockThatTimedTheRasterPasses) {
  SuiteReportInput in = input();
  const std::string wall = "raster passes timed by the wall clock closed by glFinish (raster.pass_clock=wall)";
  EXPECT_EQ(count(suite_report_html(in), wall), 1u);
  // Records from before the setting were timed by GL timer queries: the page says so, and what they miss.
  for (SuiteRecord& r : in.records)
    if (r.backend == "raster") {
      r.pass_clock = "gpu_query";
      break;
    }
  const std::string html = suite_report_html(in);
  EXPECT_EQ(count(html, wall), 1u);
  EXPECT_NE(html.find("GL timer queries (they miss llvmpipe's rasterization) (raster.pass_clock=gpu_query)"),
            std::string::npos);
}

TEST_F(SuiteReport, EscapesEveryUserString) {
  const std::string html = suite_report_html(input());
  EXPECT_EQ(html.find(kEvil), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);  // the page has no script of its own either
  EXPECT_NE(html.find(std::string("<title>Suite: nightly ") + kEvilEscaped + "</title>"), std::string::npos);
  EXPECT_GE(count(html, kEvilEscaped), 5u);  // title, heading, figure, plot, tables
}

TEST_F(SuiteReport, EmbedsTheParetoImagesAndTheReferenceAndNotesMissingOnes) {
  const std::string html = suite_report_html(input());
  // shadow/grazing: the reference (white), then the front by time: hard (red), the evil label
  // (green), pt · spp=64 (missing). The blue "slow" image is off the front. The other groups'
  // records have no image.
  const std::vector<std::array<std::uint8_t, 3>> colours = embedded_colours(html);
  ASSERT_EQ(colours.size(), 3u);
  EXPECT_EQ(colours[0], (std::array<std::uint8_t, 3>{250, 250, 250}));
  EXPECT_EQ(colours[1], (std::array<std::uint8_t, 3>{200, 10, 10}));
  EXPECT_EQ(colours[2], (std::array<std::uint8_t, 3>{10, 200, 10}));
  EXPECT_NE(html.find("width=\"8\" height=\"6\""), std::string::npos);
  EXPECT_NE(html.find("<p class=\"note\">image not found: images/missing.png</p>"), std::string::npos);
  EXPECT_NE(html.find("<p class=\"note\">no image recorded</p>"), std::string::npos);
  EXPECT_NE(html.find("reference: reference rt (raytrace)"), std::string::npos);
  // Each thumbnail opens its file; each Pareto-optimal one has its FLIP heat
  // map beside it (the job writes images/<id>.flip.png; none here yet: noted).
  EXPECT_NE(html.find("<a href=\"images/hard.png\""), std::string::npos);
  EXPECT_NE(html.find("its LDR-FLIP against the reference"), std::string::npos);
  EXPECT_NE(html.find("image not found: images/hard.flip.png"), std::string::npos);

  // A file that is not a PNG is a note too, not an embedded blob.
  std::ofstream(dir / "images/hard.png") << "not a png";
  const std::string broken = suite_report_html(input());
  EXPECT_EQ(embedded_colours(broken).size(), 2u);
  EXPECT_NE(broken.find("not a PNG: images/hard.png"), std::string::npos);
}

TEST_F(SuiteReport, WithoutRecordsThePageStillRenders) {
  SuiteReportInput in;
  in.name = "empty";
  const std::string html = suite_report_html(in);
  EXPECT_NE(html.find("No records."), std::string::npos);
  EXPECT_EQ(html.find("<section"), std::string::npos);
}

TEST_F(SuiteReport, LoadsInChromiumWithoutErrors) {
  const fs::path chromium = test::find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium not installed (apt-get install chromium): browser check skipped";
  // The check must be able to fail: a policy violation is reported. This page's
  // own policy forbids inline script, which it then runs.
  std::ofstream(dir / "blocked.html")
      << "<!DOCTYPE html><meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'\">"
         "<p>x</p><script>document.title = 'ran';</script>";
  const std::string blocked = test::console_lines(test::load_in_chromium(chromium, dir / "blocked.html",
                                                                         dir / "blocked.png"));
  EXPECT_NE(blocked.find("Content Security Policy"), std::string::npos) << "the violation detector saw nothing";

  std::ofstream(dir / "suite.html") << suite_report_html(input());
  const std::string log = test::load_in_chromium(chromium, dir / "suite.html", dir / "shot.png");
  EXPECT_EQ(test::console_lines(log), "") << "console errors or blocked fetches";
  const Image shot = read_image(dir / "shot.png");
  EXPECT_EQ(shot.width(), 1200);
  if (const char* out = std::getenv("DUO_TEST_OUTPUT"); out && *out) {
    fs::copy_file(dir / "suite.html", fs::path(out) / "suite_report.html", fs::copy_options::overwrite_existing);
    fs::copy_file(dir / "shot.png", fs::path(out) / "suite_report_screenshot.png",
                  fs::copy_options::overwrite_existing);
  }
}

}  // namespace
}  // namespace duo::suite
