#include "suite/suite_file.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <regex>
#include <set>

#include "common/scene/json_reader.h"
#include "common/util/error.h"
#include "common/util/frame_range.h"
#include "suite/backend.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using Type = SettingSpec::Type;

// The suite file's fields, declared once: read below (each object's unknown
// keys refused by JsonObject), listed by `duorender settings --suite`. Values
// a spec cannot state whole (lists, objects, names) are Custom, and the
// reader checks them further.
const SettingSpec kFormat{.key = "format", .type = Type::Name, .names = {"duorender-suite"},
                          .doc = "what the file is", .required = true};
const SettingSpec kVersion{.key = "version", .type = Type::Integer, .lo = 1, .hi = 1,
                           .doc = "the format's version", .required = true};
const SettingSpec kName{.key = "name", .type = Type::Text,
                        .accepts = "a non-empty name without / \\ or control characters",
                        .doc = "names the suite, a study, a family or a curve in files and reports",
                        .required = true};
const SettingSpec kDescription{.key = "description", .type = Type::Text, .fallback = "",
                               .doc = "what the suite measures"};
const SettingSpec kRepeats{.key = "repeats", .type = Type::Integer, .fallback = 3, .lo = 1, .hi = 100,
                           .unit = "timed runs", .doc = "per job: its median, min and max are recorded"};
const SettingSpec kOwnRepeats{.key = "repeats", .type = Type::Integer, .lo = 1, .hi = 100, .unit = "timed runs",
                              .doc = "absent: the suite's; replaces it for long renders"};
const SettingSpec kScenes{.key = "scenes", .type = Type::Custom,
                          .accepts = "an object of NAME: {file, width, height, set}",
                          .doc = "the scenes the studies render, by the names they use", .required = true};
const SettingSpec kStudies{.key = "studies", .type = Type::Custom, .accepts = "a non-empty list of studies",
                           .doc = "what is measured", .required = true};
const SettingSpec kFile{.key = "file", .type = Type::Text, .accepts = "a scene file's path",
                        .doc = "relative to the suite file", .required = true};
const SettingSpec kWidth{.key = "width", .type = Type::Integer, .fallback = 0, .lo = 0, .hi = 16384,
                         .unit = "pixels", .doc = "the image's width; 0: the scene file's"};
const SettingSpec kHeight{.key = "height", .type = Type::Integer, .fallback = 0, .lo = 0, .hi = 16384,
                          .unit = "pixels", .doc = "the image's height; 0: the scene file's"};
const SettingSpec kSet{.key = "set", .type = Type::Custom, .fallback = Json::object(),
                       .accepts = "an object of KEY: VALUE (a number, string, boolean or array)",
                       .doc = "renderer settings and scene values, as `render --set` takes them"};
const SettingSpec kEffect{.key = "effect", .type = Type::Name, .names = {"shadow", "ao", "reflection", "beauty"},
                          .doc = "what the study judges: visibility, AO, reflections or the whole image",
                          .required = true};
const SettingSpec kStudyScenes{.key = "scenes", .type = Type::Custom,
                               .accepts = "a non-empty list of the suite's scene names",
                               .doc = "where it is measured", .required = true};
const SettingSpec kError{.key = "error", .type = Type::Text, .accepts = "a compare.json number's path",
                         .doc = "the error that judges it; * = the mean over lights", .required = true};
const SettingSpec kCostExcludes{.key = "cost_excludes", .type = Type::Custom,
                                .accepts = "a list of regular expressions",
                                .doc = "pass names left out of the cost; absent: the set-up steps"};
const SettingSpec kReference{.key = "reference", .type = Type::Custom, .accepts = "an object {backend, set}",
                             .doc = "the ray-traced image its jobs are judged against", .required = true};
const SettingSpec kFamilies{.key = "families", .type = Type::Custom, .accepts = "a non-empty list of families",
                            .doc = "the techniques compared", .required = true};
const SettingSpec kCurve{.key = "curve", .type = Type::Custom, .accepts = "an object {name, backend, set, spp, repeats}",
                         .doc = "a ray tracer's error against its time, on the same axes; absent: none"};
