#include "common/report/comparison_report.h"

#include <cmath>
#include <cstdio>

#include "common/metrics/beauty_metrics.h"

namespace duo {
namespace {

using Json = nlohmann::json;

// ±inf stays a number in memory (PSNR of identical images is +inf, and passes a
// --fail psnr<30 as it should); nlohmann writes it to the file as null, as JSON
// has no infinity. NaN is no measurement: null.
Json number(double v) { return std::isnan(v) ? Json() : Json(v); }
Json number(const std::optional<double>& v) { return v ? number(*v) : Json(); }

// Render metadata, without the scene description (it is for machines, and long).
Json render_info(const Image& image) {
  Json info = Json::object();
  for (const auto& [key, value] : image.metadata)
    if (key != "camera" && key != "lights" && key != "objects") info[key] = value;
  return info;
}

Json bins(const std::vector<ArtefactBin>& bins, const char* lower, const char* upper) {
  Json out = Json::array();
  for (const ArtefactBin& b : bins)
    out.push_back({{lower, number(b.lower)}, {upper, number(b.upper)}, {"pixels", b.pixels},
                   {"acne_rate", b.acne_rate}, {"leak_rate", b.leak_rate}});
  return out;
}

std::string describe(const Image& image) {
  auto get = [&](const char* key) {
    auto it = image.metadata.find(key);
    return it == image.metadata.end() ? std::string("?") : it->second;
  };
  if (image.metadata.find("backend") == image.metadata.end()) return "image without render metadata";
  return get("backend") + " (" + get("total_ms") + " ms on " + get("device") + ")";
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

Json comparison_json(const Comparison& c, const Image& reference, const Image& test) {
  Json j;
  j["width"] = c.width;
  j["height"] = c.height;
  j["mask"] = {{"spec", c.mask.spec}, {"pixels_compared", c.mask.pixels_compared},
               {"pixels_excluded", c.mask.pixels_excluded}, {"nonfinite_pixels", c.mask.nonfinite_pixels}};
  j["beauty"] = Json::object();
  for (const auto& [name, value] : c.beauty) j["beauty"][name] = number(value);
  if (c.objectid_agreement) j["objectid_agreement"] = *c.objectid_agreement;
  if (!c.materials.empty()) {
    j["materials"] = Json::object();
    for (const MaterialError& m : c.materials) {
      Json& entry = j["materials"][m.material];
      entry["pixels"] = m.pixels;
      for (const auto& [name, value] : m.metrics) entry[name] = number(value);
    }
  }
  if (!c.shadows.empty()) {
    j["shadow"] = Json::object();
    for (const ShadowArtefacts& s : c.shadows)
      j["shadow"][s.light] = {{"facing_pixels", s.facing_pixels},
                              {"interior_pixels", s.interior_pixels},
                              {"edge_pixels", s.edge_pixels},
                              {"acne_rate", s.acne_rate},
                              {"leak_rate", s.leak_rate},
                              {"edge_error_rate", s.edge_error_rate},
                              {"lit_deficit", number(s.lit_deficit)},
                              {"shadow_excess", number(s.shadow_excess)},
                              {"visibility_rmse", s.visibility_rmse},
                              {"boundary_p50_px", number(s.boundary_p50_px)},
                              {"boundary_p95_px", number(s.boundary_p95_px)},
                              {"boundary_mean_px", number(s.boundary_mean_px)},
                              {"boundary_hausdorff_px", number(s.boundary_hausdorff_px)},
                              {"by_ndotl", bins(s.by_ndotl, "ndotl_min", "ndotl_max")},
                              {"by_boundary_distance", bins(s.by_boundary_distance, "distance_min_px", "distance_max_px")}};
  }
  if (c.ao)
    j["ao"] = {{"pixels", c.ao->pixels},
               {"rmse", c.ao->rmse},
               {"bias", c.ao->bias},
               {"over_occlusion_rate", c.ao->over_occlusion_rate},
               {"missing_occlusion_rate", c.ao->missing_occlusion_rate},
               {"halo_band_pixels", c.ao->halo_band_pixels},
               {"halo_rate", number(c.ao->halo_rate)}};
  if (c.reflection) j["reflection"] = {{"pixels", c.reflection->pixels}, {"rmse", c.reflection->rmse}, {"flip", c.reflection->flip}};
  if (c.reference_noise)
    j["reference_noise"] = {{"grey_mse", c.reference_noise->grey_mse},
                            {"mse_floor", c.reference_noise->mse_floor},
                            {"noise_corrected_mse", c.reference_noise->noise_corrected_mse},
                            {"within_floor", c.reference_noise->within_floor}};
  Json definitions = Json::object();
  for (const MetricDefinition& m : beauty_metrics()) definitions["beauty." + m.name] = m.formula;
  for (const auto& [key, text] : kShadowDefinitions) definitions["shadow." + key] = text;
  for (const auto& [key, text] : kAoDefinitions) definitions[key] = text;
  definitions["materials"] =
      "per material of the reference's scene description: beauty mae, rmse, relmse over its objects' compared "
      "pixels, and flip as the mean of the FLIP map there";
  definitions["reference_noise.grey_mse"] = "mean of (grey_test − grey_reference)², grey = (R+G+B)/3, over the compared pixels";
  definitions["reference_noise.mse_floor"] =
      "mean of the reference's variance channel (variance of each pixel's mean of grey) over the compared pixels: "
      "the grey MSE a perfect test would score against this reference";
  definitions["reference_noise.noise_corrected_mse"] = "grey_mse − mse_floor: the test's own squared error, unbiased";
  definitions["reference_noise.within_floor"] =
      "noise_corrected_mse ≤ mse_floor: the reference's noise is as large as the difference, so beauty metrics "
      "(FLIP included) rank noise here; render the reference with more samples";
  j["definitions"] = definitions;
  j["reference"] = render_info(reference);
  j["test"] = render_info(test);
  return j;
}

std::string comparison_summary(const Comparison& c, const Image& reference, const Image& test) {
  std::string s;
  s += "reference: " + describe(reference) + "\n";
  s += "test:      " + describe(test) + "\n";
  s += "pixels compared: " + std::to_string(c.mask.pixels_compared) + " (mask " + c.mask.spec + ")";
  if (c.mask.nonfinite_pixels) s += ", " + std::to_string(c.mask.nonfinite_pixels) + " non-finite excluded";
  s += "\n";
  if (c.objectid_agreement) s += "objectid agreement: " + format("%.4f %%", 100.0 * *c.objectid_agreement) + "\n";
  s += "beauty:";
  for (const auto& [name, value] : c.beauty) s += " " + name + " " + format("%.5g", value);
  s += "\n";
  for (const ShadowArtefacts& sh : c.shadows) {
    s += "shadow " + sh.light + ": acne " + format("%.3f %%", 100.0 * sh.acne_rate) + ", leak " +
         format("%.3f %%", 100.0 * sh.leak_rate) + " of " + std::to_string(sh.interior_pixels) +
         " interior pixels (3+ px from the reference's shadow edge); edge error " +
         format("%.3f %%", 100.0 * sh.edge_error_rate) + " of " + std::to_string(sh.edge_pixels) + " edge pixels\n";
    s += "  lit deficit " + (sh.lit_deficit ? format("%.4f", *sh.lit_deficit) : std::string("-")) +
         ", shadow excess " + (sh.shadow_excess ? format("%.4f", *sh.shadow_excess) : std::string("-"));
    if (sh.boundary_p50_px)
      s += ", boundary p50 " + format("%.1f px", *sh.boundary_p50_px) + ", p95 " + format("%.1f px", *sh.boundary_p95_px) +
           " (Hausdorff " + format("%.1f px", *sh.boundary_hausdorff_px) + ")";
    s += "\n";
  }
  if (c.ao)
    s += "ao: rmse " + format("%.4f", c.ao->rmse) + ", bias " + format("%+.4f", c.ao->bias) + ", over-occlusion " +
         format("%.3f %%", 100.0 * c.ao->over_occlusion_rate) + " of " + std::to_string(c.ao->pixels) + " pixels, halo " +
         (c.ao->halo_rate ? format("%.3f %%", 100.0 * *c.ao->halo_rate) : std::string("-")) + " of " +
         std::to_string(c.ao->halo_band_pixels) + " halo-band pixels\n";
  if (c.reflection)
    s += "reflection: flip " + format("%.4f", c.reflection->flip) + ", rmse " + format("%.4f", c.reflection->rmse) +
         " (glint-dominated) over " + std::to_string(c.reflection->pixels) + " reflective pixels\n";
  for (const MaterialError& m : c.materials) {
    s += "material " + m.material + " (" + std::to_string(m.pixels) + " px):";
    for (const auto& [name, value] : m.metrics) s += " " + name + " " + format("%.5g", value);
    s += "\n";
  }
  if (c.reference_noise)
    s += "reference noise: grey MSE " + format("%.4g", c.reference_noise->grey_mse) + ", its floor " +
         format("%.4g", c.reference_noise->mse_floor) + ", noise-corrected " +
         format("%.4g", c.reference_noise->noise_corrected_mse) +
         (c.reference_noise->within_floor ? " — within the reference's noise floor: its noise, not the test, dominates "
                                            "the beauty metrics; render the reference with more samples\n"
                                          : " (above the floor)\n");
  return s;
}

}  // namespace duo
