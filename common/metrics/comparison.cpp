#include "common/metrics/comparison.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "common/render/channels.h"
#include "common/metrics/beauty_metrics.h"
#include "common/util/error.h"

namespace duo {
namespace {

// `image` with every non-finite value zeroed, flagging the pixels that had one:
// `image` itself when it has none, else a copy of it kept in `copy`.
const Image& zero_nonfinite(const Image& image, std::optional<Image>& copy, std::vector<std::uint8_t>& bad) {
  const FloatBuffer& in = image.data();
  if (std::all_of(in.begin(), in.end(), [](float v) { return std::isfinite(v); })) return image;
  Image& out = copy.emplace(image);
  const int channels = out.channel_count();
  FloatBuffer& data = out.data();
  for (std::size_t p = 0; p < bad.size(); ++p)
    for (int c = 0; c < channels; ++c) {
      float& v = data[p * channels + c];
      if (!std::isfinite(v)) v = 0.0f, bad[p] = 1;
    }
  return out;
}

constexpr const char* kAnalyses[] = {"objectid", "shadow", "ao", "reflection", "noise", "materials"};

}  // namespace

std::vector<std::string> MetricSelection::every_name() {
  std::vector<std::string> names;
  for (const MetricDefinition& m : beauty_metrics()) names.push_back(m.name);
  for (const char* a : kAnalyses) names.emplace_back(a);
  return names;
}

MetricSelection MetricSelection::parse(const std::string& list) {
  MetricSelection selection;
  if (list.empty() || list == "all") return selection;
  const std::vector<std::string> valid = every_name();
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, end - start);
    if (std::find(valid.begin(), valid.end(), name) == valid.end()) {
      std::string names;
      for (const std::string& v : valid) names += (names.empty() ? "" : ", ") + v;
      throw InputError("--metrics " + list + ": unknown name '" + name + "' (all, or a comma-separated list of: " +
                       names + ")");
    }
    selection.names.push_back(name);
    start = end + 1;
  }
  return selection;
}

namespace {

// The beauty error over each material's pixels: the per-pixel metrics
// recomputed on the material's part of the mask, FLIP as the mean of its map there.
std::vector<MaterialError> material_errors(const MetricInput& input, const SceneDescription& scene,
                                           const std::vector<float>& flip_map) {
  std::map<std::string, std::vector<std::uint32_t>> ids_of;
  for (const auto& [id, object] : scene.objects) ids_of[object.material].push_back(id);
  std::vector<MaterialError> out;
  for (const auto& [material, ids] : ids_of) {
    PixelMask mask = objects_mask(input.reference, input.test, ids);
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] && input.mask[i];
    MaterialError e{material, mask_count(mask), {}};
    if (e.pixels == 0) continue;
    const MetricInput part{input.reference, input.test, mask, input.pixels_per_degree};
    for (const MetricDefinition& metric : beauty_metrics())
      if (metric.name == "mae" || metric.name == "rmse" || metric.name == "relmse")
        e.metrics.emplace_back(metric.name, metric.compute(part).value);
    if (!flip_map.empty()) {
      double sum = 0.0;
      for (std::size_t i = 0; i < mask.size(); ++i) sum += mask[i] ? double(flip_map[i]) : 0.0;
      e.metrics.emplace_back("flip", sum / double(e.pixels));
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

bool MetricSelection::wants(const std::string& name) const {
  return names.empty() || std::find(names.begin(), names.end(), name) != names.end();
}

double Comparison::beauty_value(const std::string& metric) const {
  for (const auto& [name, value] : beauty)
    if (name == metric) return value;
  throw InputError("no beauty metric '" + metric + "'");
}

Comparison compare_images(const Image& reference_in, const Image& test_in, const CompareOptions& options) {
  if (reference_in.width() != test_in.width() || reference_in.height() != test_in.height())
    throw SizeMismatchError("images differ in size: " + std::to_string(reference_in.width()) + "x" +
                            std::to_string(reference_in.height()) + " vs " + std::to_string(test_in.width()) + "x" +
                            std::to_string(test_in.height()));
  for (const std::string& c : channels::beauty)
    if (!reference_in.has_channel(c) || !test_in.has_channel(c))
      throw InputError("both images need channels R, G, B; one lacks '" + c + "'");
  const std::size_t n = std::size_t(reference_in.width()) * reference_in.height();
  std::vector<std::uint8_t> nonfinite(n, 0);
  std::optional<Image> reference_copy, test_copy;  // only made when an image has a non-finite value
  const Image& reference = zero_nonfinite(reference_in, reference_copy, nonfinite);
  const Image& test = zero_nonfinite(test_in, test_copy, nonfinite);

  Comparison c;
  c.width = reference.width();
  c.height = reference.height();
  PixelMask mask = build_mask(options.mask, reference, test);
  for (std::size_t i = 0; i < n; ++i) mask[i] = mask[i] && !nonfinite[i];
  c.mask = {options.mask.to_string(), mask_count(mask), n - mask_count(mask), mask_count(nonfinite)};
  if (c.mask.pixels_compared == 0) throw InputError("--mask " + c.mask.spec + ": selects no pixel to compare");
  c.compared = mask;

  const MetricInput input{reference, test, mask, options.pixels_per_degree};
  const MetricSelection& wanted = options.metrics;
  for (const MetricDefinition& metric : beauty_metrics()) {
    if (!wanted.wants(metric.name)) continue;
    MetricResult r = metric.compute(input);
    c.beauty.emplace_back(metric.name, r.value);
    if (metric.name == "mae") c.abs_error_map = std::move(r.error_map);
    else if (metric.name == "flip") c.flip_map = std::move(r.error_map);
  }

  if (wanted.wants("objectid") && reference.has_channel(channels::objectid) && test.has_channel(channels::objectid)) {
    const int ir = reference.channel(channels::objectid), it = test.channel(channels::objectid);
    std::size_t agree = 0;
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) agree += reference.at(x, y, ir) == test.at(x, y, it);
    c.objectid_agreement = double(agree) / double(n);
  }
  if (wanted.wants("shadow"))
    if (const std::optional<SceneDescription> scene = read_scene_description(reference_in))
      c.shadows = analyse_shadows(reference, test, mask, *scene);
  if (wanted.wants("ao")) c.ao = analyse_ao(reference, test, mask);
  if (wanted.wants("reflection")) c.reflection = analyse_reflection(reference, test, mask, options.pixels_per_degree);
  if (wanted.wants("materials") && reference.has_channel(channels::objectid) && test.has_channel(channels::objectid))
    if (const std::optional<SceneDescription> scene = read_scene_description(reference_in))
      c.materials = material_errors(input, *scene, c.flip_map);
  if (wanted.wants("noise") && reference.has_channel("variance")) {
    const int v = reference.channel("variance");
    double variance = 0.0, squared = 0.0;
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        if (!mask[std::size_t(y) * c.width + x]) continue;
        variance += reference.at(x, y, v);
        double d = 0.0;
        for (int k = 0; k < 3; ++k) d += (double(test.at(x, y, k)) - double(reference.at(x, y, k))) / 3.0;
        squared += d * d;
      }
    ReferenceNoise noise;
    noise.grey_mse = squared / double(c.mask.pixels_compared);
    noise.mse_floor = variance / double(c.mask.pixels_compared);
    noise.noise_corrected_mse = noise.grey_mse - noise.mse_floor;
    noise.within_floor = noise.noise_corrected_mse <= noise.mse_floor;
    c.reference_noise = noise;
  }
  return c;
}

}  // namespace duo
