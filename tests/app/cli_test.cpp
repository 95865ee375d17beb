// The duorender CLI end to end: exit codes (0 ok, 1 threshold failed, 2 bad input
// or usage, 3 runtime failure), errors that name the file and place, and outputs
// that are complete or absent.
#include <algorithm>
#include <fstream>
#include <tuple>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "common/image/image_io.h"
#include "common/report/base64.h"
#include "common/util/subprocess.h"
#include "common/util/text_file.h"
#include "tests/app/run_cli.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;

using test::Outcome;
using test::run;

class Cli : public test::CliTest {
 protected:
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(Cli, HelpExitsZeroAndListsTheSubcommands) {
  Outcome r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("render"), std::string::npos);
  EXPECT_NE(r.output.find("compare"), std::string::npos);
  EXPECT_EQ(run("render --help").status, 0);
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
  EXPECT_EQ(run("render " + cornell + " --backend opengl -o " + at("a.exr")).status, 2);
  EXPECT_EQ(run("render " + cornell + " --backend raytrace").status, 2);  // no -o
  EXPECT_EQ(run("render " + cornell + " --backend raytrace --width 0 -o " + at("a.exr")).status, 2);
  Outcome r = run("render " + cornell + " --backend raytrace -o " + at("a.jpg"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("a.jpg: output must end in .exr or .png"), std::string::npos) << r.output;
  EXPECT_TRUE(files().empty());
}

TEST_F(Cli, BadSceneExitsTwoNamingFileAndPlace) {
  std::ofstream(at("bad.json")) << R"({"format": "duorender-scene", "version": 1, "camera": {"position": [0,0,0]}})";
  Outcome r = run("render " + at("bad.json") + " --backend raytrace -o " + at("a.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(at("bad.json") + ": /camera/look_at: missing field"), std::string::npos) << r.output;

  r = run("render " + at("missing.json") + " --backend raytrace -o " + at("a.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("missing.json: no such file"), std::string::npos) << r.output;
  EXPECT_EQ(files(), std::vector<std::string>{"bad.json"});
}

TEST_F(Cli, UnknownSettingsAndSceneKeysExitTwo) {
  Outcome r = run("render " + cornell + " --backend raytrace --set shadow.nonsense=1 -o " + at("a.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("shadow.nonsense"), std::string::npos) << r.output;
  r = run("render " + cornell + " --backend raytrace --set lights.moon.intensity=[1,1,1] -o " + at("a.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("nothing named 'moon'"), std::string::npos) << r.output;
  EXPECT_TRUE(files().empty());
}

// render --frames: each frame of the scene's animation to its outputs'
// printf pattern; what the tracks do not move stays bit for bit the same
// (the ray tracer's seed is the same for every frame), what they move does
// not; a pattern without its %d, or a frame past the last, is exit 2 and
// writes nothing.
TEST_F(Cli, RenderFramesWritesEachFrameOfTheAnimation) {
  nlohmann::json scene = nlohmann::json::parse(std::ifstream(cornell));
  scene["animation"] = {{"fps", 2}, {"duration_s", 1.5},
                        {"tracks", {{"camera.vfov_deg", {{0, 39.3}, {0.5, 39.3}, {1.5, 30.0}}}}}};
  std::ofstream(at("anim.json")) << scene.dump();
  Outcome r = run("render " + at("anim.json") + " --backend raytrace --width 32 --height 32 --frames all -o " +
                  at("f_%03d.exr"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(files(), (std::vector<std::string>{"anim.json", "f_000.exr", "f_001.exr", "f_002.exr"}));
  const Image f0 = read_image(at("f_000.exr")), f1 = read_image(at("f_001.exr")), f2 = read_image(at("f_002.exr"));
  EXPECT_EQ(f1.metadata.at("frame"), "1");
  const auto same = [](const Image& a, const Image& b) {
    return a.data().size() == b.data().size() &&
           std::equal(a.data().begin(), a.data().end(), b.data().begin());
  };
  EXPECT_TRUE(same(f0, f1)) << "the field of view is keyed 39.3 at both: a static pair";
  EXPECT_FALSE(same(f1, f2)) << "zoomed in by frame 2";
  r = run("render " + at("anim.json") + " --backend raytrace --width 32 --height 32 --frames 1..3 -o " + at("g_%d.exr"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("has frames 0..2"), std::string::npos) << r.output;
  r = run("render " + at("anim.json") + " --backend raytrace --frames 1 -o " + at("plain.exr"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("one %d or %04d"), std::string::npos) << r.output;
  EXPECT_EQ(files().size(), 4u) << "nothing written by the refused commands";

  // compare --frames over the sequence against itself: every frame's metrics,
  // and no temporal difference (common/metrics/temporal.h; its values on
  // constructed sequences: tests/common/temporal_test.cpp).
  r = run("compare " + at("f_%03d.exr") + " " + at("f_%03d.exr") + " --frames all --json " + at("seq.json") +
          " --fail 'temporal.instability>0' --fail 'shadow.ceiling.flip_rate>0'");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json seq = nlohmann::json::parse(std::ifstream(at("seq.json")));
  EXPECT_EQ(seq["frames"].size(), 3u);
  EXPECT_EQ(seq["frames"][2]["frame"], 2);
  EXPECT_EQ(seq["temporal"]["steps"], 2);
  EXPECT_EQ(seq["temporal"]["instability"], 0.0);
  EXPECT_EQ(seq["shadow"]["ceiling"]["flip_rate"], 0.0);
  EXPECT_EQ(seq["shadow"]["ceiling"]["missed_flip_rate"], 0.0);
  EXPECT_EQ(seq["temporal"]["reprojected"]["instability"], 0.0) << "the renders carry depth and cameras";
  EXPECT_GT(seq["temporal"]["reprojected"]["judged"], 0.5);
  r = run("compare " + at("f_%03d.exr") + " " + at("f_%03d.exr") + " --frames all --html " + at("seq.html"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string page = read_text(at("seq.html"));
  EXPECT_NE(page.find("id=\"motion\""), std::string::npos) << "the sequence page's strips and plot";
  EXPECT_NE(page.find("<h3>Played</h3>"), std::string::npos) << "both sequences played";
  {  // as animated PNGs of every frame: acTL's num_frames is 3
    const std::string uri = "data:image/png;base64,";
    const std::size_t at = page.find(uri, page.find("<h3>Played</h3>")) + uri.size();
    const std::vector<std::uint8_t> png = base64_decode(page.substr(at, page.find('"', at) - at));
    const std::string bytes(png.begin(), png.end());
    const std::size_t actl = bytes.find("acTL");
    ASSERT_NE(actl, std::string::npos) << "an animated PNG";
    EXPECT_EQ(png[actl + 7], 3u);
  }
  EXPECT_EQ(seq["definitions"].count("temporal.instability"), 1u) << "compare.json defines its temporal metrics";
  EXPECT_TRUE(seq["mean"]["beauty"].contains("flip")) << "and averages each frame's";
  std::filesystem::remove(at("seq.html"));
  r = run("compare " + at("f_%03d.exr") + " " + at("f_%03d.exr") + " --frames 0..5");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("f_003.exr"), std::string::npos) << "the missing frame is named: " << r.output;
}

TEST_F(Cli, RenderWritesEveryOutputAndCompareReportsThem) {
  const std::string small = " --width 64 --height 64";
  Outcome r = run("render " + cornell + " --backend raytrace" + small + " -o " + at("ref.exr") + " -o " + at("ref.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(files(), (std::vector<std::string>{"ref.exr", "ref.png"}));  // and no temporaries
  const Image ref = read_image(at("ref.exr"));
  EXPECT_EQ(ref.width(), 64);
  EXPECT_EQ(ref.metadata.at("backend"), "raytrace");
  EXPECT_TRUE(ref.has_channel("visibility.ceiling"));

  r = run("compare " + at("ref.exr") + " " + at("ref.exr") + " --json " + at("same.json") + " --fail 'beauty.rmse>0'");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json same = nlohmann::json::parse(std::ifstream(at("same.json")));
  EXPECT_EQ(same["beauty"]["rmse"], 0.0);
  EXPECT_EQ(same["objectid_agreement"], 1.0);
  EXPECT_EQ(same["shadow"]["ceiling"]["acne_rate"], 0.0);
  EXPECT_EQ(same["shadow"]["ceiling"]["leak_rate"], 0.0);

  // A dimmer light: a different image, so a zero-RMSE threshold fails with exit 1.
  r = run("render " + cornell + " --backend raytrace" + small +
          " --set lights.ceiling.radiance=[1,1,1] -o " + at("dim.exr"));
  ASSERT_EQ(r.status, 0) << r.output;
  r = run("compare " + at("ref.exr") + " " + at("dim.exr") + " --fail 'beauty.rmse>0.001' --fail 'beauty.ssim<0'");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL: beauty.rmse = "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("FAIL: beauty.ssim"), std::string::npos) << r.output;  // that one holds
  // A key that is not in the comparison is a usage error (exit 2), named with the nearest key.
  r = run("compare " + at("ref.exr") + " " + at("dim.exr") + " --fail 'beauty.flp>0.05'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("did you mean 'beauty.flip'"), std::string::npos) << r.output;
  EXPECT_EQ(run("compare " + at("ref.exr") + " " + at("dim.exr") + " --fail beauty.rmse=1").status, 2);
}

TEST_F(Cli, RenderJsonListsEveryPassWithItsTime) {
  // The file form: written atomically beside the image, every pass named with
  // a time >= 0 whose sum does not exceed the total.
  Outcome r = run("render " + cornell + " --backend raster --width 64 --height 64 -o " + at("r.exr") + " --json " +
                  at("r.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(files(), (std::vector<std::string>{"r.exr", "r.json"}));
  const nlohmann::json timing = nlohmann::json::parse(std::ifstream(at("r.json")));
  EXPECT_EQ(timing["backend"], "raster");
  EXPECT_EQ(timing["width"], 64);
  std::vector<std::string> names;
  double sum = 0.0;
  for (const auto& p : timing["passes"]) {
    names.push_back(p["name"]);
    EXPECT_GE(p["ms"].get<double>(), 0.0) << p;
    sum += p["ms"].get<double>();
  }
  EXPECT_NE(std::find(names.begin(), names.end(), "gbuffer"), names.end());
  EXPECT_LE(sum, timing["total_ms"].get<double>());
  // The stdout form is nothing but the JSON.
  r = run("render " + cornell + " --backend raytrace --width 16 --height 16 -o " + at("t.exr") + " --json -");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json stdout_timing = nlohmann::json::parse(r.output);
  EXPECT_EQ(stdout_timing["passes"][0]["name"], "bvh_build");
  EXPECT_EQ(stdout_timing["metadata"]["raytrace.primary_rays"], "256");
}

// The caps of common/util/resource_limits.h, overridden low: the estimate is
// refused before anything is allocated, exit 2, naming the request and the
// variable that sets the cap; nothing is written.
TEST_F(Cli, RequestsAboveTheMemoryAndTriangleCapsAreRefusedBeforeAllocation) {
  Outcome r = run("render " + cornell + " --backend raster --width 4096 --height 4096 -o " + at("r.exr"),
                  "DUO_MAX_MEMORY_MIB=64");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("raster: a 4096x4096 frame"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("above the limit of 64 MiB (DUO_MAX_MEMORY_MIB)"), std::string::npos) << r.output;
  r = run("render " + cornell + " --backend raytrace --width 8192 --height 8192 -o " + at("t.exr"),
          "DUO_MAX_MEMORY_MIB=64");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("raytrace: a 8192x8192 image"), std::string::npos) << r.output;
  const std::string complex = std::string(DUO_SCENES_DIR) + "/complex.json";
  r = run("render " + complex + " --backend raytrace -o " + at("c.exr"), "DUO_MAX_TRIANGLES=50000");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("complex.json: 101122 triangles, above the limit of 50000 (DUO_MAX_TRIANGLES)"),
            std::string::npos) << r.output;
  r = run("render " + cornell + " --backend raster -o " + at("r.exr"), "DUO_MAX_MEMORY_MIB=lots");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("DUO_MAX_MEMORY_MIB=lots: expected a positive integer"), std::string::npos) << r.output;
  EXPECT_TRUE(files().empty());
  // Within the caps the same requests render (a 256² frame under the same 64 MiB).
  r = run("render " + cornell + " --backend raster --width 256 --height 256 -o " + at("ok.exr"), "DUO_MAX_MEMORY_MIB=64");
  EXPECT_EQ(r.status, 0) << r.output;
}

// SIGTERM and SIGINT in the middle of a long render: the process ends by the
// signal and leaves nothing in the output directory (no output, no temporary).
TEST_F(Cli, InterruptedRenderLeavesNoFiles) {
  for (int signal : {SIGTERM, SIGINT}) {
    const pid_t pid = start_process({DUORENDER, "render", cornell, "--backend", "pathtrace", "--spp", "100000",
                                     "--width", "64", "--height", "64", "-o", at("pt.exr"), "-o", at("pt.png")});
    ::usleep(1500 * 1000);  // well into the trace (it would take minutes)
    ::kill(pid, signal);
    const int status = wait_for_process(pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << "signal " << signal << ", status " << status;
    EXPECT_TRUE(files().empty()) << "signal " << signal << ": " << (files().empty() ? "" : files().front());
  }
}

TEST_F(Cli, WithoutAGlContextRasterFailsClearlyAndRaytraceStillWorks) {
  // libglvnd with no EGL vendor library: no platform can make a context.
  const std::string no_gl = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json";
  Outcome r = run("render " + cornell + " --backend raster --width 32 --height 32 -o " + at("r.exr"), no_gl);
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("no headless OpenGL 4.5 core context could be made; tried:"), std::string::npos)
      << r.output;
  EXPECT_TRUE(files().empty());
  r = run("render " + cornell + " --backend raytrace --width 32 --height 32 -o " + at("t.exr"), no_gl);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(files(), std::vector<std::string>{"t.exr"});
}

TEST_F(Cli, ComparesPlainRgbImagesToo) {
  // PNGs carry only the beauty: every pixel is compared, and there is no shadow section.
  const std::string small = " --width 48 --height 32";
  ASSERT_EQ(run("render " + cornell + " --backend raytrace" + small + " -o " + at("a.png")).status, 0);
  ASSERT_EQ(run("render " + cornell + " --backend raytrace" + small +
                " --set lights.ceiling.radiance=[8,8,8] -o " + at("b.png")).status, 0);
  Outcome r = run("compare " + at("a.png") + " " + at("b.png") + " --json " + at("c.json") + " --heatmap " +
                  at("flip.png") + " --html " + at("c.html"));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json c = nlohmann::json::parse(std::ifstream(at("c.json")));
  EXPECT_EQ(c["mask"]["pixels_compared"], 48 * 32);
  EXPECT_GT(c["beauty"]["flip"].get<double>(), 0.0);
  EXPECT_FALSE(c.contains("shadow"));
  const Image heatmap = read_image(at("flip.png"));
  EXPECT_EQ(heatmap.width(), 48);
  EXPECT_NE(std::ifstream(at("c.html")).peek(), EOF);

  // --metrics: only what it names, the same value; a heat map needs flip.
  r = run("compare " + at("a.png") + " " + at("b.png") + " --metrics hdrflip --json " + at("h.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json h = nlohmann::json::parse(std::ifstream(at("h.json")));
  EXPECT_EQ(h["beauty"].size(), 1u);
  EXPECT_EQ(h["beauty"]["hdrflip"], c["beauty"]["hdrflip"]);
  r = run("compare " + at("a.png") + " " + at("b.png") + " --metrics hdrflip --heatmap " + at("h.png"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("add flip to --metrics"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(at("h.png")));
  EXPECT_EQ(run("compare " + at("a.png") + " " + at("b.png") + " --metrics ssim,nonsense").status, 2);
  fs::remove(at("h.json"));

  // The folder's report gathers the comparison: one result, so no plot.
  r = run("report " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  EXPECT_EQ(read_text(dir / "report.html").find("<svg class=\"plot\""), std::string::npos);
  EXPECT_EQ(run("report " + at("nowhere")).status, 2);

  // Results against two references are plotted apart, each once it has two
  // points (renders, whose metadata carries their time): a against b and c,
  // b against c and a.
  fs::remove(at("c.json"));
  for (const auto& [name, radiance] : {std::pair{"a", "17,12,4"}, std::pair{"b", "8,8,8"}, std::pair{"c", "4,4,4"}})
    ASSERT_EQ(run("render " + cornell + " --backend raytrace" + small + " --set lights.ceiling.radiance=[" + radiance +
                  "] -o " + at(std::string(name) + ".exr")).status, 0);
  for (const auto& [ref, test, name] : {std::tuple{"a", "b", "ab"}, std::tuple{"a", "c", "ac"}, std::tuple{"b", "c", "bc"},
                                        std::tuple{"b", "a", "ba"}})
    ASSERT_EQ(run(std::string("compare ") + at(std::string(ref) + ".exr") + " " + at(std::string(test) + ".exr") +
                  " --json " + at(std::string(name) + ".json")).status, 0);
  r = run("report " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string html = read_text(dir / "report.html");
  EXPECT_NE(html.find("<h3>Against "), std::string::npos) << "one heading per reference";
  std::size_t plots = 0;
  for (std::size_t at_ = html.find("<svg class=\"plot\""); at_ != std::string::npos; at_ = html.find("<svg class=\"plot\"", at_ + 1))
    ++plots;
  EXPECT_EQ(plots, 2u) << "a's two results and b's two results, each against its own reference";
}

TEST_F(Cli, CompareRejectsMissingAndMismatchedImages) {
  Outcome r = run("compare " + at("nope.exr") + " " + at("nope.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("nope.exr: no such file"), std::string::npos) << r.output;

  ASSERT_EQ(run("render " + cornell + " --backend raytrace --width 32 --height 32 -o " + at("a.exr")).status, 0);
  ASSERT_EQ(run("render " + cornell + " --backend raytrace --width 32 --height 16 -o " + at("b.exr")).status, 0);
  r = run("compare " + at("a.exr") + " " + at("b.exr"));
  EXPECT_EQ(r.status, 3);  // as idiff reports a size mismatch
  EXPECT_NE(r.output.find("differ in size"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace duo
