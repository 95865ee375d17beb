#pragma once
// C++ side of the shading contract: compiles common/shading/shading.glsl over GLM
// so the ray tracer evaluates exactly the formulas the rasterizer's shaders do.
#include <glm/glm.hpp>

#include "common/scene/light.h"

namespace duo::shading {
using namespace glm;
#define DUO_SHARED inline
// The contract builds structs as Type(a, b, c): C++20 parenthesized aggregate
// initialization, which Clang implements only from version 16. For older Clang
// (clang-tidy-14 in scripts/lint) the same call is spelled with braces; a
// function-like macro expands only where the name is followed by '('.
#if defined(__clang__) && __clang_major__ < 16
#define LightSample(...) LightSample{__VA_ARGS__}
#endif
#include "common/shading/shading.glsl"
#if defined(__clang__) && __clang_major__ < 16
#undef LightSample
#endif
#undef DUO_SHARED

// The scene's light in the shader's form.
LightParams light_params(const Light& light);
}  // namespace duo::shading
