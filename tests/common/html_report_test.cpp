// The HTML report: its pieces (base64, magma, the Pareto front, number
// formatting), the page's safety (escaping, nothing fetched) and its content
// (embedded PNGs decode to the pixels put in), and a real browser loading it.
// The page and the browser's screenshot go to $DUO_TEST_OUTPUT when it is set.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <unistd.h>

#include "common/image/image_io.h"
#include "common/report/animated_png.h"
#include "common/report/base64.h"
#include "common/report/colormap.h"
#include "common/report/html_report.h"
#include "common/report/json_tables.h"
#include "common/report/pareto.h"
#include "common/report/png_codec.h"
#include "common/report/svg_plot.h"
#include "common/util/error.h"
#include "tests/support/chromium.h"

namespace duo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::console_lines;
using test::find_chromium;
using test::load_in_chromium;

const char* const kEvil = "<script>alert(1)</script>";

std::vector<std::uint8_t> bytes(std::string_view s) { return {s.begin(), s.end()}; }
std::string text(const std::vector<std::uint8_t>& b) { return {b.begin(), b.end()}; }

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

TEST(Base64, Rfc4648TestVectors) {
  // RFC 4648 §10.
  const std::pair<const char*, const char*> vectors[] = {{"", ""},         {"f", "Zg=="},         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},  {"foob", "Zm9vYg=="},  {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    EXPECT_EQ(base64_encode(bytes(plain)), encoded) << plain;
    EXPECT_EQ(text(base64_decode(encoded)), plain) << encoded;
  }
}

TEST(Base64, EveryByteValueRoundTripsAndBadInputIsRejected) {
  std::vector<std::uint8_t> all(256);
  for (int i = 0; i < 256; ++i) all[std::size_t(i)] = std::uint8_t(i);
  for (std::size_t n : {254u, 255u, 256u}) {
    const std::vector<std::uint8_t> part(all.begin(), all.begin() + std::ptrdiff_t(n));
    EXPECT_EQ(base64_decode(base64_encode(part)), part) << n << " bytes";
  }
  EXPECT_EQ(base64_encode(std::vector<std::uint8_t>{0xfb, 0xff}), "+/8=");  // the last two alphabet characters
  for (const char* bad : {"Zg=", "Zg=a", "Z===", "Zm9v!A==", "=AAA", "Zg==Zg=="})
    EXPECT_THROW(base64_decode(bad), InputError) << bad;
}

