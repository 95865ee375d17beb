// The animated PNG against the APNG chunk rules it must follow (PNG third
// edition §11.3.6): one acTL before the data, an fcTL per frame, sequence
// numbers 0, 1, 2, … over fcTL and fdAT, valid CRCs; frame 0 is the default
// image, and each later frame's fdAT data, put back into a PNG of its own,
// decodes to that frame.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <zlib.h>

#include "common/report/animated_png.h"
#include "common/report/png_codec.h"
#include "common/report/base64.h"
#include "common/util/error.h"
#include "tests/support/chromium.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

Rgb8Image solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Rgb8Image image{w, h, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h) * 3)};
  for (std::size_t p = 0; p < image.rgb.size(); p += 3) image.rgb[p] = r, image.rgb[p + 1] = g, image.rgb[p + 2] = b;
  image.pixel(w - 1, h - 1)[0] = std::uint8_t(255 - r);  // not quite solid: a frame has structure
  return image;
}

std::uint32_t be32(const Bytes& b, std::size_t at) {
  return std::uint32_t(b[at]) << 24 | std::uint32_t(b[at + 1]) << 16 | std::uint32_t(b[at + 2]) << 8 | b[at + 3];
}

struct Chunk {
  std::string type;
  Bytes data;
  bool crc_ok;
};

std::vector<Chunk> chunks(const Bytes& png) {
  std::vector<Chunk> out;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t n = be32(png, at);
    const uLong crc = crc32(crc32(0L, Z_NULL, 0), &png[at + 4], uInt(n + 4));
    out.push_back({std::string(png.begin() + long(at) + 4, png.begin() + long(at) + 8),
                   Bytes(png.begin() + long(at) + 8, png.begin() + long(at + 8 + n)), crc == be32(png, at + 8 + n)});
    at += 12 + n;
  }
  return out;
}

void put_chunk(Bytes& out, const std::string& type, const Bytes& data) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(std::uint8_t(data.size() >> s));
  const std::size_t from = out.size();
  out.insert(out.end(), type.begin(), type.end());
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), &out[from], uInt(out.size() - from));
  for (int s = 24; s >= 0; s -= 8) out.push_back(std::uint8_t(crc >> s));
}

TEST(AnimatedPng, FollowsTheChunkRulesAndEachFrameDecodesToItself) {
  const std::vector<Rgb8Image> frames = {solid(5, 4, 200, 10, 10), solid(5, 4, 10, 200, 10), solid(5, 4, 10, 10, 200)};
  const Bytes apng = encode_animated_png(frames, 24.0);
  ASSERT_GT(apng.size(), 8u);
  EXPECT_EQ(Bytes(apng.begin(), apng.begin() + 8), (Bytes{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}));
  const std::vector<Chunk> all = chunks(apng);
  ASSERT_GE(all.size(), 3u);
  EXPECT_EQ(all.front().type, "IHDR");
  EXPECT_EQ(all.back().type, "IEND");
  int actl = 0, fctl = 0, idat_before_actl = 0;
  std::uint32_t next_sequence = 0;
  std::vector<Bytes> frame_data(frames.size());
  for (const Chunk& c : all) {
    EXPECT_TRUE(c.crc_ok) << c.type;
    if (c.type == "acTL") {
      ++actl;
      EXPECT_EQ(be32(c.data, 0), 3u) << "num_frames";
      EXPECT_EQ(be32(c.data, 4), 0u) << "num_plays: forever";
    } else if (c.type == "IDAT" && actl == 0) {
      ++idat_before_actl;
    }
    if (c.type == "fcTL" || c.type == "fdAT") {
      EXPECT_EQ(be32(c.data, 0), next_sequence++) << c.type;
    }
    if (c.type == "fcTL") {
      ++fctl;
      EXPECT_EQ(be32(c.data, 4), 5u);
      EXPECT_EQ(be32(c.data, 8), 4u);
      EXPECT_EQ((std::uint32_t(c.data[20]) << 8 | c.data[21]), 1u) << "delay 1/24 s";
      EXPECT_EQ((std::uint32_t(c.data[22]) << 8 | c.data[23]), 24u);
    }
    if (c.type == "IDAT") frame_data[0].insert(frame_data[0].end(), c.data.begin(), c.data.end());
    if (c.type == "fdAT") frame_data[std::size_t(fctl - 1)].insert(frame_data[std::size_t(fctl - 1)].end(), c.data.begin() + 4, c.data.end());
  }
  EXPECT_EQ(actl, 1);
  EXPECT_EQ(idat_before_actl, 0);
  EXPECT_EQ(fctl, 3);
  EXPECT_EQ(decode_png(apng).rgb, frames[0].rgb) << "frame 0 is the default image";
  for (std::size_t i = 1; i < frames.size(); ++i) {
    Bytes alone(apng.begin(), apng.begin() + 8);
    put_chunk(alone, "IHDR", all.front().data);
    put_chunk(alone, "IDAT", frame_data[i]);
    put_chunk(alone, "IEND", {});
    EXPECT_EQ(decode_png(alone).rgb, frames[i].rgb) << "frame " << i;
  }
}

