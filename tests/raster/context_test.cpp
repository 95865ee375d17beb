// The headless context: it comes up with GL 4.5 core, and when it cannot be
// made the failure says what was tried.
#include <thread>

#include <gtest/gtest.h>

#include "common/util/error.h"
#include "raster/gl/egl_context.h"
#include "raster/raster_renderer.h"
#include "raster/render_device.h"
#include "tests/support/scene_builders.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

TEST(RasterContext, ComesUpWithGl45Core) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const gl::EglContext& context = device.context();
  EXPECT_GE(context.gl_major() * 10 + context.gl_minor(), 45) << context.renderer();
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_FALSE(context.renderer().empty());
  std::printf("[context] %s via %s\n", context.renderer().c_str(), context.display_description().c_str());
}

}  // namespace
}  // namespace duo::raster

namespace duo::raster {
namespace {

TEST(RasterContext, FailureListsEveryAttempt) {
  // No implementation offers OpenGL 9.9, so every display fails: the message
  // must name each attempt (the device path and the surfaceless fallback) and
  // why, rather than only the last error.
  try {
    gl::EglContext::create({.major = 9, .minor = 9});
    FAIL() << "an OpenGL 9.9 context should not exist";
  } catch (const RuntimeFailure& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("OpenGL 9.9"), std::string::npos) << message;
    EXPECT_NE(message.find("device 0"), std::string::npos) << message;
    EXPECT_NE(message.find("surfaceless"), std::string::npos) << message;
    EXPECT_NE(message.find("eglCreateContext"), std::string::npos) << message;
  }
  // The failed attempts leave the process's own context usable.
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  GLint major = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  EXPECT_EQ(major, 4);
}

}  // namespace
}  // namespace duo::raster

namespace duo::raster {
namespace {

TEST(RasterContext, RendersFromAnyThread) {
  // The one context moves to whichever thread renders: a render on a second
  // thread, then on this one, both succeed and agree exactly.
  const Scene scene = test::box_over_plane(test::point("bulb", {-1, 4, 0}, glm::vec3(10.0f)), 32);
  RenderResult there, here;
  std::thread worker([&] {
    Settings settings;
    there = render(scene, settings);
  });
  worker.join();
  Settings settings;
  here = render(scene, settings);
  EXPECT_EQ(there.image.data(), here.image.data());
}

}  // namespace
}  // namespace duo::raster