double luminance(const Rgb8& c) {
  auto linear = [](std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(c[0]) + 0.7152 * linear(c[1]) + 0.0722 * linear(c[2]);
}

TEST(Magma, EndpointsAndMonotoneLuminance) {
  const auto& table = magma_table();
  // magma(0) is #000004 and magma(1) is #fcfdbf exactly: the table passes through its stops.
  EXPECT_EQ(table.front(), (Rgb8{0, 0, 4}));
  EXPECT_EQ(table.back(), (Rgb8{252, 253, 191}));
  // Its midpoint is a magenta-red: red well above green, blue between them (#b73779).
  // ±3: the table interpolates ten stops linearly, and entry 128 is magma(128/255), just past 0.5.
  EXPECT_NEAR(table[128][0], 183, 3);
  EXPECT_NEAR(table[128][1], 55, 3);
  EXPECT_NEAR(table[128][2], 121, 3);
  // A heat map must read darker = smaller everywhere: luminance never decreases.
  for (std::size_t i = 1; i < table.size(); ++i) EXPECT_GE(luminance(table[i]), luminance(table[i - 1])) << i;
  EXPECT_EQ(magma(-1.0f), table.front());
  EXPECT_EQ(magma(NAN), table.front());
  EXPECT_EQ(magma(7.0f), table.back());
  EXPECT_EQ(magma(0.5f), table[128]);
}

TEST(Pareto, FrontOfAHandMadeSet) {
  const std::vector<SpeedErrorPoint> points = {
      {"slow and bad", "hard", 9.0, 4.0},   // 0: beaten by 3 (faster, less error)
      {"fastest", "hard", 1.0, 10.0},       // 1: front: nothing is faster
      {"mid", "pcf", 3.0, 5.0},             // 2: front
      {"best", "pcss", 6.0, 1.0},           // 3: front
      {"tie, worse", "pcss", 6.0, 2.0},     // 4: as fast as 3, more error
      {"as good, slower", "vsm", 8.0, 1.0}, // 5: equal error is no improvement
      {"broken", "vsm", NAN, 0.1},          // 6: ignored
      {"barely better", "pcf", 2.0, 9.99},  // 7: front: beats 1 by a hair
  };
  EXPECT_EQ(pareto_front(points), (std::vector<std::size_t>{1, 7, 2, 3}));
  EXPECT_TRUE(pareto_front({}).empty());
  // Of two identical points the first listed is kept.
  EXPECT_EQ(pareto_front({{"a", "", 1, 1}, {"b", "", 1, 1}}), (std::vector<std::size_t>{0}));
}

TEST(HtmlReport, NumbersAreFormattedForReading) {
  EXPECT_EQ(format_number(json(0.25)), "0.25");
  EXPECT_EQ(format_number(json(0.123456)), "0.1235");      // 4 significant digits
  EXPECT_EQ(format_number(json(31.4159)), "31.42");
  EXPECT_EQ(format_number(json(12345.6)), "12346");
  EXPECT_EQ(format_number(json(0.0)), "0");
  EXPECT_EQ(format_number(json(0.0000123)), "1.230e-05");  // tiny rates stay readable
  EXPECT_EQ(format_number(json(2.5e7)), "2.500e+07");
  EXPECT_EQ(format_number(json(1234567)), "1\u202f234\u202f567");  // integers in full, grouped
  EXPECT_EQ(format_number(json(-1234)), "-1\u202f234");
  EXPECT_EQ(format_number(json(999)), "999");
}

// A small synthetic "scene": a shaded ball over a floor with its shadow. The
// raster version has acne stripes on the lit floor and a shadow shifted away
// from the ball (a light leak at the contact), as a biased shadow map would.
struct Synthetic {
  static constexpr int kW = 160, kH = 100;
  Image reference{kW, kH, {"R", "G", "B"}}, raster{kW, kH, {"R", "G", "B"}};
  std::vector<std::uint8_t> classes = std::vector<std::uint8_t>(kW * kH, 0);
  std::vector<float> abs_error = std::vector<float>(kW * kH, 0.0f);

  static bool in_shadow(float x, float y, float shift) {
    const float dx = (x - (0.6f + shift) * kW) / (0.2f * kW), dy = (y - 0.8f * kH) / (0.08f * kH);
    return dx * dx + dy * dy < 1.0f;
  }
  static std::array<float, 3> shade(int x, int y, bool lit) {
    const float cx = 0.45f * kW, cy = 0.48f * kH, r = 0.26f * kH;
    const float dx = (x - cx) / r, dy = (y - cy) / r;
    if (dx * dx + dy * dy < 1.0f) {  // the ball: Lambert under a light from the upper left
      const float nz = std::sqrt(1.0f - dx * dx - dy * dy);
      const float ndotl = std::max(0.0f, -0.5f * dx - 0.6f * dy + 0.62f * nz);
      return {0.8f * ndotl + 0.03f, 0.25f * ndotl + 0.02f, 0.15f * ndotl + 0.02f};
    }
    if (y < 0.6f * kH) return {0.25f, 0.35f, 0.6f - 0.3f * y / kH};  // sky
    const float k = lit ? 0.7f : 0.12f;
    const bool check = ((x / 10) + (y / 10)) % 2 == 0;
    return {k * (check ? 0.9f : 0.6f), k * (check ? 0.9f : 0.6f), k * (check ? 0.85f : 0.55f)};
  }

  Synthetic() {
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const bool floor = y >= 0.6f * kH;
        const bool ref_lit = !in_shadow(float(x), float(y), 0.0f);
        const bool acne = floor && ref_lit && (x + 3 * y) % 9 < 2 && x > kW / 8;
        const bool raster_lit = !in_shadow(float(x), float(y), 0.06f) && !acne;
        const std::array<float, 3> a = shade(x, y, ref_lit), b = shade(x, y, raster_lit);
        const std::size_t i = std::size_t(y) * kW + std::size_t(x);
        for (int c = 0; c < 3; ++c) {
          reference.at(x, y, c) = a[std::size_t(c)];
          raster.at(x, y, c) = b[std::size_t(c)];
          abs_error[i] = std::max(abs_error[i], std::abs(a[std::size_t(c)] - b[std::size_t(c)]));
        }
        if (floor && ref_lit != raster_lit) classes[i] = ref_lit ? 1 : 2;
      }
  }

  ReportPage page() const {
    ReportPage p;
    p.title = "cornell_box: raster against ray traced";
    p.reference = {"ray traced (Embree)", &reference};
    p.test = {"raster (OpenGL)", &raster};
    p.heatmaps.push_back({"absolute error (max over R, G, B)", abs_error, kW, kH, 0.6f});
    std::vector<float> flip(abs_error.size());
    for (std::size_t i = 0; i < flip.size(); ++i) flip[i] = std::min(1.0f, 1.4f * abs_error[i]);
    p.heatmaps.push_back({"FLIP", flip, kW, kH, 1.0f});
    p.overlays.push_back({"shadow artefacts: sun", &reference, classes});
    p.comparison = {
        {"width", kW},
        {"height", kH},
        {"objectid_agreement", 0.99875},
        {"beauty", {{"rmse", 0.0412}, {"psnr", 27.7}, {"mae", 0.0123}, {"ssim", 0.9321}, {"flip", 0.0456}}},
        {"shadow",
         {{"sun",
           {{"acne_rate", 0.0213},
            {"leak_rate", 0.00042},
            {"boundary_mean_px", 1.75},
            {"by_ndotl", json::array({{{"ndotl_min", 0.0}, {"ndotl_max", 0.1}, {"pixels", 120},
                                       {"acne_rate", 0.21}, {"leak_rate", 0.0}},
                                      {{"ndotl_min", 0.1}, {"ndotl_max", 0.2}, {"pixels", 340},
                                       {"acne_rate", 0.05}, {"leak_rate", 0.001}}})},
            {"by_boundary_distance", json::array({{{"distance_min_px", 0}, {"distance_max_px", 1}, {"pixels", 80},
                                                   {"acne_rate", 0.3}, {"leak_rate", 0.2}}})}}},
          {"lamp", {{"acne_rate", 0.0}, {"leak_rate", 0.0031}, {"boundary_mean_px", 0.5}}}}},
        {"mask", {{"spec", "all"}, {"pixels_compared", 15800}, {"pixels_excluded", 200}}},
        {"definitions", {{"beauty.mae", "mean over pixels and R, G, B of |test - reference|"}}},
        {"reference", {{"backend", "raytrace"}, {"device", "cpu"}, {"total_ms", "812.5"}, {"scene", "cornell_box"}}},
        {"test", {{"backend", "raster"}, {"device", "llvmpipe"}, {"total_ms", "14.2"}, {"scene", "cornell_box"},
                  {"passes_ms", {{"gbuffer", 2.1}, {"shadow", 3.4}}}}}};
    p.speed_vs_error = {{"hard 1024", "hard", 4.1, 0.081},   {"hard 2048", "hard", 6.3, 0.064},
                        {"pcf 3x3", "pcf", 7.5, 0.052},      {"pcf 5x5", "pcf", 11.8, 0.047},
                        {"pcss", "pcss", 19.4, 0.031},       {"vsm", "vsm", 9.0, 0.071},
                        {"pcf 7x7", "pcf", 24.0, 0.049},     {"ray traced", "embree", 812.5, 0.0012}};
    p.error_metric = "beauty.flip";
    p.definitions = {{"beauty.flip", "mean FLIP error over the pixels compared; 0 is identical, 1 the largest"},
                     {"acne_rate", "fraction of pixels lit in the reference that the raster image shadows"},
                     {"leak_rate", "fraction of pixels shadowed in the reference that the raster image lights"}};
    return p;
  }
};

