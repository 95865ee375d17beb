// SettingSpec: a declared setting read and refused with one message format
// (a value of the wrong kind: "expected" what is accepted; out of range:
// "must be" in it), on constructed declarations whose accepted values are known.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "common/util/error.h"
#include "common/util/setting_spec.h"

namespace duo {
namespace {

using Type = SettingSpec::Type;

// The message read_setting throws for `value`, "" when it is accepted.
std::string refusal(const SettingSpec& spec, const nlohmann::json& value) {
  Settings settings;
  settings.set(spec.key, value);
  try {
    read_setting(settings, spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const SettingSpec kTaps{.key = "f.taps", .type = Type::Integer, .fallback = 3, .lo = 1, .hi = 9, .odd = true,
                        .unit = "taps per side", .doc = "taps"};

TEST(SettingSpec, AbsentGivesTheDefaultOrTheCallersFallback) {
  Settings none;
  EXPECT_EQ(read_setting(none, kTaps), 3);
  EXPECT_EQ(read_setting(none, kTaps, 5), 5);  // a preset's value
  EXPECT_NO_THROW(none.require_all_used());
}

TEST(SettingSpec, IntegersAreWholeOddWhereAskedAndInRange) {
  EXPECT_EQ(refusal(kTaps, 7), "");
  EXPECT_EQ(refusal(kTaps, 7.0), "");  // a whole number written as a float
  EXPECT_EQ(refusal(kTaps, 4), "--set f.taps=4: must be from 1 to 9, odd (taps per side)");
  EXPECT_EQ(refusal(kTaps, 2.5), "--set f.taps=2.5: expected a whole number from 1 to 9, odd (taps per side)");
  EXPECT_NE(refusal(kTaps, 11), "");
  EXPECT_NE(refusal(kTaps, -1), "");
  EXPECT_EQ(refusal(kTaps, "3"), "--set f.taps=3: expected a whole number from 1 to 9, odd (taps per side)");
}

TEST(SettingSpec, NumbersRespectOpenAndClosedEnds) {
  const SettingSpec radius{.key = "f.radius", .type = Type::Real, .fallback = 1.5, .lo = 0, .hi = 64, .lo_open = true,
                           .unit = "texels"};
  EXPECT_EQ(refusal(radius, 1e-9), "");
  EXPECT_EQ(refusal(radius, 64), "");
  EXPECT_EQ(refusal(radius, 0), "--set f.radius=0: must be > 0 and ≤ 64 (texels)");
  EXPECT_NE(refusal(radius, 64.001), "");
  const SettingSpec fraction{.key = "f.a", .type = Type::Real, .fallback = 0.1, .lo = 0, .hi = 1, .hi_open = true};
  EXPECT_EQ(refusal(fraction, 0), "");
  EXPECT_EQ(refusal(fraction, 1), "--set f.a=1: must be ≥ 0 and < 1");
  // An open-ended range may default to ∞ (ao.radius: any distance), and lists it so.
  const SettingSpec any{.key = "f.r", .type = Type::Real, .fallback = std::numeric_limits<double>::infinity(), .lo = 0,
                        .lo_open = true};
  Settings none;
  EXPECT_TRUE(std::isinf(read_setting(none, any).get<double>()));
  EXPECT_NE(describe(any).find("default ∞"), std::string::npos) << describe(any);
}

TEST(SettingSpec, NamesFlagsListsAndTextHaveTheirTypes) {
  const SettingSpec format{.key = "f.format", .type = Type::Name, .fallback = "rg32f", .names = {"rg32f", "rgba32f"}};
  EXPECT_EQ(refusal(format, "rgba32f"), "");
  EXPECT_EQ(refusal(format, "rgba16f"), "--set f.format=rgba16f: must be one of rg32f, rgba32f");
  const SettingSpec flag{.key = "f.on", .type = Type::Flag, .fallback = false};
  EXPECT_EQ(refusal(flag, true), "");
  EXPECT_EQ(refusal(flag, "yes"), "--set f.on=yes: expected true or false");
  const SettingSpec pair{.key = "f.e", .type = Type::Reals, .fallback = {1.0, 2.0}, .lo = 0, .lo_open = true, .count = 2};
  EXPECT_EQ(refusal(pair, nlohmann::json::array({5, 3})), "");
  EXPECT_EQ(refusal(pair, nlohmann::json::array({5})), "--set f.e=[5]: expected a list of 2 numbers > 0");
  EXPECT_NE(refusal(pair, nlohmann::json::array({5, 0})), "");
  const SettingSpec text{.key = "f.t", .type = Type::Text, .fallback = "robust"};
  EXPECT_EQ(refusal(text, "naive:1e-4"), "");
  EXPECT_NE(refusal(text, 3), "");
}

TEST(SettingSpec, DescribeListsWhatTheReaderAccepts) {
  const std::string line = describe(kTaps);
  EXPECT_EQ(line, "f.taps  a whole number from 1 to 9, odd, default 3 (taps per side)\n    taps\n");
  const SettingSpec seed{.key = "seed", .type = Type::Integer, .fallback = 0, .lo = 0, .hi = 4294967295.0};
  EXPECT_NE(describe(seed).find("from 0 to 4294967295"), std::string::npos) << describe(seed);
}

}  // namespace
}  // namespace duo
