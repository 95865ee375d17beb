// The suite file's fields (suite/suite_file.cpp): the listing `duorender
// settings --suite` prints is exactly what load_suite reads, each field as
// required or optional as listed, and a bad value is refused in the words
// --set uses, at its JSON path.
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/util/error.h"
#include "suite/suite_file.h"
#include "tests/support/temp_dir.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// A suite with every field of every object given.
Json full_suite() {
  const std::string scene = fs::path(DUO_SUITES_DIR).parent_path() / "scenes" / "cornell-box.json";
  return Json::parse(R"({"format": "duorender-suite", "version": 1, "name": "t", "description": "d", "repeats": 2,
    "scenes": {"s": {"file": ")" + scene + R"(", "width": 32, "height": 32, "set": {"aa": 1}}},
    "studies": [{"name": "st", "effect": "beauty", "scenes": ["s"], "error": "beauty.flip",
      "cost_excludes": ["setup"], "reference": {"backend": "raytrace", "set": {"spp": 1}},
      "families": [{"name": "f", "backend": "raster", "set": {}, "sweep": {"aa": [1, 2]},
                    "reference": {"backend": "ao", "set": {}}, "repeats": 1}],
      "curve": {"name": "c", "backend": "pathtrace", "set": {}, "spp": [1, 2], "repeats": 1},
      "frames": "all"}]})");
}

// "/studies/I/families/J" → the JSON pointer of that object in full_suite().
Json::json_pointer pointer_of(std::string title) {
  for (auto [from, to] : {std::pair{"NAME", "s"}, {"I", "0"}, {"J", "0"}}) {
    const std::size_t at = title.find(std::string("/") + from);
    if (at != std::string::npos) title.replace(at + 1, std::string(from).size(), to);
  }
  return Json::json_pointer(title == "/" ? "" : title);
}

class SuiteFields : public test::TempDirTest {
 protected:
  // load_suite's message for `doc`, "" when it loads.
  std::string error_of(const Json& doc) {
    const fs::path file = dir / "suite.json";
    std::ofstream(file) << doc.dump();
    try {
      load_suite(file);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(SuiteFields, TheListingIsExactlyTheFieldsOfEachObject) {
  const Json doc = full_suite();
  ASSERT_EQ(error_of(doc), "");
  for (const SettingGroup& g : suite_fields()) {
    SCOPED_TRACE(g.title);
    const Json& object = doc.at(pointer_of(g.title));
    std::set<std::string> listed, given;
    for (const SettingSpec& s : g.settings) listed.insert(s.key);
    for (const auto& [key, value] : object.items()) given.insert(key);
    EXPECT_EQ(listed, given);
  }
}

TEST_F(SuiteFields, EachFieldIsRequiredOrOptionalAsListed) {
  int required = 0, optional = 0;
  for (const SettingGroup& g : suite_fields())
    for (const SettingSpec& s : g.settings) {
      SCOPED_TRACE(g.title + " " + s.key);
      Json doc = full_suite();
      doc.at(pointer_of(g.title)).erase(s.key);
      const std::string e = error_of(doc);
      if (s.required) {
        const std::string path = (g.title == "/" ? "" : pointer_of(g.title).to_string()) + "/" + s.key;
        EXPECT_NE(e.find(path + ": missing field"), std::string::npos) << e;
        ++required;
      } else {
        EXPECT_EQ(e, "");
        ++optional;
      }
    }
  EXPECT_GT(required, 10);
  EXPECT_GT(optional, 10);
}

TEST_F(SuiteFields, BadValuesAreRefusedInTheWordsOfSet) {
  const struct {
    const char* pointer;
    Json value;
    const char* message;
  } cases[] = {
      {"/repeats", 0, "/repeats: must be from 1 to 100 (timed runs), got 0"},
      {"/repeats", "3", "/repeats: expected a whole number from 1 to 100 (timed runs), got 3"},
      {"/version", 2, "/version: must be from 1 to 1, got 2"},
      {"/scenes/s/width", 20000, "/scenes/s/width: must be from 0 to 16384 (pixels), got 20000"},
      {"/studies/0/effect", "noise", "/studies/0/effect: must be one of shadow, ao, reflection, beauty, got noise"},
      {"/studies/0/families/0/backend", "vulkan", "backend: must be one of raster, raytrace, ao, pathtrace, got vulkan"},
      {"/studies/0/reference/backend", "raster", "/studies/0/reference/backend: must be one of raytrace, ao, pathtrace"},
      {"/studies/0/curve/backend", "raster", "/studies/0/curve/backend: must be one of raytrace, ao, pathtrace"},
      {"/studies/0/curve/spp/1", 0, "/studies/0/curve/spp/1: must be from 1 to 1048576 (samples per pixel), got 0"},
      {"/studies/0/curve/spp/1", 1.5, "/studies/0/curve/spp/1: expected a whole number from 1 to 1048576"},
      {"/studies/0/frames", "2..1", "/studies/0/frames: expected all, N or A..B of the animation (whole numbers, A <= B), got 2..1"},
      {"/studies/0/name", "a/b", "/studies/0/name: expected a non-empty name without / \\ or control characters"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.pointer);
    Json doc = full_suite();
    doc[Json::json_pointer(c.pointer)] = c.value;
    const std::string e = error_of(doc);
    EXPECT_NE(e.find((dir / "suite.json").string() + ": "), std::string::npos) << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace duo::suite