const SettingSpec kSweep{.key = "sweep", .type = Type::Custom, .accepts = "an object of KEY: [VALUE, …]",
                         .doc = "the Cartesian product of its lists, a job each; absent: one job"};
const SettingSpec kFamilyReference{.key = "reference", .type = Type::Custom, .accepts = "an object {backend, set}",
                                   .doc = "absent: the study's; replaces it for this family"};
const SettingSpec kSpp{.key = "spp", .type = Type::Custom, .accepts = "a non-empty list of sample counts",
                       .doc = "a job per count", .required = true};
const SettingSpec kFrames{.key = "frames", .type = Type::Text, .fallback = "", .accepts = "all, N or A..B of the animation",
                          .doc = "a sequence study: every job renders these frames of its scene's animation and is "
                                 "judged on the pair of sequences; absent: one still frame"};
const SettingSpec kSampleCount{.key = "spp", .type = Type::Integer, .lo = 1, .hi = 1 << 20,
                               .unit = "samples per pixel"};  // each of kSpp's counts

// backend: its choices are the registered backends (the ray-traced ones
// only, for a reference or a curve); `fallback` where absent.
SettingSpec backend_setting(const std::string& fallback, bool ray_traced, const std::string& doc) {
  SettingSpec spec{.key = "backend", .type = Type::Name, .fallback = fallback, .doc = doc};
  for (const std::string& name : backend_names())
    if (!ray_traced || name != "raster") spec.names.push_back(name);
  return spec;
}

std::string name_of(JsonObject& o) {
  std::string s = o.setting(kName).get<std::string>();
  if (s.empty() || s.find_first_of("/\\\n\t") != std::string::npos) o.fail(kName.key, "expected " + kName.accepts);
  return s;
}

// {KEY: VALUE, …}: every value a JSON scalar or array (what --set takes).
Json settings_of(JsonObject& o) {
  Json v = o.setting(kSet);
  if (!v.is_object()) o.fail(kSet.key, "expected " + kSet.accepts);
  for (const auto& [k, value] : v.items())
    if (value.is_object() || value.is_null()) o.fail_at(o.child_path(kSet.key) + "/" + k, "expected a number, string, boolean or array");
  return v;
}

RenderSpec render_spec(JsonObject& o, const SettingSpec& backend) {
  RenderSpec r;
  r.backend = o.setting(backend).get<std::string>();
  r.set = settings_of(o);
  return r;
}

const SettingSpec kReferenceBackend = backend_setting("raytrace", true, "a reference is ray traced");
const SettingSpec kFamilyBackend = backend_setting("raster", false, "what renders the family's jobs");
const SettingSpec kCurveBackend = backend_setting("pathtrace", true, "the curve is ray traced");

RenderSpec reference_spec(JsonObject& parent, const std::string& key) {
  JsonObject o = parent.object(key);
  RenderSpec r = render_spec(o, kReferenceBackend);
  o.reject_unknown_keys();
  return r;
}

Family family(const Json& v, const std::string& path, const fs::path& file) {
  JsonObject o(v, path, file);
  Family f;
  f.name = name_of(o);
  f.render = render_spec(o, kFamilyBackend);
  if (o.has(kOwnRepeats.key)) f.render.repeats = o.setting(kOwnRepeats).get<int>();
  if (o.has(kSweep.key)) {
    JsonObject sweep = o.object(kSweep.key);
    for (const auto& [key, values] : sweep.value().items()) {
      sweep.required(key);
      if (!values.is_array() || values.empty()) sweep.fail(key, "expected a non-empty list of values");
      f.sweep.emplace_back(key, std::vector<Json>(values.begin(), values.end()));
    }
  }
  if (o.has(kFamilyReference.key)) {
    f.has_reference = true;
    f.reference = reference_spec(o, kFamilyReference.key);
  }
  o.reject_unknown_keys();
  return f;
}

