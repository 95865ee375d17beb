#pragma once
// A shadow filter: how the lighting pass turns a light's shadow map into its
// visibility in [0, 1]. Each filter is one file in this folder beside its
// GLSL, plus one line in shadow_filters.cpp; nothing else in the rasterizer
// names a filter (Mitsuba 3's plugins: one file, one registration).
//
// A filter declares its settings (the generic reader checks them and sets
// each as the GLSL uniform it names) and its GLSL parts. Its last part
// defines the lookup the lighting pass calls, by the kind of map it reads:
//   depth maps:  float shadow_filter(ShadowParams s, ShadowCoord c)
//                (shadow_map.glsl; the receiver is already projected);
//   moment maps: float shadow_filter(int i, ShadowParams s, vec3 p, float lod)
//                inside #ifdef DUO_LIGHTING_PASS, and
//                vec4 shadow_filter_moments(float d, float dx, float dy)
//                inside #ifdef DUO_MOMENT_PASS: what the moment pass stores
//                for a caster at linear depth d with slopes dx, dy per texel.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "common/util/setting_spec.h"

namespace duo::raster {

namespace gl {
class Program;
}
struct VsmOptions;

enum class ShadowMapKind { Depth, Moments };

// The values a filter's settings were read as, by key.
class FilterValues {
 public:
  void set(const std::string& key, nlohmann::json value) { values_[key] = std::move(value); }
  bool has(std::string_view key) const { return values_.find(key) != values_.end(); }
  const nlohmann::json& at(std::string_view key) const;  // throws std::out_of_range naming the key
  double number(std::string_view key) const { return at(key).get<double>(); }
  int integer(std::string_view key) const { return at(key).get<int>(); }
  const std::map<std::string, nlohmann::json, std::less<>>& all() const { return values_; }

 private:
  std::map<std::string, nlohmann::json, std::less<>> values_;
};

// One of a filter's settings and the uniform it sets (int for an integer,
// float for a number; "" for none).
struct FilterSetting {
  SettingSpec spec = {};
  std::string uniform = {};
};

struct ShadowFilterType {
  std::string name = {};     // shadow.filter=<name>
  std::string summary = {};  // one line: what it does, its source
  ShadowMapKind map = ShadowMapKind::Depth;
  std::vector<FilterSetting> settings = {};
  std::vector<std::string_view> glsl = {};  // embedded sources, in order (shared parts first)
  // What reports show after the name: "3x3", "16 taps radius 1.5 texels"; "" for nothing.
  std::string (*describe)(const FilterValues&) = nullptr;

  // Moment maps only (raster/passes/moment_pass.h):
  std::vector<std::string> moment_formats = {};   // shadow.moments_format's choices, the first the default
  std::vector<std::string> moment_settings = {};  // the shared moment-map settings it reads beyond format, blur, mipmaps
  glm::vec4 (*far_moments)(const VsmOptions&) = nullptr;  // the moments of d = 1, where no caster is

  bool moments() const { return map == ShadowMapKind::Moments; }
  void set_uniforms(const gl::Program& program, const FilterValues& values) const;
};

// Every registered filter, in registration order (shadow_filters.cpp).
const std::vector<ShadowFilterType>& shadow_filters();
// The filter named `name`, or nullptr.
const ShadowFilterType* find_shadow_filter(std::string_view name);
// The filter named `name`; it must be registered (a programming error otherwise).
const ShadowFilterType& shadow_filter(std::string_view name);

// "vsm or evsm or msm": the filters that read `key`, for "only applies with" messages.
std::string filters_reading(std::string_view key);

}  // namespace duo::raster
