// FLIP (common/metrics/flip.h): identities, a hand-derived value, agreement with
// the reference implementation (NVlabs/flip), and masking.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "common/image/image_io.h"
#include "common/metrics/flip.h"
#include "common/util/error.h"

namespace duo {
namespace {

constexpr int kW = 64, kH = 48;
const PixelMask kEveryPixel;

using Rgb = std::array<float, 3>;

Image make(const std::function<Rgb(int, int)>& f, int w = kW, int h = kH) {
  Image img(w, h, {"R", "G", "B"});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgb c = f(x, y);
      for (int k = 0; k < 3; ++k) img.at(x, y, k) = c[k];
    }
  return img;
}

// Deterministic noise in [0, 1) from a pixel and a seed (integer hash, no state).
float noise(int x, int y, std::uint32_t seed) {
  std::uint32_t h = std::uint32_t(x) * 73856093u ^ std::uint32_t(y) * 19349663u ^ seed * 83492791u;
  h ^= h >> 16, h *= 0x7feb352du, h ^= h >> 15, h *= 0x846ca68bu, h ^= h >> 16;
  return float(h >> 8) / float(1u << 24);
}

struct Pair {
  std::string name;
  Image reference, test;
};

// The pairs the reference implementation was run on (see ReferenceValues).
std::vector<Pair> test_pairs() {
  std::vector<Pair> p;
  // A colour gradient against the same gradient with a 1.2 gamma.
  auto gradient = [](int x, int y) { return Rgb{x / 63.0f, y / 47.0f, 0.5f}; };
  p.push_back({"gradient", make(gradient), make([&](int x, int y) {
                 Rgb c = gradient(x, y);
                 for (float& v : c) v = std::pow(v, 1.2f);
                 return c;
               })});
  // A smooth image against itself plus ±0.1 noise per channel.
  auto smooth = [](int x, int y) {
    return Rgb{0.2f + 0.6f * x / 63.0f, 0.5f + 0.3f * std::sin(y * 0.2f), 0.8f - 0.6f * (x + y) / 110.0f};
  };
  p.push_back({"noise", make(smooth), make([&](int x, int y) {
                 Rgb c = smooth(x, y);
                 for (int k = 0; k < 3; ++k) c[k] += 0.2f * (noise(x, y, k + 1) - 0.5f);
                 return c;
               })});
  // A grey vertical edge at x = 32 against the same edge at x = 34.
  auto edge = [](int at) { return [at](int x, int) { return x < at ? Rgb{0.1f, 0.1f, 0.1f} : Rgb{0.9f, 0.9f, 0.9f}; }; };
  p.push_back({"edge", make(edge(32)), make(edge(34))});
  // An 8-pixel orange/blue checkerboard against itself shifted by (1, 1).
  auto checker = [](int dx, int dy) {
    return [dx, dy](int x, int y) {
      return ((x + dx) / 8 + (y + dy) / 8) % 2 ? Rgb{0.9f, 0.2f, 0.1f} : Rgb{0.1f, 0.3f, 0.8f};
    };
  };
  p.push_back({"shifted_checker", make(checker(0, 0)), make(checker(1, 1))});
  // HDR: an exponential ramp from 0.05 to about 12 with a 4×4 highlight of 50,
  // against the ramp with ±30 % noise and a highlight of 40.
  auto ramp = [](int x, int y, float spot) {
    const float v = 0.05f * std::exp2(x / 8.0f);
    const bool in_spot = x >= 40 && x < 44 && y >= 20 && y < 24;
    return in_spot ? Rgb{spot, spot, spot} : Rgb{v, 0.8f * v, 0.6f * v + 0.01f * y};
  };
  p.push_back({"hdr_ramp", make([&](int x, int y) { return ramp(x, y, 50.0f); }), make([&](int x, int y) {
                 Rgb c = ramp(x, y, 40.0f);
                 for (int k = 0; k < 3; ++k) c[k] *= 1.0f + 0.6f * (noise(x, y, 7 + k) - 0.5f);
                 return c;
               })});
  return p;
}

double mean(const std::vector<float>& map) {
  double s = 0.0;
  for (float v : map) s += v;
  return s / double(map.size());
}

TEST(Flip, IdenticalImagesHaveZeroError) {
  // Exactly 0: equal inputs give equal filtered colours (HyAB 0) and equal
  // features (ΔEf 0), and 0^1 = 0, with no rounding involved.
  for (const Pair& p : test_pairs()) {
    for (float v : ldr_flip_map(p.reference, p.reference)) ASSERT_EQ(v, 0.0f) << p.name;
    for (float v : hdr_flip_map(p.reference, p.reference)) ASSERT_EQ(v, 0.0f) << p.name;
  }
}

TEST(Flip, LdrFlipIsSymmetricAndHdrFlipOnlyForFixedExposures) {
  // The reference's LDR-FLIP is symmetric: HyAB and the feature term
  // |strength(ref) − strength(test)| use both images alike, so swapping them
  // gives the same floats (tolerance 0). HDR-FLIP takes its exposure range from
  // the reference, so it is symmetric only when the range is given.
  for (const Pair& p : test_pairs())
    EXPECT_EQ(ldr_flip_map(p.reference, p.test), ldr_flip_map(p.test, p.reference)) << p.name;
  const Pair hdr = test_pairs().back();
  FlipOptions fixed;
  fixed.start_exposure = -4.0, fixed.stop_exposure = 2.0;
  EXPECT_EQ(hdr_flip_map(hdr.reference, hdr.test, fixed), hdr_flip_map(hdr.test, hdr.reference, fixed));
  const FlipExposures a = flip_exposures(hdr.reference), b = flip_exposures(hdr.test);
  EXPECT_NE(a.start, b.start);  // the highlights differ: 50 vs 40 (and noise)
  EXPECT_NE(hdr_flip_map(hdr.reference, hdr.test), hdr_flip_map(hdr.test, hdr.reference));
}

TEST(Flip, ValuesLieInTheUnitInterval) {
  for (const Pair& p : test_pairs())
    for (const auto& map : {ldr_flip_map(p.reference, p.test), hdr_flip_map(p.reference, p.test)}) {
      ASSERT_EQ(map.size(), std::size_t(kW) * kH);
      EXPECT_GE(*std::min_element(map.begin(), map.end()), 0.0f) << p.name;
      EXPECT_LE(*std::max_element(map.begin(), map.end()), 1.0f) << p.name;
    }
}

TEST(Flip, BlackAgainstWhiteGivesTheHandDerivedColourError) {
  // Uniform images have no features (ΔEf = 0) and filtering leaves them as they
  // are, so FLIP = ΔEc of black (0,0,0) vs white (1,1,1):
  //   Hunt-adjusted CIELAB: black (0, 0, 0), white (100, 0, 0)  → HyAB = 100
  //   ΔE = 100^0.7 = 25.118864
  //   cmax = HyAB(green, blue)^0.7: green (87.736, −75.610, 72.981),
  //          blue (32.298, 25.578, −34.836) → HyAB 203.30166 → cmax 41.276098
  //   pccmax = 0.4·cmax = 16.510439 < ΔE, so the upper branch of the remap:
  //   ΔEc = 0.95 + (25.118864 − 16.510439) / (41.276098 − 16.510439) · 0.05 = 0.967380
  // Tolerance 1e-4: float arithmetic, and the derivative taps of a uniform image
  // cancel only to ~1e-8, which ΔEf = (·)^0.5 lifts to ~1e-4 in the exponent
  // (changing the value by ~3e-6).
  const Image black = make([](int, int) { return Rgb{0, 0, 0}; });
  const Image white = make([](int, int) { return Rgb{1, 1, 1}; });
  for (float v : ldr_flip_map(black, white)) ASSERT_NEAR(v, 0.967380, 1e-4);
  // Values above 1 clamp to 1 in LDR-FLIP: white at 5 is still white.
  const Image bright = make([](int, int) { return Rgb{5, 5, 5}; });
  EXPECT_EQ(ldr_flip_map(black, bright), ldr_flip_map(black, white));
}

// Expected means from the reference implementation, NVlabs/flip at commit
// c9d0dd1b2c5b626c69b16b6615d7d7f2dec92755 (flip_evaluator/cpp/FLIP.h, v1.5+): its
// CPU path (FLIP::evaluate with useHDR false/true and default Parameters: PPD
// 67.02, exposures from the reference, ACES) transcribed by hand into a scratch
// program outside this project, run on the pairs this test writes as EXR when
// DUO_FLIP_PAIRS_DIR is set:
//   DUO_FLIP_PAIRS_DIR=/tmp/pairs common_tests --gtest_filter=Flip.ReferenceValues
//   flip_ref /tmp/pairs/<name>_reference.exr /tmp/pairs/<name>_test.exr
// The LDR values are of the clamped linear pixels (evaluate() clamps too); the
// mean is taken in double. Tolerance 1e-4, tighter than the 1e-3 asked of this
// implementation: the two differ only in float rounding (filter weights built in
// double here, a Halley cube root for powf(t, 1/3)), measured at most 2.2e-5
// (edge: where the filtered images differ by an ulp, ΔEc = (·)^0.7 turns that
// into ~1e-3 in single pixels at the filter's tail).
struct Expected {
  const char* name;
  double ldr, hdr;           // mean FLIP
  double start, stop;        // HDR exposure range, stops (to 1e-4: float vs double log2)
  int exposures;
};
constexpr Expected kReference[] = {
    {"gradient", 0.223806448, 0.250367001, 1.136342, 2.081451, 2},
    {"noise", 0.102615931, 0.076151418, 1.456723, 1.877039, 2},
    {"edge", 0.063079948, 0.051896733, 1.235300, 1.235300, 2},
    {"shifted_checker", 0.238044623, 0.137057530, 2.632917, 2.632917, 2},
    {"hdr_ramp", 0.068005206, 0.112774264, -4.560559, 1.677383, 7},
};

TEST(Flip, ReferenceValues) {
  const std::vector<Pair> pairs = test_pairs();
  ASSERT_EQ(pairs.size(), std::size(kReference));
  if (const char* dir = std::getenv("DUO_FLIP_PAIRS_DIR")) {
    std::filesystem::create_directories(dir);
    for (const Pair& p : pairs) {
      write_image(p.reference, std::filesystem::path(dir) / (p.name + "_reference.exr"));
      write_image(p.test, std::filesystem::path(dir) / (p.name + "_test.exr"));
    }
  }
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Pair& p = pairs[i];
    ASSERT_EQ(p.name, kReference[i].name);
    const double ldr = mean(ldr_flip_map(p.reference, p.test));
    const double hdr = mean(hdr_flip_map(p.reference, p.test));
    EXPECT_NEAR(ldr, kReference[i].ldr, 1e-4) << p.name << " LDR";
    EXPECT_NEAR(hdr, kReference[i].hdr, 1e-4) << p.name << " HDR";
    const FlipExposures e = flip_exposures(p.reference);
    EXPECT_NEAR(e.start, kReference[i].start, 1e-4) << p.name;
    EXPECT_NEAR(e.stop, kReference[i].stop, 1e-4) << p.name;
    EXPECT_EQ(e.count, kReference[i].exposures) << p.name;
  }
}

