// FLIP (flip.h). Per pixel, for a reference and a test image in linear RGB [0, 1]:
//   ΔEc = colour difference of the CSF-filtered images (flip_color.cpp)
//   ΔEf = feature (edge and point) difference (flip_feature.cpp)
//   FLIP = ΔEc^(1 − ΔEf)                       (Andersson et al., HPG 2020)
// HDR-FLIP = max over exposures e of LDR-FLIP(tonemap(2^e · ref), tonemap(2^e · test)),
// e evenly spaced over [start, stop] (Andersson et al., EG 2021).
#include "common/metrics/flip.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <span>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/metrics/flip_pipeline.h"
#include "common/metrics/pixel_reduce.h"
#include "common/util/error.h"

namespace duo {
namespace {

void check_inputs(const Image& reference, const Image& test, const FlipOptions& options) {
  if (reference.width() != test.width() || reference.height() != test.height())
    throw InputError("FLIP: images differ in size: " + std::to_string(reference.width()) + "x" +
                     std::to_string(reference.height()) + " vs " + std::to_string(test.width()) + "x" +
                     std::to_string(test.height()));
  if (!(options.pixels_per_degree > 0.0))
    throw InputError("FLIP: pixels_per_degree must be > 0, got " + std::to_string(options.pixels_per_degree));
}

// LDR-FLIP of two images, each through `tone` into [0, 1], each pixel's
// value passed to combine(i, flip), in the workspace's planes.
template <class Combine>
void flip_of(const Image& ref, const Image& test, const flip::ToneStage& tone, double ppd, flip::Workspace& ws,
             Combine combine) {
  // 1. RGB in [0, 1] → YCxCz.
  flip::opponent_from_image(ref, tone, ws.reference);
  flip::opponent_from_image(test, tone, ws.test);
  // 2. Colour and feature differences.
  flip::color_difference(ws, ppd);
  flip::feature_difference(ws, ppd);
  // 3. FLIP = ΔEc^(1 − ΔEf): features raise the colour error towards 1.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ws.color.size()), [&](const tbb::blocked_range<std::size_t>& s) {
    for (std::size_t i = s.begin(); i < s.end(); ++i) combine(i, std::pow(ws.color[i], 1.0f - ws.feature[i]));
  });
}

// Tone curves as (a·c² + b·c + c0) / (d·c² + e·c + f) per channel, the reference's
// coefficients; Reinhard's curve maps by luminance instead, but its exposure range
// uses the per-channel form c / (1 + c), as the reference's does.
struct Curve {
  float a, b, c, d, e, f;
};
Curve curve(FlipToneMapper tm) {
  switch (tm) {
    case FlipToneMapper::reinhard: return {0.0f, 1.0f, 0.0f, 0.0f, 1.0f, 1.0f};
    case FlipToneMapper::hable: return {0.231683f, 0.013791f, 0.0f, 0.18f, 0.3f, 0.018f};
    case FlipToneMapper::aces: break;
  }
  return {0.6f * 0.6f * 2.51f, 0.6f * 0.03f, 0.0f, 0.6f * 0.6f * 2.43f, 0.6f * 0.59f, 0.14f};
}

float luminance(const float* rgb) { return 0.2126f * rgb[0] + 0.7152f * rgb[1] + 0.0722f * rgb[2]; }

// HDR-FLIP's stage for one exposure: 2^exposure, then the tone mapper.
flip::ToneStage exposure_stage(double exposure, FlipToneMapper tm) {
  flip::ToneStage t;
  t.scale = float(std::exp2(exposure));
  if (tm == FlipToneMapper::reinhard) {
    t.curve = flip::ToneStage::Curve::reinhard;
    return t;
  }
  const Curve k = curve(tm);
  t.curve = flip::ToneStage::Curve::rational;
  t.a = k.a, t.b = k.b, t.c0 = k.c, t.d = k.d, t.e = k.e, t.f = k.f;
  return t;
}

const char* name(FlipToneMapper tm) {
  switch (tm) {
    case FlipToneMapper::reinhard: return "reinhard";
    case FlipToneMapper::hable: return "hable";
    case FlipToneMapper::aces: break;
  }
  return "aces";
}

MetricResult masked_mean(std::vector<float> map, const MetricInput& input) {
  const PixelMask& mask = input.mask;
  if (!mask.empty() && mask.size() != map.size())
    throw InputError("FLIP: mask has " + std::to_string(mask.size()) + " pixels, images " + std::to_string(map.size()));
  const double mean = masked_map_mean(map, mask);  // in pixel order, so the value does not depend on threading
  return {mean, std::move(map)};
}

FlipOptions options_for(const MetricInput& input) {
  FlipOptions o;
  o.pixels_per_degree = input.pixels_per_degree;
  return o;
}

}  // namespace

