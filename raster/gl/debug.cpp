#include "raster/gl/debug.h"

#include "common/util/error.h"

namespace duo::raster::gl {

std::string error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
  }
  return "GL error 0x" + std::to_string(error);
}

void ErrorLog::install() {
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // the callback runs inside the offending call
  glDebugMessageCallback(&ErrorLog::on_message, this);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
  glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

void APIENTRY ErrorLog::on_message(GLenum source, GLenum type, GLuint, GLenum, GLsizei length,
                                     const GLchar* message, const void* self) {
  // Compile errors arrive here too (Mesa sends them as errors); Program::build
  // reports them itself, with the program's name and its parts.
  if (type != GL_DEBUG_TYPE_ERROR || source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
  auto* log = static_cast<ErrorLog*>(const_cast<void*>(self));
  if (log->messages_.size() < 16)  // the first few say what went wrong; a flood adds nothing
    log->messages_.emplace_back(message, length >= 0 ? std::size_t(length) : std::char_traits<char>::length(message));
}

void ErrorLog::check() {
  std::vector<std::string> codes;
  for (GLenum e = glGetError(); e != GL_NO_ERROR && codes.size() < 16; e = glGetError()) codes.push_back(error_name(e));
  if (messages_.empty() && codes.empty()) return;
  std::string text = "raster pass '" + pass_ + "': OpenGL error: ";
  const std::vector<std::string>& details = messages_.empty() ? codes : messages_;
  for (std::size_t i = 0; i < details.size(); ++i) text += (i ? "; " : "") + details[i];
  messages_.clear();
  throw RuntimeFailure(text);
}

}  // namespace duo::raster::gl
