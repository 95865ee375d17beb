#include "raster/passes/readback.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "common/render/channels.h"

namespace duo::raster {
namespace {

// One texture's share of the image: which image channel each of its
// components becomes (-1: none), box-averaged over scale × scale texels.
struct Source {
  GLuint texture = 0;
  bool integer = false;  // RG32UI: red, as a float, into channel[0]
  std::array<int, 4> channel = {-1, -1, -1, -1};
  int scale = 1;
  // Integer sources, channel[1]: covered / coverage_samples from the green, or
  // with coverage_samples = 0, 1 where the id (red) is not 0 (readback.h).
  int coverage_samples = 0;
};

// Copies each source into `image`, a strip of rows at a time through one
// small buffer: the strip stays in cache, and no texture-sized buffer is
// allocated, zeroed and faulted in per texture (which cost more than the
// copies themselves). GL's row 0 is the picture's bottom row.
void copy_into(Image& image, const std::vector<Source>& sources) {
  const int w = image.width(), h = image.height(), stride = image.channel_count();
  constexpr std::size_t kStripBytes = std::size_t(1) << 20;
  std::vector<float> strip;
  float* const out = image.data().data();
  for (const Source& source : sources) {
    const int k = source.scale, texel_floats = source.integer ? 2 : 4;
    const std::size_t row_floats = std::size_t(k * w) * std::size_t(texel_floats);
    const int rows = std::max(1, int(kStripBytes / (row_floats * sizeof(float) * std::size_t(k))));
    strip.resize(row_floats * std::size_t(k) * std::size_t(rows));
    const float inverse_area = 1.0f / float(k * k);
    for (int g0 = 0; g0 < h; g0 += rows) {
      const int n = std::min(rows, h - g0);
      const auto bytes = GLsizei(row_floats * std::size_t(k * n) * sizeof(float));
      if (source.integer)
        glGetTextureSubImage(source.texture, 0, 0, k * g0, 0, k * w, k * n, 1, GL_RG_INTEGER, GL_UNSIGNED_INT,
                             bytes, strip.data());
      else
        glGetTextureSubImage(source.texture, 0, 0, k * g0, 0, k * w, k * n, 1, GL_RGBA, GL_FLOAT, bytes, strip.data());
      for (int gy = g0; gy < g0 + n; ++gy) {
        float* const row = out + std::size_t(h - 1 - gy) * std::size_t(w) * std::size_t(stride);
        const float* const texels = strip.data() + std::size_t(k * (gy - g0)) * row_floats;
        for (int x = 0; x < w; ++x) {
          float* const pixel = row + std::size_t(x) * std::size_t(stride);
          if (source.integer) {  // the strip holds their bits
            const float* texel = texels + 2 * std::size_t(x);
            const auto id = std::bit_cast<std::uint32_t>(texel[0]);
            pixel[source.channel[0]] = float(id);
            if (source.channel[1] >= 0)
              pixel[source.channel[1]] = source.coverage_samples
                                             ? float(std::bit_cast<std::uint32_t>(texel[1])) / float(source.coverage_samples)
                                             : float(id != 0);
            continue;
          }
          for (int c = 0; c < 4; ++c) {
            const int channel = source.channel[std::size_t(c)];
            if (channel < 0) continue;
            if (k == 1) {
              pixel[channel] = texels[4 * std::size_t(x) + std::size_t(c)];
              continue;
            }
            float sum = 0.0f;
            for (int sy = 0; sy < k; ++sy)
              for (int sx = 0; sx < k; ++sx)
                sum += texels[std::size_t(sy) * row_floats + 4 * std::size_t(k * x + sx) + std::size_t(c)];
            pixel[channel] = sum * inverse_area;
          }
        }
      }
    }
  }
}

}  // namespace

ImageTargets image_targets(const GBuffer& gbuffer, const Lighting& lighting) {
  using namespace shared;
  ImageTargets targets{gbuffer.width,
                       gbuffer.height,
                       lighting.beauty.get(),
                       gbuffer.targets[DUO_GBUFFER_POSITION].get(),
                       gbuffer.targets[DUO_GBUFFER_NORMAL].get(),
                       gbuffer.targets[DUO_GBUFFER_ALBEDO].get(),
                       gbuffer.targets[DUO_GBUFFER_OBJECT_ID].get(),
                       {},
                       {},
                       1};
  for (const gl::Texture& t : lighting.visibility) targets.visibility.push_back(t.get());
  add_cascade_targets(targets, lighting, 1);
  return targets;
}

void add_cascade_targets(ImageTargets& targets, const Lighting& lighting, int scale) {
  for (const gl::Texture& t : lighting.cascade) targets.cascade.push_back(t.get());
  targets.cascade_scale = scale;
}

Image read_back(const Scene& scene, const ImageTargets& targets) {
  using namespace shared;
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  std::vector<std::string> names = channels::standard(scene);
  const channels::StandardLayout layout = channels::standard_layout(scene);
  std::vector<Source> sources = {
      {targets.beauty, false, {layout.beauty[0], layout.beauty[1], layout.beauty[2], -1}, 1},
      {targets.position, false, {-1, -1, -1, layout.depth}, 1},  // a: the distance to the camera
      {targets.normal, false, {layout.normal[0], layout.normal[1], layout.normal[2], -1}, 1},
      {targets.albedo, false, {layout.albedo[0], layout.albedo[1], layout.albedo[2], -1}, 1},
      {targets.object_id, true, {layout.objectid, layout.alpha, -1, -1}, 1, targets.coverage_samples}};
  // ao.technique ≠ none: the beauty's alpha (the lighting pass's occlusion) is the `ao` channel.
  if (targets.ambient_occlusion) {
    sources[0].channel[3] = int(names.size());
    names.push_back("ao");
  }
  for (std::size_t t = 0; t < targets.visibility.size(); ++t) {
    Source visibility{targets.visibility[t], false, {-1, -1, -1, -1}, 1};
    for (std::size_t c = 0; c < DUO_VISIBILITY_PER_TARGET; ++c) {
      const std::size_t l = t * DUO_VISIBILITY_PER_TARGET + c;
      if (l < layout.visibility.size()) visibility.channel[c] = layout.visibility[l];
    }
    sources.push_back(visibility);
  }
  // cascade.<light>: the lighting pass's cascade index (+ blend weight), the
  // mean over the cascade_scale² samples of each pixel.
  if (!targets.cascade.empty()) {
    const int first = int(names.size());
    for (const Light& light : scene.lights) names.push_back("cascade." + light.name);
    for (std::size_t t = 0; t < targets.cascade.size(); ++t) {
      Source cascade{targets.cascade[t], false, {-1, -1, -1, -1}, targets.cascade_scale};
      for (std::size_t c = 0; c < DUO_VISIBILITY_PER_TARGET; ++c) {
        const std::size_t l = t * DUO_VISIBILITY_PER_TARGET + c;
        if (l < scene.lights.size()) cascade.channel[c] = first + int(l);
      }
      sources.push_back(cascade);
    }
  }
  // reflection.R/G/B: the mean over the reflection_scale² samples of each pixel (0 off mirrors).
  if (targets.reflection != 0) {
    const int first = int(names.size());
    for (const char* c : {"reflection.R", "reflection.G", "reflection.B"}) names.push_back(c);
    sources.push_back({targets.reflection, false, {first, first + 1, first + 2, -1}, targets.reflection_scale});
  }
  Image image(targets.width, targets.height, names);
  copy_into(image, sources);
  return image;
}

}  // namespace duo::raster
