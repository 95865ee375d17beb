#pragma once
// What the rasterizer keeps for the whole process: the headless GL context,
// the error log its debug callback fills, and the passes with their compiled
// programs. Making a context and compiling shaders costs far more than
// rendering a small scene on llvmpipe, so they are made once, on first use.
#include <memory>
#include <mutex>

#include "raster/gl/debug.h"
#include "raster/ao/baked_ao.h"
#include "raster/ao/screen_space_ao_pass.h"
#include "raster/gl/egl_context.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/passes/lighting_pass.h"
#include "raster/passes/moment_pass.h"
#include "raster/passes/planar_pass.h"
#include "raster/passes/resolve_pass.h"
#include "raster/passes/shadow_pass.h"
#include "raster/reflection/reflection_pass.h"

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
  const GBufferPass& gbuffer_pass() const { return passes_->gbuffer; }
  const ShadowPass& shadow_pass() const { return passes_->shadow; }
  const LightingPass& lighting_pass() const { return passes_->lighting; }
  const ResolvePass& resolve_pass() const { return passes_->resolve; }
  // Built on first use: a frame that uses neither technique compiles neither.
  const MomentPass& moment_pass();
  const PlanarPass& planar_pass();
  const ReflectionPass& reflection_pass();  // the scene has a mirror
  const ScreenSpaceAoPass& screen_space_ao_pass();
  const BakedAoPass& baked_ao_pass();

  ~RenderDevice();

 private:
  RenderDevice();
  struct Passes {
    GBufferPass gbuffer;
    ShadowPass shadow;
    LightingPass lighting;
    ResolvePass resolve;
    std::unique_ptr<MomentPass> moment;  // vsm, evsm
    std::unique_ptr<PlanarPass> planar;  // shadow.technique=planar
    std::unique_ptr<ReflectionPass> reflection;
    std::unique_ptr<ScreenSpaceAoPass> screen_space_ao;  // ao.technique=ssao | gtao
    std::unique_ptr<BakedAoPass> baked_ao;  // ao.technique=baked
  };
  std::mutex mutex_;
  gl::EglContext context_;
  std::unique_ptr<gl::ErrorLog> errors_;  // stable address for the debug callback
  std::unique_ptr<Passes> passes_;        // built after the context and the callback
};

}  // namespace duo::raster
