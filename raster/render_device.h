#pragma once
// What the rasterizer keeps for the whole process: the headless GL context,
// the error log its debug callback fills, and the passes with their compiled
// programs. Making a context and compiling shaders costs far more than
// rendering a small scene on llvmpipe, so they are made once, on first use.
#include <map>
#include <memory>
#include <mutex>
#include <typeindex>

#include "raster/gl/debug.h"
#include "raster/gl/egl_context.h"

namespace duo::raster {

class RenderDevice {
 public:
  // The process's device, created on the first call (a failed creation is
  // retried on the next). Throws RuntimeFailure, listing every attempt, when no
  // GL 4.5 core context can be made, or when a program does not build. Use it
  // only inside a Session.
  static RenderDevice& get();

  // Exclusive use of the device on this thread: holds its lock with the
  // context current, and releases the context at the end so that any thread
  // can hold the next session (a context is current on one thread at a time).
  class Session {
   public:
    explicit Session(RenderDevice& device) : lock_(device.mutex_), device_(device) { device.context_.make_current(); }
    ~Session() { device_.context_.release(); }
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

   private:
    std::unique_lock<std::mutex> lock_;
    RenderDevice& device_;
  };

  const gl::EglContext& context() const { return context_; }
  gl::ErrorLog& errors() { return *errors_; }
  // The pass of type P (a class whose constructor compiles its programs on
  // the current context), built on its first use: a frame that uses no P
  // compiles none. The G-buffer, shadow, lighting and resolve passes are built
  // with the device, so a shader of theirs that does not build fails at start-up.
  template <class P>
  const P& pass() {
    std::shared_ptr<void>& slot = passes_[std::type_index(typeid(P))];
    if (!slot) slot = std::make_shared<P>();
    return *static_cast<const P*>(slot.get());
  }

  // State kept between frames (raster/uploaded_scene.h), made on first use;
  // only inside a Session.
  template <class S>
  S& kept() {
    std::shared_ptr<void>& slot = passes_[std::type_index(typeid(S))];
    if (!slot) slot = std::make_shared<S>();
    return *static_cast<S*>(slot.get());
  }
  ~RenderDevice();

 private:
  RenderDevice();
  std::mutex mutex_;
  gl::EglContext context_;
  std::unique_ptr<gl::ErrorLog> errors_;  // stable address for the debug callback
  std::map<std::type_index, std::shared_ptr<void>> passes_;  // built after the context and the callback
};

}  // namespace duo::raster