Study study(const Json& v, const std::string& path, const fs::path& file, const Suite& suite) {
  JsonObject o(v, path, file);
  Study s;
  s.name = name_of(o);
  s.effect = o.setting(kEffect).get<std::string>();
  s.error = o.setting(kError).get<std::string>();
  const Json& scenes = o.required(kStudyScenes.key);
  if (!scenes.is_array() || scenes.empty()) o.fail(kStudyScenes.key, "expected " + kStudyScenes.accepts);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string where = o.child_path("scenes") + "/" + std::to_string(i);
    if (!scenes[i].is_string()) json_fail(file, where, "expected a scene name");
    const std::string name = scenes[i].get<std::string>();
    if (std::none_of(suite.scenes.begin(), suite.scenes.end(), [&](const SuiteScene& sc) { return sc.name == name; }))
      json_fail(file, where, "no scene '" + name + "' in the suite's scenes");
    s.scenes.push_back(name);
  }
  if (o.has(kCostExcludes.key)) {
    const Json& ex = o.required(kCostExcludes.key);
    if (!ex.is_array()) o.fail(kCostExcludes.key, "expected " + kCostExcludes.accepts);
    s.cost_excludes.clear();
    for (std::size_t i = 0; i < ex.size(); ++i) {
      const std::string where = o.child_path("cost_excludes") + "/" + std::to_string(i);
      if (!ex[i].is_string()) json_fail(file, where, "expected a regular expression");
      try {
        std::regex(ex[i].get<std::string>());
      } catch (const std::regex_error& e) {
        json_fail(file, where, std::string("not a regular expression: ") + e.what());
      }
      s.cost_excludes.push_back(ex[i].get<std::string>());
    }
  }
  s.reference = reference_spec(o, kReference.key);
  const Json& families = o.required(kFamilies.key);
  if (!families.is_array() || families.empty()) o.fail(kFamilies.key, "expected " + kFamilies.accepts);
  std::set<std::string> names;
  for (std::size_t i = 0; i < families.size(); ++i) {
    s.families.push_back(family(families[i], o.child_path("families") + "/" + std::to_string(i), file));
    if (!names.insert(s.families.back().name).second)
      json_fail(file, o.child_path("families") + "/" + std::to_string(i), "two families are called '" + s.families.back().name + "'");
  }
  s.frames = o.setting(kFrames).get<std::string>();
  if (!s.frames.empty()) {
    try {
      frame_range(s.frames, std::numeric_limits<int>::max());  // the scenes' frame counts are checked by the plan
    } catch (const InputError&) {
      o.fail(kFrames.key, "expected " + kFrames.accepts + " (whole numbers, A <= B), got " + s.frames);
    }
  }
  if (o.has(kCurve.key)) {
    JsonObject c = o.object(kCurve.key);
    s.has_curve = true;
    s.curve.name = name_of(c);
    s.curve.render = render_spec(c, kCurveBackend);
    if (c.has(kOwnRepeats.key)) s.curve.render.repeats = c.setting(kOwnRepeats).get<int>();
    // Every integrator traces a light's visibility exactly (a hard light's is
    // the reference's own 0 or 1), so a shadow study would score the curve 0
    // and advise it as free and perfect: judge it on the beauty instead.
    if (s.effect == "shadow")
      c.fail("backend", "a ray-traced curve on a shadow study is scored on visibility, which every integrator "
                        "traces exactly: give it a study of effect \"beauty\" against a converged reference");
    const Json& spp = c.required(kSpp.key);
    if (!spp.is_array() || spp.empty()) c.fail(kSpp.key, "expected " + kSpp.accepts);
    for (std::size_t i = 0; i < spp.size(); ++i) {
      const std::string fault = setting_fault(kSampleCount, spp[i]);
      if (!fault.empty()) json_fail(file, c.child_path(kSpp.key) + "/" + std::to_string(i), fault + ", got " + spp[i].dump());
      s.curve.spp.push_back(spp[i].get<int>());
    }
    c.reject_unknown_keys();
  }
  o.reject_unknown_keys();
  return s;
}

}  // namespace

const SuiteScene& Suite::scene(const std::string& scene_name) const {
  for (const SuiteScene& s : scenes)
    if (s.name == scene_name) return s;
  throw InputError(source.string() + ": no scene '" + scene_name + "'");
}

