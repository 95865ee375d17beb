#include "common/report/comparison_page.h"

#include <cmath>

#include "common/metrics/ao_artefacts.h"
#include "common/metrics/beauty_metrics.h"
#include "common/metrics/shadow_artefacts.h"
#include "common/report/colormap.h"
#include "common/report/png_codec.h"
#include "common/util/error.h"

namespace duo {
namespace {

std::string metadata(const Image& image, const char* key, const std::string& fallback) {
  auto it = image.metadata.find(key);
  return it == image.metadata.end() ? fallback : it->second;
}

}  // namespace

ReportPage comparison_page(const Comparison& c, const nlohmann::json& json, const Image& reference, const Image& test) {
  ReportPage page;
  const std::string scene = metadata(reference, "scene", "");
  page.title = (scene.empty() ? std::string("comparison") : scene) + ": " + metadata(test, "backend", "test") +
               " against " + metadata(reference, "backend", "reference");
  page.comparison = json;
  page.reference = {metadata(reference, "backend", "reference") + " (reference)", &reference};
  page.test = {metadata(test, "backend", "test"), &test};
  // The maps' means over the compared pixels, as beauty.flip and beauty.mae are.
  const std::string compared = "compared pixels (mask " + c.mask.spec + ")";
  if (!c.flip_map.empty()) page.heatmaps.push_back({"LDR-FLIP", c.flip_map, c.width, c.height, 1.0f, c.compared, compared});
  if (!c.abs_error_map.empty())
    page.heatmaps.push_back(
        {"absolute error, mean over R, G, B", c.abs_error_map, c.width, c.height, 0.0f, c.compared, compared});
  for (const ShadowArtefacts& s : c.shadows)
    page.overlays.push_back({"shadow " + s.light + ": acne (ray tracer lit, raster shadowed), leaks and edge errors",
                             &test, s.classes, s.interior_pixels, s.edge_pixels});
  // One point per test render: its time and its FLIP, so pages of many jobs
  // (duorender report) plot a front; one alone draws no plot.
  if (auto ms = test.metadata.find("total_ms"); ms != test.metadata.end() && !c.flip_map.empty())
    page.speed_vs_error.push_back(
        {metadata(test, "raster.shadow", metadata(test, "backend", "test")), metadata(test, "backend", "test"),
         std::stod(ms->second), c.beauty_value("flip"), ""});
  page.error_metric = "beauty.flip";
  for (const MetricDefinition& m : beauty_metrics()) page.definitions.emplace_back("beauty." + m.name, m.formula);
  for (const auto& [term, text] : kShadowDefinitions) page.definitions.emplace_back("shadow." + term, text);
  if (c.ao || c.reflection)
    for (const auto& d : kAoDefinitions) page.definitions.push_back(d);
  return page;
}

std::vector<std::uint8_t> flip_heatmap_png(const Comparison& c) {
  if (c.flip_map.empty()) throw InputError("the FLIP heat map needs the flip metric (--metrics ...,flip)");
  return encode_png(magma_image(c.flip_map, c.width, c.height, 1.0f));
}

}  // namespace duo
