#include "common/report/comparison_report.h"

#include <cmath>
#include <cstdio>

namespace duo {
namespace {

nlohmann::json render_info(const Image& image) {
  nlohmann::json info = nlohmann::json::object();
  for (const auto& [key, value] : image.metadata) info[key] = value;
  return info;
}

std::string describe(const Image& image) {
  auto get = [&](const char* key) {
    auto it = image.metadata.find(key);
    return it == image.metadata.end() ? std::string("?") : it->second;
  };
  return get("backend") + " (" + get("total_ms") + " ms on " + get("device") + ")";
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

nlohmann::json comparison_json(const Comparison& c, const Image& reference, const Image& test) {
  nlohmann::json j;
  j["width"] = c.width;
  j["height"] = c.height;
  j["beauty"]["rmse"] = c.beauty_rmse;
  j["beauty"]["psnr"] = std::isfinite(c.beauty_psnr) ? nlohmann::json(c.beauty_psnr) : nlohmann::json();
  j["objectid_agreement"] = c.objectid_agreement;
  j["shadow"] = nlohmann::json::object();
  for (const ShadowComparison& s : c.shadows)
    j["shadow"][s.light] = {{"visibility_disagreement", s.visibility_disagreement}, {"pixels", s.pixels}};
  j["reference"] = render_info(reference);
  j["test"] = render_info(test);
  return j;
}

std::string comparison_summary(const Comparison& c, const Image& reference, const Image& test) {
  std::string s;
  s += "reference: " + describe(reference) + "\n";
  s += "test:      " + describe(test) + "\n";
  s += "objectid agreement: " + format("%.4f %%", 100.0 * c.objectid_agreement) + "\n";
  s += "beauty RMSE: " + format("%.5f", c.beauty_rmse) + "   PSNR: " +
       (std::isfinite(c.beauty_psnr) ? format("%.2f dB", c.beauty_psnr) : std::string("inf")) + "\n";
  for (const ShadowComparison& sh : c.shadows)
    s += "shadow " + sh.light + ": visibility disagrees on " + format("%.3f %%", 100.0 * sh.visibility_disagreement) +
         " of " + std::to_string(sh.pixels) + " same-object pixels\n";
  return s;
}

}  // namespace duo
