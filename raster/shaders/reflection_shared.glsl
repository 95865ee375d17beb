// Constants the reflection passes' C++ and shaders share (raster/reflection/
// reflection_shared.h includes this file into C++). Plain `const int` only.

// reflection_apply_fs.glsl's u_mode: where the reflected radiance comes from.
const int DUO_REFLECTION_ENVIRONMENT = 0;  // environment_radiance(r), analytic
const int DUO_REFLECTION_CUBE = 1;         // the cube on DUO_UNIT_REFLECTION_CUBE, by r (or its parallax correction)