TEST(Flip, MapsDoNotDependOnTheThreadCount) {
  // Every pixel is computed by one thread in a fixed order and nothing is reduced
  // across threads, so one thread and all of them give the same floats (tolerance 0).
  const Pair p = test_pairs().back();
  const std::vector<float> ldr = ldr_flip_map(p.reference, p.test), hdr = hdr_flip_map(p.reference, p.test);
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  EXPECT_EQ(ldr_flip_map(p.reference, p.test), ldr);
  EXPECT_EQ(hdr_flip_map(p.reference, p.test), hdr);
}

TEST(Flip, MetricValueIsTheMeanOfTheMapOverTheMask) {
  // Both sums run in double in pixel order, so they agree to rounding (1e-12).
  const Pair p = test_pairs()[1];
  PixelMask mask(std::size_t(kW) * kH, 0);
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = (i % 3 == 0) || (i / kW < 10);
  for (auto metric : {&ldr_flip, &hdr_flip}) {
    const MetricResult all = metric(MetricInput{p.reference, p.test, kEveryPixel});
    const MetricResult masked = metric(MetricInput{p.reference, p.test, mask});
    EXPECT_EQ(all.error_map, masked.error_map);
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < mask.size(); ++i)
      if (mask[i]) sum += masked.error_map[i], ++n;
    EXPECT_NEAR(masked.value, sum / double(n), 1e-12);
    EXPECT_NEAR(all.value, mean(all.error_map), 1e-12);
    EXPECT_NE(masked.value, all.value);
  }
}

