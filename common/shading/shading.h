#pragma once
// C++ side of the shading contract: compiles common/shading/shading.glsl over GLM
// so the ray tracer evaluates exactly the formulas the rasterizer's shaders do.
#include <glm/glm.hpp>

#include "common/scene/light.h"

namespace duo::shading {
using namespace glm;
#define DUO_SHARED inline
#include "common/shading/shading.glsl"
#undef DUO_SHARED

// The scene's light in the shader's form.
LightParams light_params(const Light& light);
}  // namespace duo::shading
