// Constants the reflection passes' C++ and shaders share (raster/reflection/
// reflection_shared.h includes this file into C++). Plain `const int` only.

// Texture units, apart from every other pass's (raster_shared.glsl ends at
// DUO_UNIT_AMBIENT_OCCLUSION = 16); reflection_pass.cpp checks the GL limit.
const int DUO_UNIT_REFLECTION = 17;       // sampler2D: RGBA32F mirror radiance at the G-buffer's size (lighting pass)
const int DUO_UNIT_REFLECTION_CUBE = 18;  // samplerCube: the environment's or a probe's cube (reflection_apply_fs)

// reflection_apply_fs.glsl's u_mode: where the reflected radiance comes from.
const int DUO_REFLECTION_ENVIRONMENT = 0;  // environment_radiance(r), analytic
const int DUO_REFLECTION_CUBE = 1;         // the cube on DUO_UNIT_REFLECTION_CUBE, by r (or its parallax correction)
