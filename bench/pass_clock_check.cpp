#include "bench/pass_clock_check.h"

#include <chrono>

#include "raster/gl/framebuffer.h"
#include "raster/gl/program.h"
#include "raster/gl/timer.h"
#include "raster/render_device.h"
#include "raster/shaders/shader_sources.h"

namespace duo::bench {
namespace {

constexpr int kSize = 1024;

constexpr const char* kFragment = R"GLSL(
// A known amount of work per fragment, written to four targets like a G-buffer.
layout(location = 0) out vec4 o0;
layout(location = 1) out vec4 o1;
layout(location = 2) out vec4 o2;
layout(location = 3) out vec4 o3;
void main() {
  vec4 v = vec4(gl_FragCoord.xy * 1e-3, 0.25, 0.5);
  for (int i = 0; i < 64; ++i) v = sin(v * 1.7 + vec4(0.3, 0.1, 0.7, 0.2)) + cos(v.yzwx);
  o0 = v;
  o1 = v.yzwx;
  o2 = v.zwxy;
  o3 = v.wxyz;
}
)GLSL";

double ms_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

std::vector<PassClockCheck> check_pass_clocks(int runs) {
  using namespace raster;
  RenderDevice& device = RenderDevice::get();
  const RenderDevice::Session session(device);
  const gl::Program program =
      gl::Program::build("pass clock check", {shader_stage(GL_VERTEX_SHADER, {{"fullscreen_vs.glsl", glsl::fullscreen_vs}}),
                                              shader_stage(GL_FRAGMENT_SHADER, {{"fill_fs", kFragment}})});
  std::vector<gl::Texture> targets;
  std::vector<GLuint> ids;
  for (int i = 0; i < 4; ++i) {
    targets.push_back(gl::create_target_2d(GL_RGBA32F, kSize, kSize));
    ids.push_back(targets.back().get());
  }
  const gl::Framebuffer fbo = gl::create_framebuffer("pass clock check", ids, 0);
  const gl::VertexArray no_vertices = gl::create_vertex_array();
  const auto draw = [&] {
    gl::bind_fullscreen_target(fbo.get(), kSize, kSize);
    glUseProgram(program.get());
    glBindVertexArray(no_vertices.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
  };
  std::vector<PassClockCheck> out;
  for (const gl::PassClock clock : {gl::PassClock::Wall, gl::PassClock::GpuQuery}) {
    gl::PassTimer timer(clock);
    std::vector<double> wall;
    draw();  // warm-up: llvmpipe compiles the shader at its first draw
    glFinish();
    for (int r = 0; r < runs; ++r) {
      glFinish();
      const auto start = std::chrono::steady_clock::now();
      timer.begin("fill");
      draw();
      timer.end();
      glFinish();
      wall.push_back(ms_between(start, std::chrono::steady_clock::now()));
    }
    std::vector<double> reported;
    for (const PassTime& p : timer.results()) reported.push_back(p.ms);
    PassClockCheck c{gl::pass_clock_name(clock), run_stats(reported), run_stats(wall), 0.0};
    c.ratio = c.wall_ms.median > 0.0 ? c.reported_ms.median / c.wall_ms.median : 0.0;
    out.push_back(std::move(c));
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

}  // namespace duo::bench
