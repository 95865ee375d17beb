#pragma once
// Render targets kept for reuse. A new texture costs far more than drawing
// into one on llvmpipe: Mesa 22.3 zero-fills a texture's storage when it is
// allocated, and each fresh page faults on first touch, so a 1024² frame's
// targets cost as much as its shading. A target made by create_target_* is
// registered here; when its Texture is deleted it waits in a free list
// instead, and the next request for the same shape (target, format, size,
// layers, samples) takes it back. Its contents are then undefined, as GL's
// are for any new texture storage (OpenGL 4.5 core §8.19): every pass clears
// or overwrites what it reads.
//
// A free target not taken by the frame after the one that freed it is
// deleted when the next frame begins, so the cache holds at most one frame's
// working set beyond the frame in flight; kMaxFreeBytes bounds it too.
// Single-threaded, as GL is: used only with the device's context current.
#include <cstdint>

#include "raster/gl/gl.h"

namespace duo::raster::gl {

struct TargetShape {
  GLenum target = 0, internal_format = 0;
  int width = 0, height = 0, layers = 0, samples = 0;
  bool operator==(const TargetShape&) const = default;
};

namespace target_cache {

// Cap on the storage held by free targets.
inline constexpr std::uint64_t kMaxFreeBytes = std::uint64_t(1) << 30;

// A free target of this shape, or 0 when none waits (the caller makes one
// and registers it).
GLuint take(const TargetShape& shape);
void register_target(GLuint texture, const TargetShape& shape);
// Every texture deletion comes here: a registered target goes to the free
// list, any other texture is deleted.
void release(GLuint texture);
// A new frame: free targets the previous frame did not take are deleted.
void begin_frame();
// Deletes every free target (the context is about to go).
void clear();

struct Stats {
  std::uint64_t reused = 0, created = 0, free_bytes = 0;
};
Stats stats();

}  // namespace target_cache
}  // namespace duo::raster::gl