Suite load_suite(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot read the suite file");
  Json doc = Json::parse(in, nullptr, false);
  if (doc.is_discarded()) throw InputError(path.string() + ": not valid JSON");
  JsonObject root(doc, "", path);
  root.setting(kFormat);
  root.setting(kVersion);
  Suite suite;
  suite.source = fs::absolute(path);
  suite.name = name_of(root);
  suite.description = root.setting(kDescription).get<std::string>();
  suite.repeats = root.setting(kRepeats).get<int>();
  JsonObject scenes = root.object(kScenes.key);
  for (const auto& [name, value] : scenes.value().items()) {
    JsonObject s(scenes.required(name), scenes.child_path(name), path);
    SuiteScene sc;
    sc.name = name;
    sc.file = fs::absolute(path).parent_path() / s.setting(kFile).get<std::string>();
    sc.width = s.setting(kWidth).get<int>();
    sc.height = s.setting(kHeight).get<int>();
    sc.set = settings_of(s);
    s.reject_unknown_keys();
    suite.scenes.push_back(sc);
  }
  if (suite.scenes.empty()) root.fail(kScenes.key, "expected at least one scene");
  const Json& studies = root.required(kStudies.key);
  if (!studies.is_array() || studies.empty()) root.fail(kStudies.key, "expected " + kStudies.accepts);
  for (std::size_t i = 0; i < studies.size(); ++i)
    suite.studies.push_back(study(studies[i], "/studies/" + std::to_string(i), path, suite));
  root.reject_unknown_keys();
  return suite;
}

std::vector<SettingGroup> suite_fields() {
  return {{"/", "a suite file", {kFormat, kVersion, kName, kDescription, kRepeats, kScenes, kStudies}},
          {"/scenes/NAME", "a scene the studies render", {kFile, kWidth, kHeight, kSet}},
          {"/studies/I", "a study: what is judged, where, and against what",
           {kName, kEffect, kStudyScenes, kError, kCostExcludes, kReference, kFamilies, kCurve, kFrames}},
          {"/studies/I/reference", "the study's reference", {kReferenceBackend, kSet}},
          {"/studies/I/families/J", "a technique and its sweep",
           {kName, kFamilyBackend, kSet, kSweep, kFamilyReference, kOwnRepeats}},
          {"/studies/I/curve", "a ray tracer at several sample counts", {kName, kCurveBackend, kSet, kSpp, kOwnRepeats}}};
}

Suite only_studies(Suite suite, const std::vector<std::string>& names) {
  std::string all;
  for (const Study& st : suite.studies) all += (all.empty() ? "" : ", ") + st.name;
  for (const std::string& name : names)
    if (std::none_of(suite.studies.begin(), suite.studies.end(), [&](const Study& st) { return st.name == name; }))
      throw InputError(suite.source.string() + ": --studies " + name + ": no such study (the suite has " + all + ")");
  std::erase_if(suite.studies, [&](const Study& st) { return std::find(names.begin(), names.end(), st.name) == names.end(); });
  return suite;
}

Suite quick_variant(Suite suite) {
  auto ends = [](auto& list) {
    if (list.size() > 2) list = {list.front(), list.back()};
  };
  suite.repeats = 1;
  for (SuiteScene& s : suite.scenes) {
    if (s.width) s.width = std::max(16, s.width / 2);
    if (s.height) s.height = std::max(16, s.height / 2);
  }
  auto quarter_spp = [](RenderSpec& r) {
    if (r.set.contains("spp") && r.set["spp"].is_number_integer()) r.set["spp"] = std::max(1, r.set["spp"].get<int>() / 4);
  };
  for (Study& st : suite.studies) {
    quarter_spp(st.reference);
    st.curve.render.repeats = 0;
    for (Family& f : st.families) {
      f.render.repeats = 0;
      for (auto& [key, values] : f.sweep) ends(values);
      if (f.has_reference) quarter_spp(f.reference);
    }
    if (st.has_curve) ends(st.curve.spp);
  }
  return suite;
}

}  // namespace duo::suite
