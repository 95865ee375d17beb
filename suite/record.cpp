#include "suite/record.h"

#include <cmath>

#include "common/util/error.h"

namespace duo::suite {
namespace {

using Json = nlohmann::json;

Json spread_json(const Spread& s) { return {{"median", s.median}, {"min", s.min}, {"max", s.max}}; }

Spread spread_from(const Json& j) {
  return {j.at("median").get<double>(), j.at("min").get<double>(), j.at("max").get<double>()};
}

Json files_json(const std::map<std::string, FileDigest>& files) {
  Json out = Json::object();
  for (const auto& [path, d] : files) out[path] = {{"bytes", d.bytes}, {"xxh3", d.xxh3}};
  return out;
}

}  // namespace

Json to_json(const SuiteRecord& r) {
  Json passes = Json::array();
  for (const PassSpread& p : r.passes)
    passes.push_back({{"name", p.name}, {"median", p.ms.median}, {"min", p.ms.min}, {"max", p.ms.max}});
  return {{"job", r.job},
          {"id", r.id},
          {"manifest", r.manifest},
          {"study", r.study},
          {"effect", r.effect},
          {"scene", r.scene},
          {"family", r.family},
          {"label", r.label},
          {"curve", r.curve},
          {"backend", r.backend},
          {"settings", r.settings},
          {"width", r.width},
          {"height", r.height},
          {"repeats", r.repeats},
          {"cost_ms", spread_json(r.cost_ms)},
          {"total_ms", spread_json(r.total_ms)},
          {"passes", passes},
          {"metrics", r.metrics},
          {"error_metric", r.error_metric},
          {"error", r.error},
          {"image", r.image},
          {"files", files_json(r.files)},
          {"reference", r.reference},
          {"device", r.device},
          {"pass_clock", r.pass_clock},
          {"frames", r.frames}};
}

SuiteRecord record_from_json(const Json& j, const std::string& where) {
  try {
    SuiteRecord r;
    r.job = j.at("job").get<std::size_t>();
    r.id = j.at("id").get<std::string>();
    r.manifest = j.at("manifest").get<std::string>();
    r.study = j.at("study").get<std::string>();
    r.effect = j.at("effect").get<std::string>();
    r.scene = j.at("scene").get<std::string>();
    r.family = j.at("family").get<std::string>();
    r.label = j.at("label").get<std::string>();
    r.curve = j.at("curve").get<bool>();
    r.backend = j.at("backend").get<std::string>();
    r.settings = j.at("settings");
    r.width = j.at("width").get<int>();
    r.height = j.at("height").get<int>();
    r.repeats = j.at("repeats").get<int>();
    r.cost_ms = spread_from(j.at("cost_ms"));
    r.total_ms = spread_from(j.at("total_ms"));
    for (const Json& p : j.at("passes")) r.passes.push_back({p.at("name").get<std::string>(), spread_from(p)});
    r.metrics = j.at("metrics").get<std::map<std::string, double>>();
    r.error_metric = j.at("error_metric").get<std::string>();
    r.error = j.at("error").is_null() ? std::nan("") : j.at("error").get<double>();  // NaN is written as null
    r.image = j.at("image").get<std::string>();
    const Json files = j.value("files", Json::object());  // absent before digests were recorded
    for (const auto& [path, d] : files.items())
      r.files[path] = {d.at("bytes").get<std::uintmax_t>(), d.at("xxh3").get<std::string>()};
    r.reference = j.at("reference").get<std::string>();
    r.device = j.at("device").get<std::string>();
    r.pass_clock = j.value("pass_clock", std::string("gpu_query"));
    r.frames = j.value("frames", 0);  // records from before sequence studies are still frames  // records from before the key timed by queries
    return r;
  } catch (const Json::exception& e) {
    throw InputError(where + ": not a suite result record (" + e.what() + ")");
  }
}

}  // namespace duo::suite
