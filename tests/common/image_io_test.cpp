// Image I/O: EXR keeps every named channel and the metadata bit-exactly; PNG gets
// the documented tone map; failures are clear and leave nothing behind.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <set>

#include <OpenImageIO/imageio.h>

#include "common/image/image_io.h"
#include "common/util/error.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;

class ImageFiles : public test::TempDirTest {
 protected:
  std::size_t files_in_dir() const { return std::size_t(std::distance(fs::directory_iterator(dir), {})); }
};

Image test_image() {
  Image img(7, 5, {"R", "G", "B", "depth", "normal.X", "objectid", "visibility.sun"});
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      for (int c = 0; c < img.channel_count(); ++c) img.at(x, y, c) = 0.1f * x - 0.37f * y + 1.01f * c + 1e-7f;
  img.metadata["backend"] = "raytrace";
  return img;
}

TEST_F(ImageFiles, ExrRoundTripKeepsChannelsValuesAndMetadata) {
  const Image img = test_image();
  write_image(img, dir / "a.exr");
  const Image back = read_image(dir / "a.exr");
  ASSERT_EQ(back.width(), 7);
  ASSERT_EQ(back.height(), 5);
  // OpenEXR stores channels sorted by name, so compare name by name: every
  // layer.channel name survives, and values are lossless 32-bit floats.
  ASSERT_EQ(back.channel_count(), img.channel_count());
  for (int c = 0; c < img.channel_count(); ++c) {
    const int cb = back.find_channel(img.channels()[c]);
    ASSERT_GE(cb, 0) << img.channels()[c];
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) EXPECT_EQ(back.at(x, y, cb), img.at(x, y, c));
  }
  EXPECT_EQ(back.metadata.at("backend"), "raytrace");
  EXPECT_EQ(files_in_dir(), 1u);  // no temporary left behind
}

// Layers as Blender's compositor, Nuke and tev group an EXR's channels: the
// text before the last dot is the layer, the rest its channel, shown only for
// component names. Read through OpenImageIO's own channel list, every AOV is a
// layer of such channels, the beauty is R, G, B, A, and A is the alpha channel.
TEST_F(ImageFiles, ExrChannelsAreLayersOtherToolsShow) {
  Image img(3, 2, {"R", "G", "B", "A", "depth", "normal.X", "normal.Y", "normal.Z", "objectid", "variance",
                   "visibility.key", "visibility.V"});
  write_image(img, dir / "a.exr");
  auto in = OIIO::ImageInput::open((dir / "a.exr").string());
  ASSERT_TRUE(in);
  std::map<std::string, std::set<std::string>> layers;
  for (const std::string& name : in->spec().channelnames) {
    const auto dot = name.rfind('.');
    layers[dot == std::string::npos ? "" : name.substr(0, dot)].insert(dot == std::string::npos ? name : name.substr(dot + 1));
  }
  const std::set<std::string> components = {"R", "G", "B", "A", "X", "Y", "Z", "V"};
  for (const auto& [layer, channels] : layers)
    for (const std::string& c : channels) EXPECT_TRUE(components.count(c)) << layer << "." << c;
  EXPECT_EQ(layers[""], (std::set<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(layers["depth"], std::set<std::string>{"Z"});
  for (const char* single : {"objectid", "variance", "visibility.key", "visibility.V"})
    EXPECT_EQ(layers[single], std::set<std::string>{"V"}) << single;
  EXPECT_EQ(in->spec().channelnames[std::size_t(in->spec().alpha_channel)], "A");
  // duorender reads its own names back.
  const Image back = read_image(dir / "a.exr");
  for (const std::string& name : img.channels()) EXPECT_GE(back.find_channel(name), 0) << name;
  EXPECT_EQ(back.channel_count(), img.channel_count());
  EXPECT_EQ(back.metadata.count("exr_layers"), 0u);
}

// Files written before the layer names (no duorender:exr_layers) read by their names as they are.
TEST_F(ImageFiles, ExrWithTheOldNamesReadsAsBefore) {
  OIIO::ImageSpec spec(2, 2, 5, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "objectid", "visibility.sun"};
  const std::vector<float> pixels(20, 0.5f);
  auto out = OIIO::ImageOutput::create("exr");
  ASSERT_TRUE(out->open((dir / "old.exr").string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
  out->close();
  const Image back = read_image(dir / "old.exr");
  for (const char* name : {"R", "objectid", "visibility.sun"}) EXPECT_GE(back.find_channel(name), 0) << name;
}

TEST_F(ImageFiles, PngIsTheToneMappedBeautyAndReadsBackLinear) {
  Image img(2, 1, {"R", "G", "B"});
  img.pixel(0, 0)[0] = 0.5f;   // sRGB(0.5) = 0.7354 → 188
  img.pixel(0, 0)[1] = 2.0f;   // clamped → 255
  img.pixel(0, 0)[2] = -1.0f;  // clamped → 0
  img.pixel(1, 0)[0] = 0.002f; // linear segment: 12.92 · 0.002 = 0.0258 → 7
  write_image(img, dir / "a.png");
  // Reading decodes sRGB, so the values are the linear values of the stored bytes.
  const Image back = read_image(dir / "a.png");
  ASSERT_EQ(back.channel_count(), 3);
  EXPECT_NEAR(back.at(0, 0, 0), srgb_to_linear(188.0f / 255.0f), 1e-6f);
  EXPECT_NEAR(back.at(0, 0, 1), 1.0f, 1e-6f);
  EXPECT_NEAR(back.at(0, 0, 2), 0.0f, 1e-6f);
  EXPECT_NEAR(back.at(1, 0, 0), srgb_to_linear(7.0f / 255.0f), 1e-6f);
  EXPECT_NEAR(back.at(0, 0, 0), 0.5f, 0.003f);  // within half an 8-bit step of the original
}

TEST_F(ImageFiles, ToneMapIsTheSrgbTransferFunction) {
  EXPECT_FLOAT_EQ(tonemap_srgb(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(tonemap_srgb(1.0f), 1.0f);
  EXPECT_NEAR(tonemap_srgb(0.18f), 0.46135f, 1e-4f);
  EXPECT_FLOAT_EQ(tonemap_srgb(std::nanf("")), 0.0f);
  for (float v : {0.001f, 0.02f, 0.18f, 0.5f, 0.9f}) EXPECT_NEAR(srgb_to_linear(tonemap_srgb(v)), v, 1e-6f);
}

TEST_F(ImageFiles, UnreadableInputsAreInputErrorsNamingTheFile) {
  try {
    read_image(dir / "missing.exr");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.exr: no such file"), std::string::npos);
  }
  std::ofstream(dir / "garbage.exr") << "this is not an image";
  try {
    read_image(dir / "garbage.exr");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.exr: cannot read image"), std::string::npos);
  }
  EXPECT_THROW(read_image(dir), InputError);
}

TEST_F(ImageFiles, FailedWriteLeavesNothingBehind) {
  EXPECT_THROW(write_image(test_image(), dir / "no" / "such" / "dir.exr"), RuntimeFailure);
  EXPECT_THROW(write_image(test_image(), dir / "a.tiff"), InputError);
  EXPECT_EQ(files_in_dir(), 0u);
}

}  // namespace
}  // namespace duo
