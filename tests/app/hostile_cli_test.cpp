// The CLI against a hostile tester and a misbehaving machine (issue 21): every
// case once gave a wrong output with exit 0, a hang, an unhelpful message or a
// replaced file; each now ends in one clear error with the right exit code
// (2 bad input, 3 runtime failure) and leaves the good file alone.
#include <fstream>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <nlohmann/json.hpp>

#include "common/util/text_file.h"
#include "tests/app/run_cli.h"

namespace duo {
namespace {

namespace fs = std::filesystem;
using test::Outcome;
using test::run;

class HostileCli : public test::CliTest {
 protected:
  std::string tiny = " --width 16 --height 16 ";
  bool mentions(const Outcome& r, const std::string& text) const { return r.output.find(text) != std::string::npos; }
};

TEST_F(HostileCli, SampleCountsThatOverflowAnIntAreRefused) {
  // aa² × spp = 64 × 2^20 wrapped an int to 0 samples: a black image with exit 0.
  Outcome r = run("render " + cornell + " --backend pathtrace --width 8 --height 8 --spp 1048576 --set aa=8 -o " +
                  at("x.exr"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(mentions(r, "67108864 samples per pixel, above the limit of 1048576")) << r.output;
  EXPECT_FALSE(fs::exists(at("x.exr")));
  r = run("render " + cornell + " --backend pathtrace" + tiny + "--set spp=2000000 -o " + at("x.exr"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(mentions(r, "--set spp=2000000: must be from 1 to 1048576")) << r.output;
}

TEST_F(HostileCli, NumbersThatDoNotFitAreRefusedNotTruncated) {
  Outcome r = run("render " + cornell + " --backend pathtrace" + tiny + "--set spp=1.5 -o " + at("x.exr"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(mentions(r, "--set spp=1.5: expected a whole number")) << r.output;
  r = run("render " + cornell + " --backend raytrace" + tiny + "--set lights.99999999999999999999.radius=1 -o " +
          at("x.exr"));
  EXPECT_EQ(r.status, 2) << r.output;  // was 3: std::stoul threw out_of_range
  EXPECT_TRUE(mentions(r, "index 99999999999999999999 is out of range")) << r.output;
  for (const char* cap : {"-1", "99999999999999999999", "17592186044417"}) {
    r = run("render " + cornell + " --backend raytrace" + tiny + "-o " + at("x.exr"), std::string("DUO_MAX_MEMORY_MIB=") + cap);
    EXPECT_EQ(r.status, 2) << cap << ": " << r.output;  // -1 meant unlimited; 2^44 + 1 MiB shifted to 0
    EXPECT_TRUE(mentions(r, "DUO_MAX_MEMORY_MIB=" + std::string(cap) + ": expected a positive integer")) << r.output;
  }
  EXPECT_FALSE(fs::exists(at("x.exr")));
}

// A full disk, as a file-size limit: writes past it fail with EFBIG (SIGXFSZ ignored).
const std::string kFullDisk = "trap '' XFSZ; ulimit -f 2;";  // 2 blocks of 512 or 1024 bytes

TEST_F(HostileCli, AFullDiskNeverReplacesAGoodFile) {
  const std::string out = " -o " + at("a.png") + " -o " + at("a.exr") + " --json " + at("a.json");
  ASSERT_EQ(run("render " + cornell + " --backend raytrace --width 64 --height 64" + out).status, 0);
  const auto png = fs::file_size(at("a.png")), exr = fs::file_size(at("a.exr"));
  ASSERT_GT(png, 2048u);  // each is larger than the limit
  ASSERT_GT(exr, 2048u);
  for (const char* file : {"a.png", "a.exr"}) {
    const Outcome r = run("render " + cornell + " --backend raytrace --width 64 --height 64 -o " + at(file), kFullDisk);
    EXPECT_EQ(r.status, 3) << file << ": " << r.output;  // the PNG was a 0-byte file with exit 0
    EXPECT_TRUE(mentions(r, at(file) + ": cannot write: File too large")) << r.output;
  }
  EXPECT_EQ(fs::file_size(at("a.png")), png);
  EXPECT_EQ(fs::file_size(at("a.exr")), exr);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST_F(HostileCli, JsonIntoAFullStdoutFails) {
  // stderr to a file, shown after: only stdout is full.
  const Outcome r = run("render " + cornell + " --backend raytrace" + tiny + "-o " + at("a.exr") + " --json - >/dev/full 2>" +
                        at("err") + "; status=$?; cat " + at("err") + "; exit $status");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(mentions(r, "stdout: cannot write: No space left on device")) << r.output;
}

TEST_F(HostileCli, OutputsThatAreNotRegularFilesAreWrittenInPlace) {
  // A FIFO is written through, never swapped for a regular file.
  const std::string fifo = at("json.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Outcome r = run("render " + cornell + " --backend raytrace" + tiny + "-o " + at("a.exr") + " --json " + fifo,
                        "(cat " + fifo + " > " + at("fifo.out") + " &);");
  EXPECT_EQ(r.status, 0) << r.output;
  struct stat s {};
  ASSERT_EQ(::stat(fifo.c_str(), &s), 0);
  EXPECT_TRUE(S_ISFIFO(s.st_mode));
  for (int i = 0; i < 50 && !fs::file_size(at("fifo.out")); ++i) ::usleep(20000);  // cat may still be draining
  EXPECT_EQ(nlohmann::json::parse(read_text(at("fifo.out")))["backend"], "raytrace");
  // A character device stays one: the kernel's "full" device (1:7) takes the
  // write and reports ENOSPC. A node of our own, so that a regression that
  // renames over its target cannot replace the machine's /dev/full.
  const std::string device = at("full");
  if (::mknod(device.c_str(), S_IFCHR | 0600, makedev(1, 7)) != 0) GTEST_SKIP() << "mknod needs root";
  const Outcome full = run("compare " + at("a.exr") + " " + at("a.exr") + " --json " + device);
  EXPECT_EQ(full.status, 3) << full.output;
  EXPECT_TRUE(mentions(full, device + ": cannot write: No space left on device")) << full.output;
  ASSERT_EQ(::stat(device.c_str(), &s), 0);
  EXPECT_TRUE(S_ISCHR(s.st_mode));
}

TEST_F(HostileCli, AnOutputThatIsAnInputIsRefusedBeforeTheWork) {
  const std::string scene = at("scene.json");
  fs::copy_file(cornell, scene);
  const auto size = fs::file_size(scene);
  Outcome r = run("render " + scene + " --backend raytrace" + tiny + "-o " + at("a.exr") + " --json " + scene);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(mentions(r, scene + ": is also an input of this command")) << r.output;
  EXPECT_EQ(fs::file_size(scene), size);
  EXPECT_FALSE(fs::exists(at("a.exr")));
  ASSERT_EQ(run("render " + scene + " --backend raytrace" + tiny + "-o " + at("a.exr")).status, 0);
  const auto exr = fs::file_size(at("a.exr"));
  r = run("compare " + at("a.exr") + " " + at("a.exr") + " --heatmap " + at("a.exr"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(fs::file_size(at("a.exr")), exr);
}

TEST_F(HostileCli, ErrorsGiveTheSystemsReasonNotSuccess) {
  ASSERT_EQ(run("render " + cornell + " --backend raytrace" + tiny + "-o " + at("a.exr")).status, 0);
  // The temporary cannot be made beside /proc/version: the reason is errno's, not a stale "Success".
  const Outcome r = run("compare " + at("a.exr") + " " + at("a.exr") + " --json /proc/version");
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_TRUE(mentions(r, "/proc/version: cannot create .version.tmp")) << r.output;
  EXPECT_FALSE(mentions(r, "Success")) << r.output;
}

TEST_F(HostileCli, AnIgnoredHangupStaysIgnored) {
  // nohup sets SIGHUP to SIG_IGN; the render must survive a hangup and finish (exit 129 before).
  // The hangup comes 1 s in: after start-up (0.3 s), well before the end (about 2.5 s).
  const Outcome r = run("render " + cornell + " --backend pathtrace --width 128 --height 128 --spp 512 -o " + at("a.exr") +
                            " & pid=$!; sleep 1; kill -HUP $pid && echo sent; wait $pid; echo exit=$?",
                        "trap '' HUP;");
  EXPECT_TRUE(mentions(r, "sent")) << "the render ended before the hangup: " << r.output;
  EXPECT_TRUE(mentions(r, "exit=0")) << r.output;
  EXPECT_TRUE(fs::exists(at("a.exr")));
}

TEST_F(HostileCli, ThresholdsTreatInfinityAsANumberAndMisspeltKeysAsUsage) {
  ASSERT_EQ(run("render " + cornell + " --backend raytrace" + tiny + "-o " + at("a.exr")).status, 0);
  // Identical images: PSNR is +inf (null in the file), which is not < 30.
  Outcome r = run("compare " + at("a.exr") + " " + at("a.exr") + " --fail 'beauty.psnr<30' --json " + at("c.json"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(nlohmann::json::parse(read_text(at("c.json")))["beauty"]["psnr"].is_null());
  r = run("compare " + at("a.exr") + " " + at("a.exr") + " --fail 'beauty.psnr>30'");
  EXPECT_EQ(r.status, 1) << r.output;
  r = run("compare " + at("a.exr") + " " + at("a.exr") + " --fail 'beauty.flp>0.05' --json " + at("d.json"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(mentions(r, "beauty.flp is not in this comparison (did you mean 'beauty.flip'?)")) << r.output;
  EXPECT_FALSE(fs::exists(at("d.json")));  // refused before any output
}

TEST_F(HostileCli, TyposAreNamedWithTheNearestName) {
  Outcome r = run("render " + cornell + " --backnd raster -o " + at("a.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(mentions(r, "unknown option --backnd (did you mean '--backend'?)")) << r.output;
  r = run("rendr " + cornell);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(mentions(r, "unknown command 'rendr' (did you mean 'render'?)")) << r.output;
  r = run("render " + cornell + " --backend raster" + tiny + "--set shadow.filtr=pcf -o " + at("a.exr"));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(mentions(r, "unknown setting(s): shadow.filtr (did you mean 'shadow.filter'?)")) << r.output;
  // "-" is a value (stdout), not a flag.
  EXPECT_EQ(run("render " + cornell + " --backend raytrace" + tiny + "--set lights.ceiling.radiance=[1,1,1] -o " +
                at("b.exr") + " --json -").status, 0);
  EXPECT_FALSE(fs::exists(at("a.exr")));
}

TEST_F(HostileCli, MissingOutputFoldersAreMadeOrRefusedBeforeTheRender) {
  const std::string deep = at("new/folder/a.exr");
  Outcome r = run("render " + cornell + " --backend raytrace" + tiny + "-o " + deep);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(deep));
  // A folder that cannot be made (below a file) is refused naming the path given, before rendering.
  std::ofstream(at("file")) << "x";
  r = run("render " + cornell + " --backend raytrace" + tiny + "-o " + at("file/a.exr"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(mentions(r, at("file/a.exr") + ": cannot create its folder")) << r.output;
  EXPECT_FALSE(mentions(r, "raytrace: ")) << r.output;  // no render summary: it never ran
}

}  // namespace
}  // namespace duo
