#pragma once
// Strict reading of a JSON document: every value is read through a JsonObject
// that knows its JSON path (e.g. /lights/2/direction), so every error names the
// file, the place and what is wrong, and keys nobody read are reported as errors.
#include <array>
#include <filesystem>
#include <set>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "common/util/setting_spec.h"

namespace duo {

class JsonObject {
 public:
  // Throws InputError unless `value` is an object.
  JsonObject(const nlohmann::json& value, std::string path, const std::filesystem::path& file);

  const std::string& path() const { return path_; }
  std::string child_path(const std::string& key) const { return path_ + "/" + key; }
  bool has(const std::string& key) const { return value_.contains(key); }
  const nlohmann::json& value() const { return value_; }
  const std::filesystem::path& file() const { return file_; }

  // Marks `key` read; throws when it is absent ("missing field").
  const nlohmann::json& required(const std::string& key);

  std::string string(const std::string& key);
  float number(const std::string& key);
  float number(const std::string& key, float fallback);
  int integer(const std::string& key);
  int integer(const std::string& key, int fallback);
  glm::vec3 vec3(const std::string& key);
  glm::vec3 vec3(const std::string& key, glm::vec3 fallback);
  JsonObject object(const std::string& key);
  // The value of spec.key, checked against `spec` with read_setting's words
  // ("FILE: /path/key: must be from 1 to 100"); the spec's default when
  // absent, or "missing field" when the spec is required.
  nlohmann::json setting(const SettingSpec& spec);

  // Throws on the first key that was never read: unknown keys are errors.
  void reject_unknown_keys() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  [[noreturn]] void fail_at(const std::string& path, const std::string& what) const;

 private:
  const nlohmann::json& value_;
  std::string path_;
  const std::filesystem::path& file_;
  std::set<std::string> read_;
};

// Reads a JSON number that must be finite.
float json_number(const nlohmann::json& value, const std::string& path, const std::filesystem::path& file);
// Reads [x, y, z] of finite numbers.
glm::vec3 json_vec3(const nlohmann::json& value, const std::string& path, const std::filesystem::path& file);
[[noreturn]] void json_fail(const std::filesystem::path& file, const std::string& path, const std::string& what);

}  // namespace duo
