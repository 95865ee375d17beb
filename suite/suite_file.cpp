#include "suite/suite_file.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>

#include "common/scene/json_reader.h"
#include "common/util/error.h"
#include "suite/backend.h"

namespace duo::suite {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::set<std::string> kEffects = {"shadow", "ao", "reflection", "beauty"};

std::string name_of(JsonObject& o, const std::string& key) {
  std::string s = o.string(key);
  if (s.empty() || s.find_first_of("/\\\n\t") != std::string::npos) o.fail(key, "must be a non-empty name without / \\ or control characters");
  return s;
}

// {KEY: VALUE, …}: every value a JSON scalar or array (what --set takes).
Json settings_of(JsonObject& o, const std::string& key) {
  if (!o.has(key)) return Json::object();
  const Json& v = o.required(key);
  if (!v.is_object()) o.fail(key, "expected an object of KEY: VALUE settings");
  for (const auto& [k, value] : v.items())
    if (value.is_object() || value.is_null()) o.fail_at(o.child_path(key) + "/" + k, "expected a number, string, boolean or array");
  return v;
}

RenderSpec render_spec(JsonObject& o, const std::string& default_backend) {
  RenderSpec r;
  r.backend = o.has("backend") ? o.string("backend") : default_backend;
  if (!is_backend(r.backend)) o.fail("backend", "must be raster, " + ray_traced_backends());
  r.set = settings_of(o, "set");
  return r;
}

int repeats_of(JsonObject& o, int fallback) {
  const int n = o.integer("repeats", fallback);
  if (n < 1 || n > 100) o.fail("repeats", "must be 1 … 100");
  return n;
}

RenderSpec reference_spec(JsonObject& parent, const std::string& key) {
  JsonObject o = parent.object(key);
  RenderSpec r = render_spec(o, "raytrace");
  if (r.backend == "raster") o.fail("backend", "a reference is ray traced: " + ray_traced_backends());
  o.reject_unknown_keys();
  return r;
}

Family family(const Json& v, const std::string& path, const fs::path& file) {
  JsonObject o(v, path, file);
  Family f;
  f.name = name_of(o, "name");
  f.render = render_spec(o, "raster");
  if (o.has("repeats")) f.render.repeats = repeats_of(o, 1);
  if (o.has("sweep")) {
    JsonObject sweep = o.object("sweep");
    for (const auto& [key, values] : sweep.value().items()) {
      sweep.required(key);
      if (!values.is_array() || values.empty()) sweep.fail(key, "expected a non-empty list of values");
      f.sweep.emplace_back(key, std::vector<Json>(values.begin(), values.end()));
    }
  }
  if (o.has("reference")) {
    f.has_reference = true;
    f.reference = reference_spec(o, "reference");
  }
  o.reject_unknown_keys();
  return f;
}

Study study(const Json& v, const std::string& path, const fs::path& file, const Suite& suite) {
  JsonObject o(v, path, file);
  Study s;
  s.name = name_of(o, "name");
  s.effect = o.string("effect");
  if (!kEffects.count(s.effect)) o.fail("effect", "must be shadow, ao, reflection or beauty");
  s.error = o.string("error");
  const Json& scenes = o.required("scenes");
  if (!scenes.is_array() || scenes.empty()) o.fail("scenes", "expected a non-empty list of the suite's scene names");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string where = o.child_path("scenes") + "/" + std::to_string(i);
    if (!scenes[i].is_string()) json_fail(file, where, "expected a scene name");
    const std::string name = scenes[i].get<std::string>();
    if (std::none_of(suite.scenes.begin(), suite.scenes.end(), [&](const SuiteScene& sc) { return sc.name == name; }))
      json_fail(file, where, "no scene '" + name + "' in the suite's scenes");
    s.scenes.push_back(name);
  }
  if (o.has("cost_excludes")) {
    const Json& ex = o.required("cost_excludes");
    if (!ex.is_array()) o.fail("cost_excludes", "expected a list of regular expressions");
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
  s.reference = reference_spec(o, "reference");
  const Json& families = o.required("families");
  if (!families.is_array() || families.empty()) o.fail("families", "expected a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < families.size(); ++i) {
    s.families.push_back(family(families[i], o.child_path("families") + "/" + std::to_string(i), file));
    if (!names.insert(s.families.back().name).second)
      json_fail(file, o.child_path("families") + "/" + std::to_string(i), "two families are called '" + s.families.back().name + "'");
  }
  if (o.has("curve")) {
    JsonObject c = o.object("curve");
    s.has_curve = true;
    s.curve.name = name_of(c, "name");
    s.curve.render = render_spec(c, "pathtrace");
    if (c.has("repeats")) s.curve.render.repeats = repeats_of(c, 1);
    if (s.curve.render.backend == "raster") c.fail("backend", "the curve is ray traced: " + ray_traced_backends());
    // Every integrator traces a light's visibility exactly (a hard light's is
    // the reference's own 0 or 1), so a shadow study would score the curve 0
    // and advise it as free and perfect: judge it on the beauty instead.
    if (s.effect == "shadow")
      c.fail("backend", "a ray-traced curve on a shadow study is scored on visibility, which every integrator "
                        "traces exactly: give it a study of effect \"beauty\" against a converged reference");
    const Json& spp = c.required("spp");
    if (!spp.is_array() || spp.empty()) c.fail("spp", "expected a non-empty list of sample counts");
    for (std::size_t i = 0; i < spp.size(); ++i) {
      if (!spp[i].is_number_integer() || spp[i].get<int>() < 1 || spp[i].get<int>() > (1 << 20))
        json_fail(file, c.child_path("spp") + "/" + std::to_string(i), "expected a sample count 1 … 2^20");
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
  if (root.string("format") != "duorender-suite") root.fail("format", "expected \"duorender-suite\"");
  if (root.integer("version") != 1) root.fail("version", "only version 1 is known");
  Suite suite;
  suite.source = fs::absolute(path);
  suite.name = name_of(root, "name");
  suite.description = root.has("description") ? root.string("description") : "";
  suite.repeats = repeats_of(root, 3);
  JsonObject scenes = root.object("scenes");
  for (const auto& [name, value] : scenes.value().items()) {
    JsonObject s(scenes.required(name), scenes.child_path(name), path);
    SuiteScene sc;
    sc.name = name;
    sc.file = fs::absolute(path).parent_path() / s.string("file");
    sc.width = s.integer("width", 0);
    sc.height = s.integer("height", 0);
    if (sc.width < 0 || sc.height < 0 || sc.width > 16384 || sc.height > 16384)
      s.fail("width", "width and height must be 1 … 16384 (or absent: the scene file's)");
    sc.set = settings_of(s, "set");
    s.reject_unknown_keys();
    suite.scenes.push_back(sc);
  }
  if (suite.scenes.empty()) root.fail("scenes", "expected at least one scene");
  const Json& studies = root.required("studies");
  if (!studies.is_array() || studies.empty()) root.fail("studies", "expected a non-empty list");
  for (std::size_t i = 0; i < studies.size(); ++i)
    suite.studies.push_back(study(studies[i], "/studies/" + std::to_string(i), path, suite));
  root.reject_unknown_keys();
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
