// duorender settings: the listing is the readers' own declarations, so each
// listed setting is refused by `render` with the range the listing states.
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/run_cli.h"

namespace duo {
namespace {

class SettingsCli : public test::CliTest {};

nlohmann::json listing(const std::string& args = "") {
  const test::Outcome o = test::run("settings --json " + args);
  EXPECT_EQ(o.status, 0) << o.output;
  return nlohmann::json::parse(o.output);
}

TEST_F(SettingsCli, ListsEveryBackendAndTheFiltersSettings) {
  const nlohmann::json all = listing();
  std::set<std::string> backends, keys;
  for (const nlohmann::json& s : all) {
    backends.insert(s.at("backend").get<std::string>());
    keys.insert(s.at("key").get<std::string>());
    EXPECT_FALSE(s.at("doc").get<std::string>().empty()) << s.dump();
  }
  EXPECT_EQ(backends, (std::set<std::string>{"raster", "raytrace", "ao", "pathtrace"}));
  for (const char* key : {"aa", "seed", "spp", "pathtrace.max_depth", "ao.radius", "raytrace.light_samples",
                          "shadow.pcf_size", "shadow.msm_moment_bias", "shadow.vsm_blur"})
    EXPECT_EQ(keys.count(key), 1u) << key;
  for (const nlohmann::json& s : listing("--backend ao")) EXPECT_EQ(s.at("backend"), "ao");
  EXPECT_EQ(test::run("settings --backend bogus").status, 2);
  const test::Outcome text = test::run("settings --backend pathtrace");
  EXPECT_NE(text.output.find("pathtrace.rr_depth  a whole number from 0 to 1000, default 3 (bounces)"), std::string::npos)
      << text.output;
}

// Every whole-number setting of a ray-traced backend, one above its upper
// bound: render refuses it (exit 2) with the very range the listing gives.
TEST_F(SettingsCli, RenderRefusesWhatTheListingExcludes) {
  int checked = 0;
  for (const nlohmann::json& s : listing()) {
    const std::string accepts = s.at("accepts").get<std::string>(), backend = s.at("backend").get<std::string>();
    if (backend == "raster" || accepts.rfind("a whole number from ", 0) != 0) continue;
    const std::string hi = accepts.substr(accepts.find(" to ") + 4, accepts.find_first_of(",", accepts.find(" to ")) -
                                                                     accepts.find(" to ") - 4);
    const std::string key = s.at("key").get<std::string>();
    const test::Outcome o = test::run("render " + cornell + " --backend " + backend + " --width 4 --height 4 --set " +
                                      key + "=" + std::to_string(std::stoll(hi) + 1) + " -o " + at("x.exr"));
    EXPECT_EQ(o.status, 2) << key << ": " << o.output;
    EXPECT_NE(o.output.find("--set " + key + "="), std::string::npos) << o.output;
    EXPECT_NE(o.output.find("must be " + accepts.substr(std::string("a whole number ").size())), std::string::npos)
        << o.output;
    ++checked;
  }
  EXPECT_GE(checked, 10);  // aa, seed and spp for each of three integrators, and the depths
}

}  // namespace
}  // namespace duo
