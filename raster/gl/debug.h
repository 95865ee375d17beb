#pragma once
// GL errors as exceptions that name the pass that raised them.
//
// A KHR_debug callback with synchronous output records each error message at
// the call that raised it, together with the pass that was running. Throwing
// from the callback would unwind through the driver, so check() throws
// afterwards, at the end of each pass. glGetError is drained as well, so an
// error is caught even where the driver sends no debug message.
#include <string>
#include <vector>

#include "raster/gl/gl.h"

namespace duo::raster::gl {

class ErrorLog {
 public:
  ErrorLog() = default;
  ErrorLog(const ErrorLog&) = delete;  // the callback holds a pointer to it
  ErrorLog& operator=(const ErrorLog&) = delete;

  // Installs the callback on the current context: errors only, synchronous.
  void install();
  // Names the pass whose GL calls follow.
  void set_pass(std::string pass) { pass_ = std::move(pass); }
  const std::string& pass() const { return pass_; }

  // Throws RuntimeFailure "raster pass '<pass>': OpenGL error: ..." when any
  // error was raised since the last check, and forgets it.
  void check();

 private:
  static void APIENTRY on_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                    const GLchar* message, const void* self);
  std::string pass_ = "setup";
  std::vector<std::string> messages_;
};

// "GL_INVALID_OPERATION", ...
std::string error_name(GLenum error);

}  // namespace duo::raster::gl