TEST(Flip, PixelsPerDegreeComesFromTheInput) {
  const Pair p = test_pairs()[2];
  FlipOptions o;
  o.pixels_per_degree = 30.0;
  const MetricResult r = ldr_flip(MetricInput{p.reference, p.test, kEveryPixel, 30.0});
  EXPECT_EQ(r.error_map, ldr_flip_map(p.reference, p.test, o));
  EXPECT_NE(r.error_map, ldr_flip_map(p.reference, p.test));
}

TEST(Flip, RejectsBadInput) {
  const Image a = make([](int, int) { return Rgb{0.5f, 0.5f, 0.5f}; });
  EXPECT_THROW(ldr_flip_map(a, make([](int, int) { return Rgb{}; }, kW, kH + 1)), InputError);
  EXPECT_THROW(ldr_flip_map(a, Image(kW, kH, {"R", "G"})), InputError);
  FlipOptions o;
  o.pixels_per_degree = 0.0;
  EXPECT_THROW(ldr_flip_map(a, a, o), InputError);
  o = {};
  o.start_exposure = 1.0, o.stop_exposure = 0.0;
  EXPECT_THROW(hdr_flip_map(a, a, o), InputError);
  o = {};
  o.exposures = 0;
  EXPECT_THROW(hdr_flip_map(a, a, o), InputError);
}

}  // namespace
}  // namespace duo
