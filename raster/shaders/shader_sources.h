#pragma once
// Assembles a shader stage from the embedded GLSL files (the generated header
// raster_shaders.h, one duo::glsl::<stem> each): the #version line, the
// shared constants, optionally the shading contract, then the stage's own files.
#include <initializer_list>

#include "raster/gl/program.h"
#include "raster_shaders.h"

namespace duo::raster {

enum class WithShading { No, Yes };

inline gl::Stage shader_stage(GLenum type, std::initializer_list<gl::SourcePart> files,
                              WithShading shading = WithShading::No) {
  // DUO_SHARED marks the functions shading.glsl shares with C++; in GLSL it is empty.
  gl::Stage stage{type, {{"prelude", "#version 450 core\n#define DUO_SHARED\n"},
                         {"raster_shared.glsl", glsl::raster_shared}}};
  if (shading == WithShading::Yes) stage.parts.push_back({"common/shading/shading.glsl", glsl::shading});
  stage.parts.insert(stage.parts.end(), files.begin(), files.end());
  return stage;
}

}  // namespace duo::raster
