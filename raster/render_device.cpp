#include "raster/render_device.h"

#include "raster/gl/framebuffer.h"
#include "raster/gl/target_cache.h"
#include "raster/gl/timer.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/passes/lighting_pass.h"
#include "raster/passes/resolve_pass.h"
#include "raster/passes/shadow_pass.h"
#include "raster/shaders/raster_shared.h"

namespace duo::raster {
namespace {

// Mesa 22.3's llvmpipe returns garbage (about 10⁶ ms here) for the first
// GL_TIME_ELAPSED query of a process that encloses rendering work, and
// correct times after it; an empty query does not absorb it. One throwaway
// query around a 1×1 clear does, so a frame's first pass time is real.
void absorb_first_timer_query() {
  gl::Texture texture = gl::create_target_2d(GL_RGBA8, 1, 1);
  gl::Framebuffer framebuffer = gl::create_framebuffer("timer warm-up", {texture.get()}, 0);
  gl::PassTimer timer;
  timer.begin("warm-up");
  const float zero[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(framebuffer.get(), GL_COLOR, 0, zero);
  timer.end();
  timer.results();
}

// Every pass binds its samplers by the one unit table (raster_shared.glsl);
// a binding at or past GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS is an error
// (GL 4.5 §7.10), so a driver with fewer units fails here, not mid-frame.
void require_texture_units() {
  GLint units = 0;
  glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &units);
  if (units < shared::DUO_UNIT_COUNT)
    throw RuntimeFailure("the rasterizer binds texture units 0 to " + std::to_string(shared::DUO_UNIT_COUNT - 1) +
                         " but GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS is " + std::to_string(units));
}

}  // namespace

RenderDevice& RenderDevice::get() {
  static RenderDevice device;  // C++ retries the initialisation when it throws
  return device;
}

RenderDevice::RenderDevice() : context_(gl::EglContext::create()), errors_(std::make_unique<gl::ErrorLog>()) {
  errors_->install();
  require_texture_units();
  errors_->set_pass("program build");
  pass<GBufferPass>();
  pass<ShadowPass>();
  pass<LightingPass>();
  pass<ResolvePass>();
  errors_->check();
  errors_->set_pass("timer warm-up");
  absorb_first_timer_query();
  errors_->check();
  context_.release();  // sessions make it current where they run
}

RenderDevice::~RenderDevice() {
  // The programs and vertex arrays are deleted with the context current; the
  // context itself goes last, with context_.
  try {
    context_.make_current();
    passes_.clear();
    gl::target_cache::clear();
  } catch (...) {
    // At exit nothing can be done about a context that will not bind; the
    // process's end frees it.
  }
}

}  // namespace duo::raster
