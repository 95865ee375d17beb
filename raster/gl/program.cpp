#include "raster/gl/program.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "common/util/error.h"

namespace duo::raster::gl {
namespace {

std::string stage_name(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_COMPUTE_SHADER: return "compute";
  }
  return "shader";
}

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  is_program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(std::max(length, 1)), '\0');
  is_program ? glGetProgramInfoLog(object, length, nullptr, log.data())
             : glGetShaderInfoLog(object, length, nullptr, log.data());
  log.resize(std::char_traits<char>::length(log.c_str()));
  return log;
}

}  // namespace

Program Program::build(std::string name, const std::vector<Stage>& stages) {
  Program result;
  result.name_ = std::move(name);
  result.program_ = ProgramName(glCreateProgram());
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  for (const Stage& stage : stages) {
    // The parts go in as one text, so line numbers in the driver's log count
    // from the top of it; the legend maps them back to the parts.
    std::string text, legend;
    int line = 1;
    for (const SourcePart& part : stage.parts) {
      const std::string body = std::string(part.text) + "\n";
      const int lines = int(std::count(body.begin(), body.end(), '\n'));
      legend += (legend.empty() ? "" : ", ") + std::string(part.name) + " lines " + std::to_string(line) + "-" +
                std::to_string(line + lines - 1);
      line += lines;
      text += body;
    }
    const GLchar* source = text.c_str();
    GLuint shader = glCreateShader(stage.type);
    shaders.push_back(shader);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      std::string log = info_log(shader, false);
      cleanup();
      throw RuntimeFailure("GLSL program '" + result.name_ + "': " + stage_name(stage.type) +
                           " shader does not compile (" + legend + "):\n" + log);
    }
    glAttachShader(result.program_.get(), shader);
  }
  glLinkProgram(result.program_.get());
  GLint ok = GL_FALSE;
  glGetProgramiv(result.program_.get(), GL_LINK_STATUS, &ok);
  cleanup();  // a linked program keeps what it needs
  if (!ok)
    throw RuntimeFailure("GLSL program '" + result.name_ + "' does not link:\n" + info_log(result.program_.get(), true));
  return result;
}

void Program::set(const char* u, int v) const { glProgramUniform1i(get(), location(u), v); }
void Program::set(const char* u, unsigned v) const { glProgramUniform1ui(get(), location(u), v); }
void Program::set(const char* u, glm::uvec2 v) const { glProgramUniform2uiv(get(), location(u), 1, glm::value_ptr(v)); }
void Program::set(const char* u, float v) const { glProgramUniform1f(get(), location(u), v); }
void Program::set(const char* u, glm::vec2 v) const { glProgramUniform2fv(get(), location(u), 1, glm::value_ptr(v)); }
void Program::set(const char* u, glm::vec3 v) const { glProgramUniform3fv(get(), location(u), 1, glm::value_ptr(v)); }
void Program::set(const char* u, glm::vec4 v) const { glProgramUniform4fv(get(), location(u), 1, glm::value_ptr(v)); }
void Program::set(const char* u, const glm::mat4& v) const {
  glProgramUniformMatrix4fv(get(), location(u), 1, GL_FALSE, glm::value_ptr(v));
}

}  // namespace duo::raster::gl
