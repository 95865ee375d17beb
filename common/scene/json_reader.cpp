#include "common/scene/json_reader.h"

#include <cmath>

#include "common/util/error.h"

namespace duo {

namespace {
std::string type_name(const nlohmann::json& v) { return v.is_null() ? "null" : v.type_name(); }
}  // namespace

void json_fail(const std::filesystem::path& file, const std::string& path, const std::string& what) {
  throw InputError(file.string() + ": " + (path.empty() ? "/" : path) + ": " + what);
}

float json_number(const nlohmann::json& v, const std::string& path, const std::filesystem::path& file) {
  if (!v.is_number()) json_fail(file, path, "expected a number, got " + type_name(v));
  const double d = v.get<double>();
  // Values past float range would become infinities in the flattened scene.
  if (!std::isfinite(d) || std::abs(d) > 3.0e38) json_fail(file, path, "number is not finite as a float");
  return float(d);
}

glm::vec3 json_vec3(const nlohmann::json& v, const std::string& path, const std::filesystem::path& file) {
  if (!v.is_array() || v.size() != 3) json_fail(file, path, "expected an array of 3 numbers");
  return {json_number(v[0], path + "/0", file), json_number(v[1], path + "/1", file),
          json_number(v[2], path + "/2", file)};
}

JsonObject::JsonObject(const nlohmann::json& value, std::string path, const std::filesystem::path& file)
    : value_(value), path_(std::move(path)), file_(file) {
  if (!value_.is_object()) json_fail(file_, path_, "expected an object, got " + type_name(value_));
}

const nlohmann::json& JsonObject::required(const std::string& key) {
  if (!value_.contains(key)) fail(key, "missing field");
  read_.insert(key);
  return value_[key];
}

std::string JsonObject::string(const std::string& key) {
  const nlohmann::json& v = required(key);
  if (!v.is_string()) fail(key, "expected a string, got " + type_name(v));
  return v.get<std::string>();
}

float JsonObject::number(const std::string& key) { return json_number(required(key), child_path(key), file_); }
float JsonObject::number(const std::string& key, float fallback) { return has(key) ? number(key) : fallback; }

int JsonObject::integer(const std::string& key) {
  const nlohmann::json& v = required(key);
  if (!v.is_number_integer()) fail(key, "expected an integer, got " + (v.is_number() ? v.dump() : type_name(v)));
  const auto i = v.get<std::int64_t>();
  if (i < -(1 << 30) || i > (1 << 30)) fail(key, "integer out of range: " + v.dump());
  return int(i);
}
int JsonObject::integer(const std::string& key, int fallback) { return has(key) ? integer(key) : fallback; }

nlohmann::json JsonObject::setting(const SettingSpec& spec) {
  if (!has(spec.key) && !spec.required) return spec.fallback;
  const nlohmann::json& v = required(spec.key);  // "missing field" when absent
  const std::string fault = setting_fault(spec, v);
  if (!fault.empty()) fail(spec.key, fault + ", got " + (v.is_string() ? v.get<std::string>() : v.dump()));
  return v;
}

glm::vec3 JsonObject::vec3(const std::string& key) { return json_vec3(required(key), child_path(key), file_); }
glm::vec3 JsonObject::vec3(const std::string& key, glm::vec3 fallback) { return has(key) ? vec3(key) : fallback; }

JsonObject JsonObject::object(const std::string& key) { return JsonObject(required(key), child_path(key), file_); }

void JsonObject::reject_unknown_keys() const {
  for (const auto& item : value_.items())
    if (!read_.count(item.key())) fail(item.key(), "unknown key");
}

void JsonObject::fail(const std::string& key, const std::string& what) const { json_fail(file_, child_path(key), what); }
void JsonObject::fail_at(const std::string& path, const std::string& what) const { json_fail(file_, path, what); }

}  // namespace duo
