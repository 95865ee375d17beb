// GL errors become exceptions that name the pass that raised them.
#include <gtest/gtest.h>

#include "common/util/error.h"
#include "raster/gl/program.h"
#include "raster/passes/pass_scope.h"
#include "raster/raster_renderer.h"
#include "raster/render_device.h"
#include "tests/support/scene_builders.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

TEST(RasterDebug, GlErrorInAPassNamesThePass) {
  RenderDevice& device = RenderDevice::get();
  {
    const RenderDevice::Session session(device);
    gl::PassTimer timer;
    try {
      // Binding a name glGenTextures never returned is GL_INVALID_OPERATION in core profile.
      run_pass(device.errors(), timer, "provoked", [] { glBindTexture(GL_TEXTURE_2D, 0x7fffffff); });
      FAIL() << "the GL error should have been thrown";
    } catch (const RuntimeFailure& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("raster pass 'provoked'"), std::string::npos) << message;
      EXPECT_NE(message.find("OpenGL error"), std::string::npos) << message;
    }
    // Reported once: the next check is clean.
    EXPECT_NO_THROW(device.errors().check());
  }
  // And the renderer carries on.
  Settings settings;
  EXPECT_NO_THROW(render(test::box_over_plane(test::point("bulb", {0, 4, 0}, glm::vec3(1.0f)), 16), settings));
}

TEST(RasterDebug, ErrorBetweenPassesIsNotBlamedOnTheNext) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  device.errors().set_pass("before");
  glEnable(GLenum(0xdead));  // GL_INVALID_ENUM outside any pass
  gl::PassTimer timer;
  try {
    run_pass(device.errors(), timer, "innocent", [] {});
    FAIL() << "the earlier error should surface";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("'before'"), std::string::npos) << e.what();
  }
  timer.results();
}

TEST(RasterDebug, ShaderErrorNamesProgramAndFile) {
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  try {
    gl::Program::build("broken", {{GL_FRAGMENT_SHADER,
                                   {{"prelude", "#version 450 core\n"}, {"broken.glsl", "void main() { nope(); }"}}}});
    FAIL() << "the shader should not compile";
  } catch (const RuntimeFailure& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'broken'"), std::string::npos) << message;
    EXPECT_NE(message.find("broken.glsl lines 3-3"), std::string::npos) << message;
    EXPECT_NE(message.find("fragment"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(device.errors().check());
}

}  // namespace
}  // namespace duo::raster