std::string to_string(const FlipOptions& o) {
  std::ostringstream s;
  s << "pixels_per_degree=" << o.pixels_per_degree << " start_exposure="
    << (o.start_exposure ? std::to_string(*o.start_exposure) : "auto") << " stop_exposure="
    << (o.stop_exposure ? std::to_string(*o.stop_exposure) : "auto")
    << " exposures=" << (o.exposures ? std::to_string(*o.exposures) : "auto") << " tone_mapper=" << name(o.tone_mapper);
  return s.str();
}

std::vector<float> ldr_flip_map(const Image& reference, const Image& test, const FlipOptions& options) {
  check_inputs(reference, test, options);
  std::vector<float> out(std::size_t(reference.width()) * reference.height());
  flip::Workspace ws;
  // What the PNG shows: each channel clamped to [0, 1] (ToneStage's default).
  flip_of(reference, test, flip::ToneStage{}, options.pixels_per_degree, ws,
          [&](std::size_t i, float v) { out[i] = v; });
  return out;
}

FlipExposures flip_exposures(const Image& reference, const FlipOptions& options) {
  FlipExposures e;
  if (!options.start_exposure || !options.stop_exposure) {
    // The exposure x at which the tone curve reaches 0.85: the positive root of
    // (a − t·d)x² + (b − t·e)x + (c − t·f) = 0.
    const Curve k = curve(options.tone_mapper);
    constexpr double t = 0.85;
    const double qa = k.a - t * k.d, qb = k.b - t * k.e, qc = k.c - t * k.f;
    const double x85 = qa == 0.0 ? -qc / qb : -0.5 * qb / qa + std::sqrt(0.25 * qb * qb / (qa * qa) - qc / qa);
    // Start: the brightest reference luminance maps to 0.85; stop: the median does
    // (upper median, std::nth_element at n/2, as the reference).
    const int r = reference.channel("R"), g = reference.channel("G"), b = reference.channel("B");
    std::vector<float> lum(std::size_t(reference.width()) * std::size_t(reference.height()));
    for (int y = 0; y < reference.height(); ++y)
      for (int x = 0; x < reference.width(); ++x) {
        const float rgb[3] = {reference.at(x, y, r), reference.at(x, y, g), reference.at(x, y, b)};
        lum[std::size_t(y) * std::size_t(reference.width()) + std::size_t(x)] = luminance(rgb);
      }
    const float ymax = lum.empty() ? 0.0f : *std::max_element(lum.begin(), lum.end());
    auto median = [](std::vector<float> v) {
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    };
    float ymedian = lum.empty() ? 0.0f : median(lum);
    // Where the reference would take log2 of infinity, duorender chooses instead:
    // a median of 0 (mostly black images) becomes the median of the positive
    // luminances; a reference with no positive luminance gets the range [0, 0].
    if (ymedian <= 0.0f && ymax > 0.0f) {
      std::vector<float> positive;
      std::copy_if(lum.begin(), lum.end(), std::back_inserter(positive), [](float v) { return v > 0.0f; });
      ymedian = median(std::move(positive));
    }
    const double start = ymax > 0.0f ? std::log2(x85 / ymax) : 0.0;
    const double stop = ymax > 0.0f ? std::log2(x85 / ymedian) : 0.0;
    e.start = options.start_exposure.value_or(start);
    e.stop = options.stop_exposure.value_or(stop);
  } else {
    e.start = *options.start_exposure;
    e.stop = *options.stop_exposure;
  }
  if (!(e.start <= e.stop))
    throw InputError("FLIP: start_exposure " + std::to_string(e.start) + " is above stop_exposure " +
                     std::to_string(e.stop));
  if (options.exposures && *options.exposures < 1)
    throw InputError("FLIP: exposures must be >= 1, got " + std::to_string(*options.exposures));
  e.count = options.exposures.value_or(int(std::max(2.0, std::ceil(e.stop - e.start))));
  return e;
}

std::vector<float> hdr_flip_map(const Image& reference, const Image& test, const FlipOptions& options) {
  check_inputs(reference, test, options);
  const FlipExposures e = flip_exposures(reference, options);
  std::vector<float> out(std::size_t(reference.width()) * reference.height(), 0.0f);
  const double step = e.count > 1 ? (e.stop - e.start) / (e.count - 1) : 0.0;
  flip::Workspace ws;  // one for every exposure
  for (int i = 0; i < e.count; ++i) {
    // LDR-FLIP of both images exposed by 2^e, tone-mapped and clamped; each pixel keeps its maximum.
    flip_of(reference, test, exposure_stage(e.start + i * step, options.tone_mapper), options.pixels_per_degree, ws,
            [&](std::size_t k, float v) { out[k] = std::max(out[k], v); });
  }
  return out;
}

MetricResult ldr_flip(const MetricInput& input) {
  return masked_mean(ldr_flip_map(input.reference, input.test, options_for(input)), input);
}

MetricResult hdr_flip(const MetricInput& input) {
  return masked_mean(hdr_flip_map(input.reference, input.test, options_for(input)), input);
}

}  // namespace duo
