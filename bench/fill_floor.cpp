#include "bench/fill_floor.h"

#include <chrono>

#include "raster/gl/framebuffer.h"
#include "raster/gl/program.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/render_device.h"
#include "raster/shaders/shader_sources.h"

namespace duo::bench {
namespace {

// A constant to each of up to eight attachments: float, or integer where the
// attachment is (the outputs' types must match, OpenGL 4.5 core §17.4.3).
std::string fragment_source(const std::vector<GLenum>& colors) {
  std::string s;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const bool integer = colors[i] == GL_R32UI || colors[i] == GL_RG32UI;
    s += "layout(location = " + std::to_string(i) + ") out " + (integer ? "uvec4" : "vec4") + " o" +
         std::to_string(i) + ";\n";
  }
  s += "void main() {\n";
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const bool integer = colors[i] == GL_R32UI || colors[i] == GL_RG32UI;
    s += "  o" + std::to_string(i) + (integer ? " = uvec4(1u);\n" : " = vec4(0.5);\n");
  }
  return s + "}\n";
}

RunStats fill_ms(const PassShape& shape, int runs) {
  using namespace raster;
  const gl::Program program = gl::Program::build(
      "fill floor " + shape.name, {shader_stage(GL_VERTEX_SHADER, {{"fullscreen_vs.glsl", glsl::fullscreen_vs}}),
                                   shader_stage(GL_FRAGMENT_SHADER, {{"fill_floor_fs", fragment_source(shape.colors)}})});
  const gl::VertexArray no_vertices = gl::create_vertex_array();
  std::vector<double> ms;
  for (int r = 0; r <= runs; ++r) {
    // Targets as the renderer gets them (raster/gl/target_cache.h): reused
    // from the run before, so the floor is the fill, not the allocation.
    std::vector<gl::Texture> colors;
    std::vector<GLuint> ids;
    for (const GLenum format : shape.colors) {
      colors.push_back(gl::create_target_2d(format, shape.width, shape.height));
      ids.push_back(colors.back().get());
    }
    const gl::Texture depth = shape.depth == 0 ? gl::Texture()
                              : shape.layers > 1
                                  ? gl::create_target_layers(GL_TEXTURE_CUBE_MAP_ARRAY, shape.depth, shape.width,
                                                             shape.layers)
                                  : gl::create_target_2d(shape.depth, shape.width, shape.height);
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    for (int layer = 0; layer < shape.layers; ++layer) {
      const gl::Framebuffer fbo =
          gl::create_framebuffer("fill floor", ids, depth.get(), shape.layers > 1 ? layer : -1);
      gl::bind_fullscreen_target(fbo.get(), shape.width, shape.height);
      const float zero[4] = {0, 0, 0, 0};
      const GLuint zero_id[4] = {0, 0, 0, 0};
      for (std::size_t i = 0; i < shape.colors.size(); ++i) {
        if (shape.colors[i] == GL_R32UI || shape.colors[i] == GL_RG32UI)
          glClearNamedFramebufferuiv(fbo.get(), GL_COLOR, GLint(i), zero_id);
        else
          glClearNamedFramebufferfv(fbo.get(), GL_COLOR, GLint(i), zero);
      }
      if (shape.depth != 0) {
        const float far_depth = 1.0f;
        glClearNamedFramebufferfv(fbo.get(), GL_DEPTH, 0, &far_depth);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
      }
      glUseProgram(program.get());
      glBindVertexArray(no_vertices.get());
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glFinish();
    const double elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (r > 0) ms.push_back(elapsed);  // the first fill compiles the shader
    glDisable(GL_DEPTH_TEST);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return run_stats(ms);
}

}  // namespace

std::vector<PassShape> cornell_frame_shapes(int width, int height, int map_size) {
  const auto& g = raster::gbuffer_formats();
  const std::vector<GLenum> gbuffer(g.begin(), g.end());
  // The G-buffer's depth is raster/camera_depth.h's default, float32.
  return {{"gbuffer", width, height, 1, gbuffer, GL_DEPTH_COMPONENT32F},
          {"shadow (cube)", map_size, map_size, 6, {}, GL_DEPTH_COMPONENT32F},
          {"lighting", width, height, 1, {GL_RGBA32F, GL_RGBA32F}, 0}};
}

std::vector<FillFloor> fill_floors(const std::vector<PassShape>& shapes, int runs) {
  using namespace raster;
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  std::vector<FillFloor> out;
  out.reserve(shapes.size());
  for (const PassShape& shape : shapes) out.push_back({shape.name, fill_ms(shape, runs)});
  return out;
}

}  // namespace duo::bench