// Every data: URI's PNG, in page order.
std::vector<Rgb8Image> embedded_pngs(const std::string& html) {
  const std::string prefix = "src=\"data:image/png;base64,";
  std::vector<Rgb8Image> out;
  for (std::size_t at = html.find(prefix); at != std::string::npos; at = html.find(prefix, at + 1)) {
    const std::size_t begin = at + prefix.size(), end = html.find('"', begin);
    out.push_back(decode_png(base64_decode(std::string_view(html).substr(begin, end - begin))));
  }
  return out;
}

TEST(HtmlReport, EscapesEveryUserString) {
  const Synthetic s;
  ReportPage p = s.page();
  p.title = kEvil;
  p.comparison["reference"]["scene"] = kEvil;
  p.comparison["shadow"][kEvil] = {{"acne_rate", 0.5}, {kEvil, kEvil}};
  p.comparison[kEvil] = kEvil;
  p.reference.title = kEvil;
  p.heatmaps[0].title = kEvil;
  p.overlays[0].title = kEvil;
  p.speed_vs_error[0].label = kEvil;
  p.speed_vs_error[1].family = kEvil;
  p.error_metric = kEvil;
  p.definitions.push_back({kEvil, kEvil});
  const std::string html = html_report(p);
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_EQ(html.find("</script>\"<"), std::string::npos);
  EXPECT_EQ(count(html, "<script"), 1u);  // the page's own script, and only it
  EXPECT_GT(count(html, "&lt;script&gt;alert(1)&lt;/script&gt;"), 10u);
}

