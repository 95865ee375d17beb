// The bundled scene library through the CLI: `duorender scenes` lists every scene
// with its purpose and tags and reports bad files without stopping, and every
// bundled scene renders with both backends (small, to stay fast).
#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "common/image/image_io.h"
#include "common/scene/scene_loader.h"
#include "tests/app/run_cli.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;

using test::Outcome;
using test::run;

std::vector<fs::path> bundled_scenes() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(DUO_SCENES_DIR))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

class ScenesCommand : public test::TempDirTest {};

TEST_F(ScenesCommand, ListsEveryBundledSceneWithItsPurposeAndTags) {
  const Outcome r = run("scenes");  // no folder: the bundled one
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<fs::path> files = bundled_scenes();
  for (const std::string name : {"cornell-box", "acne-grazing", "ao-crevices", "mirror-room", "contact", "thin-wall",
                                 "far-from-origin", "coplanar", "wires", "sky-sunset"})
    EXPECT_NE(std::find(files.begin(), files.end(), fs::path(DUO_SCENES_DIR) / (name + ".json")), files.end()) << name;
  for (const fs::path& file : files) {
    const Scene scene = load_scene(file);
    EXPECT_FALSE(scene.purpose.empty()) << file << ": every bundled scene states its purpose";
    EXPECT_FALSE(scene.exercises.empty()) << file;
    EXPECT_NE(r.output.find(file.stem().string() + "  (" + file.filename().string() + ")"), std::string::npos) << file;
    EXPECT_NE(r.output.find("  purpose: " + scene.purpose + "\n"), std::string::npos) << file;
    for (const std::string& tag : scene.exercises) EXPECT_NE(r.output.find(tag), std::string::npos) << file << " " << tag;
  }
}

TEST_F(ScenesCommand, ReportsABadFileByNameAndKeepsListing) {
  fs::copy_file(fs::path(DUO_SCENES_DIR) / "contact.json", dir / "b-good.json");
  std::ofstream(dir / "a-bad.json") << R"({"format": "duorender-scene", "version": 1, "camera": {"position": [0,0,0]}})";
  std::ofstream(dir / "c-notjson.json") << "{ not json";
  std::ofstream(dir / "notes.txt") << "not a scene, not listed";
  const Outcome r = run("scenes " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "a-bad.json").string() + ": /camera/look_at: missing field"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find((dir / "c-notjson.json").string() + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("b-good  (b-good.json)\n  purpose: Peter-panning"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 of 3 scene files"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("notes"), std::string::npos) << r.output;
}

TEST_F(ScenesCommand, AMissingOrEmptyFolderExitsTwo) {
  Outcome r = run("scenes " + (dir / "nowhere").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("nowhere: not a directory"), std::string::npos) << r.output;
  r = run("scenes " + dir.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no scene files"), std::string::npos) << r.output;
}

// Every bundled scene, each backend, 64 x 48: it renders, the beauty is finite and
// not black, and both backends see geometry in (almost) the same pixels, so the
// two cameras and scene setups agree.
class BundledSceneRenders : public test::TempDirTest, public ::testing::WithParamInterface<fs::path> {};

TEST_P(BundledSceneRenders, WithBothBackends) {
  const fs::path scene = GetParam();
  std::vector<Image> images;
  for (const std::string backend : {"raytrace", "raster"}) {
    const fs::path out = dir / (backend + ".exr");
    const Outcome r = run("render " + scene.string() + " --backend " + backend +
                          " --set camera.width=64 --set camera.height=48 -o " + out.string());
    ASSERT_EQ(r.status, 0) << backend << ": " << r.output;
    images.push_back(read_image(out));
    const Image& img = images.back();
    ASSERT_EQ(img.width(), 64);
    ASSERT_EQ(img.height(), 48);
    const int R = img.channel("R");
    double sum = 0.0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x)
        for (int c = R; c < R + 3; ++c) {
          ASSERT_TRUE(std::isfinite(img.at(x, y, c))) << backend << " at " << x << "," << y;
          sum += img.at(x, y, c);
        }
    EXPECT_GT(sum / (64 * 48 * 3), 0.01) << backend << ": the image is (nearly) black";
  }
  const int ia = images[0].channel("objectid"), ib = images[1].channel("objectid");
  int same_coverage = 0, covered = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool a = images[0].at(x, y, ia) != 0, b = images[1].at(x, y, ib) != 0;
      same_coverage += a == b;
      covered += a;
    }
  EXPECT_GT(covered, 64 * 48 / 4) << "the camera should mostly see the scene";
  EXPECT_GE(same_coverage, 64 * 48 * 95 / 100) << "raster and ray tracer disagree on where the scene is";
}

INSTANTIATE_TEST_SUITE_P(Bundled, BundledSceneRenders, ::testing::ValuesIn(bundled_scenes()),
                         [](const ::testing::TestParamInfo<fs::path>& info) {
                           std::string name = info.param.stem().string();
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace duo
