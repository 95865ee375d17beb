#include "raster/gl/target_cache.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

namespace duo::raster::gl::target_cache {
namespace {

struct FreeTarget {
  GLuint texture;
  TargetShape shape;
  std::uint64_t frame;  // the frame that freed it
};

struct Cache {
  std::unordered_map<GLuint, TargetShape> registered;  // live and free targets
  std::vector<FreeTarget> free;                         // oldest first
  std::uint64_t frame = 0;
  Stats stats;
};

Cache& cache() {
  static Cache c;
  return c;
}

// Bytes per texel of the formats targets use (an estimate for the cap:
// unknown formats count 16).
std::uint64_t texel_bytes(GLenum format) {
  switch (format) {
    case GL_R32F: case GL_R32UI: case GL_DEPTH_COMPONENT32F: case GL_RGBA8: case GL_DEPTH24_STENCIL8:
    case GL_RG16F: case GL_RG16_SNORM: return 4;
    case GL_DEPTH32F_STENCIL8: case GL_RGBA16F: case GL_RG32F: case GL_RG32UI: return 8;
    default: return 16;
  }
}

std::uint64_t bytes(const TargetShape& s) {
  return texel_bytes(s.internal_format) * std::uint64_t(s.width) * std::uint64_t(s.height) *
         std::uint64_t(std::max(1, s.layers)) * std::uint64_t(std::max(1, s.samples));
}

void destroy(const FreeTarget& t) {
  Cache& c = cache();
  c.registered.erase(t.texture);
  c.stats.free_bytes -= bytes(t.shape);
  glDeleteTextures(1, &t.texture);
}

}  // namespace

GLuint take(const TargetShape& shape) {
  Cache& c = cache();
  // Newest first: the likeliest to be resident.
  for (auto it = c.free.rbegin(); it != c.free.rend(); ++it) {
    if (!(it->shape == shape)) continue;
    const GLuint texture = it->texture;
    c.stats.free_bytes -= bytes(shape);
    c.free.erase(std::next(it).base());
    ++c.stats.reused;
    return texture;
  }
  return 0;
}

void register_target(GLuint texture, const TargetShape& shape) {
  cache().registered[texture] = shape;
  ++cache().stats.created;
}

void release(GLuint texture) {
  Cache& c = cache();
  const auto it = c.registered.find(texture);
  if (it == c.registered.end()) {
    glDeleteTextures(1, &texture);
    return;
  }
  c.free.push_back({texture, it->second, c.frame});
  c.stats.free_bytes += bytes(it->second);
  while (c.stats.free_bytes > kMaxFreeBytes && !c.free.empty()) {
    const FreeTarget oldest = c.free.front();
    c.free.erase(c.free.begin());
    destroy(oldest);
  }
}

void begin_frame() {
  Cache& c = cache();
  ++c.frame;
  std::vector<FreeTarget> kept;
  for (const FreeTarget& t : c.free) {
    if (t.frame + 1 >= c.frame)
      kept.push_back(t);
    else
      destroy(t);
  }
  c.free = std::move(kept);
}

void clear() {
  Cache& c = cache();
  const std::vector<FreeTarget> all = std::move(c.free);
  c.free.clear();
  for (const FreeTarget& t : all) destroy(t);
}

Stats stats() { return cache().stats; }

}  // namespace duo::raster::gl::target_cache