TEST(HtmlReport, IsSelfContained) {
  const Synthetic s;
  const std::string html = html_report(s.page());
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  // Every src is embedded data and every link stays on the page.
  for (std::size_t at = html.find("src=\""); at != std::string::npos; at = html.find("src=\"", at + 1))
    EXPECT_EQ(html.compare(at, 27, "src=\"data:image/png;base64,"), 0) << html.substr(at, 60);
  for (std::size_t at = html.find("href=\""); at != std::string::npos; at = html.find("href=\"", at + 1))
    EXPECT_EQ(html.compare(at, 7, "href=\"#"), 0) << html.substr(at, 60);
  EXPECT_NE(html.find("Content-Security-Policy\" content=\"default-src 'none'"), std::string::npos);
}

TEST(HtmlReport, EmbeddedPngsDecodeToThePixelsPutIn) {
  Image flat(6, 4, {"R", "G", "B"}), other(6, 4, {"R", "G", "B"});
  for (float& v : flat.data()) v = 0.5f;  // sRGB(0.5) = 0.7354 → 188
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x)
      for (float& v : other.pixel(x, y)) v = x == 0 ? 1.0f : 0.0f;  // white first column, black elsewhere
  ReportPage p;
  p.title = "pixels";
  p.test = {"test", &other};
  p.reference = {"reference", &flat};
  p.heatmaps.push_back({"error", {0.0f, 0.25f, 0.5f, 1.0f, 2.0f, NAN}, 3, 2, 1.0f});
  p.overlays.push_back({"artefacts", &flat, std::vector<std::uint8_t>(24, 0)});
  p.overlays[0].classes[1] = 1;  // acne at (1, 0)
  p.overlays[0].classes[6] = 2;  // leak at (0, 1)
  const std::vector<Rgb8Image> pngs = embedded_pngs(html_report(p));
  ASSERT_EQ(pngs.size(), 4u);  // test, reference, heat map, overlay: each image once
  ASSERT_EQ(pngs[0].width, 6);
  ASSERT_EQ(pngs[0].height, 4);
  EXPECT_EQ(pngs[0].pixel(0, 3)[1], 255);
  EXPECT_EQ(pngs[0].pixel(5, 0)[1], 0);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(pngs[1].pixel(3, 2)[c], 188);
  ASSERT_EQ(pngs[2].width, 3);
  ASSERT_EQ(pngs[2].height, 2);
  const float expected[] = {0.0f, 0.25f, 0.5f, 1.0f, 1.0f, 0.0f};  // clamped at max; NaN shows as 0
  for (int i = 0; i < 6; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(pngs[2].pixel(i % 3, i / 3)[c], magma(expected[i])[std::size_t(c)]) << i;
  ASSERT_EQ(pngs[3].width, 6);
  // The backdrop is the base's grey, dimmed; the classes are pure colours.
  EXPECT_EQ(pngs[3].pixel(0, 0)[0], std::lround(0.4 * 188));
  EXPECT_GT(pngs[3].pixel(1, 0)[0], 200);  // acne: red
  EXPECT_LT(pngs[3].pixel(1, 0)[2], 128);
  EXPECT_GT(pngs[3].pixel(0, 1)[2], 200);  // leak: cyan
  EXPECT_LT(pngs[3].pixel(0, 1)[0], 128);
}

TEST(HtmlReport, RejectsMapsOfTheWrongSize) {
  const Synthetic s;
  ReportPage p = s.page();
  p.heatmaps[0].values.pop_back();
  EXPECT_THROW(html_report(p), InputError);
  p = s.page();
  p.overlays[0].classes.push_back(0);
  EXPECT_THROW(html_report(p), InputError);
}

