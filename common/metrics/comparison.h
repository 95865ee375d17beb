#pragma once
// The comparison of a test image (e.g. the rasterizer's) against a reference (the
// ray tracer's): everything `duorender compare` reports.
//   beauty.<metric>   every metric of beauty_metrics() over the mask
//   objectid_agreement  fraction of all pixels whose objectid is equal (0 = 0 counts)
//   shadow.<light>    shadow_artefacts.h, when both images have visibility channels
//                     and the reference carries its scene description
//   ao, reflection    ao_artefacts.h, when both images have the channels
//   materials         mae, rmse, relmse and flip per material, over the mask's
//                     pixels of the objects that have it (the reference's
//                     scene description names them): e.g. one roughness each
// Pixels with a non-finite value in either image are counted, zeroed for the
// spatial filters and left out of the mask.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/image/image.h"
#include "common/metrics/ao_artefacts.h"
#include "common/metrics/pixel_mask.h"
#include "common/metrics/shadow_artefacts.h"

namespace duo {

// What a comparison computes, by name: each beauty metric (beauty_metrics()),
// and the analyses objectid, shadow, ao, reflection and noise (the
// reference's noise floor). Empty: everything.
struct MetricSelection {
  std::vector<std::string> names;
  // Throws InputError naming the valid names when one is unknown.
  static MetricSelection parse(const std::string& comma_separated);
  bool wants(const std::string& name) const;
  static std::vector<std::string> every_name();
};

struct CompareOptions {
  MaskSpec mask;                     // default: same-object when both have objectid
  double pixels_per_degree = 67.02;  // FLIP's viewing condition
  MetricSelection metrics = {};      // default: every metric and analysis
};

struct MaskSummary {
  std::string spec;                 // MaskSpec::to_string()
  std::size_t pixels_compared = 0;
  std::size_t pixels_excluded = 0;  // by the mask or as non-finite
  std::size_t nonfinite_pixels = 0; // pixels with a NaN or ±inf in either image
};

// What a noisy reference's own error costs the comparison, from its
// `variance` channel (the variance of each pixel's mean of grey = (R+G+B)/3:
// the path tracer writes it). E[(T − R)²] = (T − truth)² + Var R, so the grey
// MSE a perfect test would score is the mean of that variance: the floor.
// (Grey, not per channel: the channels' noise is correlated, and the variance
// channel is of their mean.)
struct ReferenceNoise {
  double grey_mse = 0.0;             // mean of (grey_t − grey_r)² over the compared pixels
  double mse_floor = 0.0;            // mean reference variance over the compared pixels
  double noise_corrected_mse = 0.0;  // grey_mse − mse_floor (negative: the floor's own noise)
  bool within_floor = false;         // noise_corrected_mse ≤ mse_floor: the reference's noise is as large as the difference
};

// The beauty error over one material's pixels.
struct MaterialError {
  std::string material;
  std::size_t pixels = 0;
  std::vector<std::pair<std::string, double>> metrics;  // mae, rmse, relmse, flip (when computed)
};

struct Comparison {
  int width = 0, height = 0;
  MaskSummary mask;
  PixelMask compared;  // the pixels every number is over (the mask, less non-finite pixels)
  std::vector<std::pair<std::string, double>> beauty;  // beauty_metrics() order
  std::vector<float> abs_error_map;  // per pixel, mean |t − r| over R, G, B (all pixels); empty without mae
  std::vector<float> flip_map;       // per pixel LDR-FLIP (all pixels); empty without flip
  std::optional<double> objectid_agreement;
  std::vector<ShadowArtefacts> shadows;
  std::optional<AoErrors> ao;
  std::optional<ReflectionErrors> reflection;
  std::optional<ReferenceNoise> reference_noise;  // when the reference has a variance channel
  std::vector<MaterialError> materials;  // by material name, those with compared pixels

  double beauty_value(const std::string& metric) const;  // InputError when unknown
};

// Throws SizeMismatchError when sizes differ, InputError when a needed channel
// is absent or the mask selects no pixel.
Comparison compare_images(const Image& reference, const Image& test, const CompareOptions& options = {});

}  // namespace duo