class AnimatedPngInChromium : public test::TempDirTest {};

// An independent decoder: Chromium's (WebCodecs ImageDecoder) must see every
// frame, animated, each with its pixels and its 1/fps duration. A frame's
// signature is the sum of red over every 97th pixel, computed alike here.
TEST_F(AnimatedPngInChromium, DecodesEveryFrameWithItsPixelsAndDuration) {
  const fs::path chromium = test::find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "no chromium (scripts/install-deps installs it)";
  std::vector<Rgb8Image> frames;
  std::string expected;
  for (int f = 0; f < 3; ++f) {
    Rgb8Image image = solid(40, 30, std::uint8_t(60 * f + 20), 90, 200);
    for (int x = 0; x < 40; ++x) image.pixel(x, (10 * f) % 30)[0] = 255;  // a bright line that moves
    long sum = 0;
    for (std::size_t p = 0; p < std::size_t(40 * 30); p += 97) sum += image.rgb[p * 3];
    expected += (f ? "," : "") + std::to_string(sum) + "@250000";
    frames.push_back(std::move(image));
  }
  const Bytes apng = encode_animated_png(frames, 4.0);
  const std::string page = R"(<html><body><script>
(async () => { try {
  const bytes = Uint8Array.from(atob(")" + base64_encode(apng) + R"("), c => c.charCodeAt(0));
  const decoder = new ImageDecoder({data: bytes, type: "image/png"});
  await decoder.tracks.ready;
  const track = decoder.tracks.selectedTrack;
  const sums = [];
  for (let f = 0; f < track.frameCount; ++f) {
    const {image} = await decoder.decode({frameIndex: f});
    const canvas = new OffscreenCanvas(image.displayWidth, image.displayHeight);
    const g = canvas.getContext("2d");
    g.drawImage(image, 0, 0);
    const px = g.getImageData(0, 0, canvas.width, canvas.height).data;
    let sum = 0;
    for (let k = 0; k < px.length; k += 4 * 97) sum += px[k];
    sums.push(sum + "@" + image.duration);
  }
  document.body.setAttribute("data-decoded", track.frameCount + " " + track.animated + " " + sums.join(","));
} catch (e) { document.body.setAttribute("data-decoded", "error " + e); } })();
</script></body></html>)";
  std::ofstream(dir / "apng.html") << page;
  // The decoder works off the page's thread, which virtual time does not wait
  // for: on a loaded machine the DOM can be dumped before it answers, so a
  // dump without the answer is taken again (a wrong answer is not).
  std::string dom;
  for (int attempt = 0; attempt < 5 && dom.find("data-decoded=") == std::string::npos; ++attempt)
    dom = test::dump_dom_in_chromium(chromium, dir / "apng.html");
  EXPECT_NE(dom.find("data-decoded=\"3 true " + expected + "\""), std::string::npos) << dom.substr(0, 300);
}

TEST(AnimatedPng, AFractionalRateIsInMilliseconds) {
  const Bytes apng = encode_animated_png({solid(2, 3, 1, 2, 3), solid(2, 3, 4, 5, 6)}, 7.5);
  for (const Chunk& c : chunks(apng))
    if (c.type == "fcTL") {
      EXPECT_EQ((std::uint32_t(c.data[20]) << 8 | c.data[21]), 133u);
      EXPECT_EQ((std::uint32_t(c.data[22]) << 8 | c.data[23]), 1000u);
    }
}

TEST(AnimatedPng, RefusesNoFramesFramesOfTwoSizesAndABadRate) {
  EXPECT_THROW(encode_animated_png({}, 24.0), InputError);
  EXPECT_THROW(encode_animated_png({solid(2, 2, 0, 0, 0), solid(3, 2, 0, 0, 0)}, 24.0), InputError);
  EXPECT_THROW(encode_animated_png({solid(2, 2, 0, 0, 0)}, 0.0), InputError);
  EXPECT_THROW(encode_animated_png({solid(2, 2, 0, 0, 0)}, std::nan("")), InputError);
}

}  // namespace
}  // namespace duo