TEST(HtmlReport, TablesFollowTheJsonShape) {
  const Synthetic s;
  ReportPage p = s.page();
  p.comparison["beauty"]["hdrflip"] = 0.125;  // a metric the report has never heard of
  p.comparison["beauty"]["psnr"] = nullptr;   // identical images
  p.comparison["ao"] = {{"rmse", 0.5}, {"dark_rate", 0.0625}};
  const std::string html = html_report(p);
  EXPECT_NE(html.find("<th>hdrflip</th><td>0.125</td>"), std::string::npos);
  EXPECT_NE(html.find("<h3>ao</h3>"), std::string::npos);
  EXPECT_NE(html.find("<td>0.0625</td>"), std::string::npos);
  EXPECT_NE(html.find("<th class=\"row\">lamp</th>"), std::string::npos);  // a row per light
  // The bins get their own table, range columns first.
  EXPECT_NE(html.find("<h3>shadow \u203a sun \u203a by_ndotl</h3>\n<table class=\"matrix\">\n<tr><th></th>"
                      "<th>ndotl_min</th><th>ndotl_max</th>"), std::string::npos);
  EXPECT_NE(html.find("<th class=\"row\">passes_ms.gbuffer</th>"), std::string::npos);  // nested render info, dotted
  EXPECT_NE(html.find("title=\"fraction of pixels lit in the reference"), std::string::npos);  // definition tooltip
  EXPECT_NE(html.find("&mdash;"), std::string::npos);  // null PSNR
  EXPECT_NE(html.find("<th>distance_min_px</th><th>distance_max_px</th>"), std::string::npos);
  // compare.json's own definitions join the page's, as definitions, not as a table.
  EXPECT_EQ(html.find("<h3>definitions</h3>"), std::string::npos);
  EXPECT_NE(html.find("<dt>beauty.mae</dt><dd>mean over pixels"), std::string::npos);
  EXPECT_NE(html.find("<dt>beauty.flip</dt>"), std::string::npos);
}

TEST(HtmlReport, SpeedPlotOnlyWithPoints) {
  const Synthetic s;
  ReportPage p = s.page();
  std::string html = html_report(p);
  ASSERT_NE(html.find("<svg class=\"plot\""), std::string::npos);
  EXPECT_NE(html.find(">pcss</text>"), std::string::npos);  // labelled by technique
  EXPECT_NE(html.find("<path class=\"front\""), std::string::npos);
  EXPECT_NE(html.find(">beauty.flip (log scale)</text>"), std::string::npos);
  EXPECT_EQ(count(html, "class=\"on-front\""), pareto_front(p.speed_vs_error).size());
  p.speed_vs_error.clear();
  html = html_report(p);
  EXPECT_EQ(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("id=\"speed\""), std::string::npos);
  EXPECT_EQ(speed_error_svg({{"zero time", "x", 0.0, 1.0}}, "e"), "");  // no point fits log axes

  // A crowded plot (more than 16 points) labels only its front; every point keeps its tooltip.
  std::vector<SpeedErrorPoint> many;
  for (int i = 0; i < 20; ++i) many.push_back({"cfg" + std::to_string(i), "f", 1.0 + i, 1.0 / (1 + (i % 5))});
  const std::string svg = speed_error_svg(many, "e");
  EXPECT_EQ(count(svg, "<text class=\"label\""), pareto_front(many).size());
  EXPECT_EQ(count(svg, "<title>"), many.size());
}

