#pragma once
// A linked GLSL program built from named source parts (a prelude, shared
// libraries such as common/shading/shading.glsl, then the stage's own file).
// A compile error lists which lines of the whole text each part occupies, so
// the driver's line numbers lead back to the file (drivers do not agree on
// reporting #line's source-string numbers: Mesa prints 0 whatever is set).
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "raster/gl/object.h"

namespace duo::raster::gl {

struct SourcePart {
  std::string_view name;  // for messages, e.g. "shading.glsl"
  std::string_view text;
};

struct Stage {
  GLenum type;                    // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, ...
  std::vector<SourcePart> parts;  // the first must start with #version
};

class Program {
 public:
  Program() = default;
  // Compiles and links; throws RuntimeFailure naming the program, the stage
  // and the parts, with the driver's log, when either fails.
  static Program build(std::string name, const std::vector<Stage>& stages);

  GLuint get() const { return program_.get(); }
  const std::string& name() const { return name_; }

  // Uniform setters by name (glProgramUniform*: no bind needed). A uniform the
  // compiler removed as unused has location -1, which GL ignores.
  void set(const char* uniform, int value) const;
  void set(const char* uniform, unsigned value) const;
  void set(const char* uniform, glm::uvec2 value) const;
  void set(const char* uniform, float value) const;
  void set(const char* uniform, glm::vec2 value) const;
  void set(const char* uniform, glm::vec3 value) const;
  void set(const char* uniform, glm::vec4 value) const;
  void set(const char* uniform, const glm::mat4& value) const;

 private:
  GLint location(const char* uniform) const { return glGetUniformLocation(program_.get(), uniform); }
  std::string name_;
  ProgramName program_;
};

}  // namespace duo::raster::gl
