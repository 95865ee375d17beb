#pragma once
// Move-only owners of GL object names, created with the 4.5 DSA glCreate*
// calls so an object is fully initialised before its first bind. Deleting
// needs the owning context to be current, which the renderer guarantees by
// keeping one context for the whole process.
#include <utility>

#include "raster/gl/gl.h"

namespace duo::raster::gl {

template <void (*Delete)(GLuint)>
class Object {
 public:
  Object() = default;
  explicit Object(GLuint name) : name_(name) {}
  Object(Object&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  Object& operator=(Object&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  ~Object() { reset(); }

  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset() {
    if (name_ != 0) Delete(name_);
    name_ = 0;
  }

 private:
  GLuint name_ = 0;
};

namespace target_cache {
void release(GLuint texture);  // raster/gl/target_cache.h: keeps render targets for reuse
}

namespace detail {
inline void delete_texture(GLuint n) { target_cache::release(n); }
inline void delete_framebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
inline void delete_buffer(GLuint n) { glDeleteBuffers(1, &n); }
inline void delete_vertex_array(GLuint n) { glDeleteVertexArrays(1, &n); }
inline void delete_query(GLuint n) { glDeleteQueries(1, &n); }
inline void delete_program(GLuint n) { glDeleteProgram(n); }
inline void delete_sampler(GLuint n) { glDeleteSamplers(1, &n); }
}  // namespace detail

using Texture = Object<detail::delete_texture>;
using Framebuffer = Object<detail::delete_framebuffer>;
using Buffer = Object<detail::delete_buffer>;
using VertexArray = Object<detail::delete_vertex_array>;
using Query = Object<detail::delete_query>;
using ProgramName = Object<detail::delete_program>;
using Sampler = Object<detail::delete_sampler>;

// target: GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, ...
inline Texture create_texture(GLenum target) {
  GLuint n = 0;
  glCreateTextures(target, 1, &n);
  return Texture(n);
}
inline Sampler create_sampler() {
  GLuint n = 0;
  glCreateSamplers(1, &n);
  return Sampler(n);
}

inline Framebuffer create_framebuffer() {
  GLuint n = 0;
  glCreateFramebuffers(1, &n);
  return Framebuffer(n);
}
inline Buffer create_buffer() {
  GLuint n = 0;
  glCreateBuffers(1, &n);
  return Buffer(n);
}
inline VertexArray create_vertex_array() {
  GLuint n = 0;
  glCreateVertexArrays(1, &n);
  return VertexArray(n);
}
inline Query create_query(GLenum target) {
  GLuint n = 0;
  glCreateQueries(target, 1, &n);
  return Query(n);
}

}  // namespace duo::raster::gl