// A sequence's Motion section: a strip row per sequence (an <img> per strip
// frame), and the per-frame series as one polyline through every point.
TEST(HtmlReport, MotionShowsTheStripsAndThePerFrameError) {
  const Synthetic s;
  ReportPage p = s.page();
  EXPECT_EQ(html_report(p).find("id=\"motion\""), std::string::npos) << "no sequence, no section";
  const std::size_t images = count(html_report(p), "<img");
  p.sequence.frames = {0, 3, 6};
  p.sequence.reference = {&s.reference, &s.reference, &s.reference};
  p.sequence.test = {&s.raster, &s.raster, &s.raster};
  p.sequence.series_name = "beauty.flip";
  for (int f = 0; f < 7; ++f) p.sequence.series.emplace_back(f, 0.1 * f);
  const std::string html = html_report(p);
  ASSERT_NE(html.find("id=\"motion\""), std::string::npos);
  EXPECT_EQ(count(html, "<img"), images + 6) << "three frames of each sequence";
  EXPECT_NE(html.find(">frame 3</figcaption>"), std::string::npos);
  const std::string svg = series_svg(p.sequence.series, "frame", "beauty.flip");
  const auto points = svg.find("<polyline points=\"");
  ASSERT_NE(points, std::string::npos);
  const std::string list = svg.substr(points + 18, svg.find('"', points + 18) - points - 18);
  EXPECT_EQ(count(list, ","), 7u) << list;
  EXPECT_NE(html.find(svg), std::string::npos);
  EXPECT_EQ(series_svg({}, "frame", "e"), "");
  EXPECT_EQ(html.find("<h3>Played</h3>"), std::string::npos) << "no previews, none played";
  // With both previews: each played in an <img> of its own, before the strips.
  p.sequence.reference_preview = encode_animated_png({tonemapped_beauty(s.reference), tonemapped_beauty(s.reference)}, 4.0);
  p.sequence.test_preview = encode_animated_png({tonemapped_beauty(s.raster), tonemapped_beauty(s.raster)}, 4.0);
  const std::string played = html_report(p);
  EXPECT_EQ(count(played, "<img"), images + 8);
  ASSERT_NE(played.find("<h3>Played</h3>"), std::string::npos);
  EXPECT_LT(played.find("<h3>Played</h3>"), played.find("<h3>Reference</h3>"));
  EXPECT_NE(played.find(base64_encode(p.sequence.test_preview)), std::string::npos);
}

// --- A real browser -----------------------------------------------------------

TEST(HtmlReport, LoadsInChromiumWithoutErrors) {
  const fs::path chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium not installed (apt-get install chromium): browser check skipped";
  const fs::path dir = fs::temp_directory_path() / ("duo_html_report_" + std::to_string(::getpid()));
  fs::create_directories(dir);

  // The check must be able to fail: a page with a deliberate script error
  // shows up in the log as an uncaught error.
  std::ofstream(dir / "broken.html") << "<!DOCTYPE html><p>x</p><script>no_such_function();</script>";
  const std::string broken = console_lines(load_in_chromium(chromium, dir / "broken.html", dir / "broken.png"));
  EXPECT_NE(broken.find("Uncaught ReferenceError"), std::string::npos) << "the error detector saw nothing";

  const Synthetic s;
  std::ofstream(dir / "report.html") << html_report(s.page());
  const std::string log = load_in_chromium(chromium, dir / "report.html", dir / "shot.png");
  EXPECT_EQ(console_lines(log), "") << "console errors, script errors or blocked fetches";

  // The screenshot shows a page, not a blank: many distinct colours (the
  // embedded images and the heat maps), none of them covering nearly everything.
  const Image shot = read_image(dir / "shot.png");
  EXPECT_EQ(shot.width(), 1200);
  std::map<std::array<int, 3>, std::size_t> colours;
  std::size_t most = 0;
  for (int y = 0; y < shot.height(); ++y)
    for (int x = 0; x < shot.width(); ++x) {
      std::array<int, 3> rgb;
      for (int c = 0; c < 3; ++c) rgb[std::size_t(c)] = int(std::lround(255 * shot.at(x, y, c)));
      most = std::max(most, ++colours[rgb]);
    }
  EXPECT_GT(colours.size(), 200u);
  EXPECT_LT(double(most), 0.9 * shot.width() * shot.height());

  if (const char* out = std::getenv("DUO_TEST_OUTPUT"); out && *out) {
    fs::copy_file(dir / "report.html", fs::path(out) / "html_report.html", fs::copy_options::overwrite_existing);
    fs::copy_file(dir / "shot.png", fs::path(out) / "html_report_screenshot.png", fs::copy_options::overwrite_existing);
  }
  if (HasFailure()) std::printf("[failure output] kept %s\n", dir.string().c_str());
  else fs::remove_all(dir);
}

// A comparison within its reference's noise floor says so, above the error maps.
TEST(HtmlReport, SaysWhenTheDifferenceIsWithinTheReferencesNoise) {
  ReportPage p;
  p.title = "noisy";
  p.comparison = {{"reference_noise", {{"grey_mse", 0.015}, {"mse_floor", 0.01}, {"noise_corrected_mse", 0.005},
                                       {"within_floor", true}}}};
  EXPECT_NE(html_report(p).find("Within the reference's noise"), std::string::npos);
  p.comparison["reference_noise"]["within_floor"] = false;
  EXPECT_EQ(html_report(p).find("Within the reference's noise"), std::string::npos);
}

}  // namespace
}  // namespace duo
