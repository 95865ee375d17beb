#include "raster/passes/readback.h"

#include <cstdint>
#include <string>
#include <vector>

#include "common/image/channels.h"

namespace duo::raster {
namespace {

std::vector<float> read_rgba(GLuint texture, int width, int height) {
  std::vector<float> texels(std::size_t(width) * std::size_t(height) * 4);
  glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, GLsizei(texels.size() * sizeof(float)), texels.data());
  return texels;
}

std::vector<std::uint32_t> read_uint(GLuint texture, int width, int height) {
  std::vector<std::uint32_t> texels(std::size_t(width) * std::size_t(height));
  glGetTextureImage(texture, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, GLsizei(texels.size() * sizeof(std::uint32_t)),
                    texels.data());
  return texels;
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
  const int w = targets.width, h = targets.height;
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  const std::vector<float> beauty = read_rgba(targets.beauty, w, h);
  const std::vector<float> position = read_rgba(targets.position, w, h);
  const std::vector<float> normal = read_rgba(targets.normal, w, h);
  const std::vector<float> albedo = read_rgba(targets.albedo, w, h);
  const std::vector<std::uint32_t> ids = read_uint(targets.object_id, w, h);
  std::vector<std::vector<float>> visibility;
  for (const GLuint t : targets.visibility) visibility.push_back(read_rgba(t, w, h));

  std::vector<std::string> names = channels::standard(scene);
  if (targets.ambient_occlusion) names.push_back("ao");
  const std::size_t first_cascade = names.size();
  // cascade.<light>: the lighting pass's cascade index (+ blend weight), the
  // mean over the scale × scale samples of each pixel.
  std::vector<std::vector<float>> cascade;
  const int k = targets.cascade_scale;
  if (!targets.cascade.empty()) {
    for (const Light& light : scene.lights) names.push_back("cascade." + light.name);
    for (const GLuint t : targets.cascade) cascade.push_back(read_rgba(t, k * w, k * h));
  }
  // reflection.R/G/B: the mean over the scale × scale samples of each pixel (0 off mirrors).
  const std::size_t first_reflection = names.size();
  const int r = targets.reflection_scale;
  std::vector<float> reflection;
  if (targets.reflection != 0) {
    for (const char* c : {"reflection.R", "reflection.G", "reflection.B"}) names.push_back(c);
    reflection = read_rgba(targets.reflection, r * w, r * h);
  }
  Image image(w, h, names);
  const channels::StandardLayout layout = channels::standard_layout(scene);
  for (int y = 0; y < h; ++y) {
    const std::size_t gl_row = std::size_t(h - 1 - y) * std::size_t(w);
    for (int x = 0; x < w; ++x) {
      const std::size_t t = gl_row + std::size_t(x);
      std::span<float> out = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        out[std::size_t(layout.beauty[c])] = beauty[4 * t + std::size_t(c)];
        out[std::size_t(layout.normal[c])] = normal[4 * t + std::size_t(c)];
        out[std::size_t(layout.albedo[c])] = albedo[4 * t + std::size_t(c)];
      }
      out[std::size_t(layout.depth)] = position[4 * t + 3];  // distance to the camera
      out[std::size_t(layout.objectid)] = float(ids[t]);
      if (targets.ambient_occlusion) out[first_cascade - 1] = beauty[4 * t + 3];
      for (std::size_t l = 0; l < layout.visibility.size(); ++l)
        out[std::size_t(layout.visibility[l])] =
            visibility[l / DUO_VISIBILITY_PER_TARGET][4 * t + l % DUO_VISIBILITY_PER_TARGET];
      for (std::size_t l = 0; l < cascade.size() * DUO_VISIBILITY_PER_TARGET && l < scene.lights.size(); ++l) {
        float sum = 0.0f;
        const int gy = h - 1 - y;
        for (int sy = 0; sy < k; ++sy)
          for (int sx = 0; sx < k; ++sx) {
            const std::size_t s = std::size_t(k * gy + sy) * std::size_t(k * w) + std::size_t(k * x + sx);
            sum += cascade[l / DUO_VISIBILITY_PER_TARGET][4 * s + l % DUO_VISIBILITY_PER_TARGET];
          }
        out[first_cascade + l] = sum / float(k * k);
      }
      if (reflection.empty()) continue;
      const int gy = h - 1 - y;
      for (int sy = 0; sy < r; ++sy)
        for (int sx = 0; sx < r; ++sx) {
          const std::size_t s = std::size_t(r * gy + sy) * std::size_t(r * w) + std::size_t(r * x + sx);
          for (int c = 0; c < 3; ++c) out[first_reflection + std::size_t(c)] += reflection[4 * s + std::size_t(c)] / float(r * r);
        }
    }
  }
  return image;
}

}  // namespace duo::raster
