#pragma once
// FLIP: a perceptual difference between a reference and a test image, per pixel
// in [0, 1] (0 = indistinguishable when flipping between them).
//   LDR-FLIP: Andersson et al., "FLIP: A Difference Evaluator for Alternating
//             Images", HPG 2020.
//   HDR-FLIP: Andersson et al., "Visualizing Errors in Rendered High Dynamic Range
//             Images", Eurographics 2021 (short paper): the maximum of LDR-FLIP
//             over a range of exposures, each tone-mapped.
// Reference implementation: github.com/NVlabs/flip (the mean of its map is the
// value these functions match; tests/common/flip_test.cpp checks it).
//
// Input convention. duorender images are linear radiance (R, G, B), row 0 at top.
//   LDR-FLIP evaluates what a viewer sees in duorender's PNG: each channel clamped
//   to [0, 1] (the PNG operator is clamp + sRGB encoding, tonemap_srgb in
//   common/image/image_io.h). The reference decodes an sRGB PNG back to linear
//   before it starts, so passing the clamped linear values here equals passing the
//   PNG to the reference, up to the PNG's 8-bit quantisation.
//   HDR-FLIP takes the linear radiance as it is (values above 1 included).
// The map is row-major like Image, one float per pixel. Both images must have
// R, G, B and the same size (InputError otherwise).
#include <optional>
#include <string>
#include <vector>

#include "common/image/image.h"
#include "common/metrics/metric.h"

namespace duo {

// The tone mappers HDR-FLIP may apply after each exposure (the reference's set).
enum class FlipToneMapper {
  aces,      // Narkowicz's ACES fit with the 0.6 pre-exposure cancelled (reference default)
  reinhard,  // c / (1 + luminance(c))
  hable,     // Hable's filmic curve ("Uncharted 2"), reference coefficients
};

struct FlipOptions {
  // Viewing condition, pixels per degree of visual angle, > 0. The default is the
  // reference's: 0.7 m from a 0.7 m wide, 3840-pixel-wide screen.
  double pixels_per_degree = 67.02;

  // HDR-FLIP only. Exposures are in stops (the image is multiplied by 2^exposure).
  // Unset = computed from the reference as the reference implementation does: the
  // start exposure maps the brightest reference luminance, the stop exposure the
  // median reference luminance, to 0.85 after the tone mapper.
  std::optional<double> start_exposure;  // stops
  std::optional<double> stop_exposure;   // stops, >= start_exposure
  // Exposures evaluated, evenly spaced from start to stop inclusive; >= 1 (1 = the
  // start exposure only). Unset = max(2, ceil(stop − start)), about one a stop
  // (the reference's default).
  std::optional<int> exposures;
  FlipToneMapper tone_mapper = FlipToneMapper::aces;
};

// One line naming every option, for reports.
std::string to_string(const FlipOptions& options);

// Per-pixel LDR-FLIP of the images' R, G, B clamped to [0, 1].
std::vector<float> ldr_flip_map(const Image& reference, const Image& test, const FlipOptions& options = {});

// Per-pixel HDR-FLIP of the images' linear R, G, B.
std::vector<float> hdr_flip_map(const Image& reference, const Image& test, const FlipOptions& options = {});

// The exposure range HDR-FLIP uses for this reference and these options.
struct FlipExposures {
  double start = 0.0, stop = 0.0;  // stops
  int count = 2;
};
FlipExposures flip_exposures(const Image& reference, const FlipOptions& options = {});

// Metric entries: value = mean of the map over input.mask (empty = every pixel),
// error_map = the map; pixels_per_degree comes from the input, the rest is default.
MetricResult ldr_flip(const MetricInput& input);
MetricResult hdr_flip(const MetricInput& input);

}  // namespace duo
