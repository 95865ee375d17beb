#pragma once
// The one place the rasterizer includes OpenGL: core-profile 4.5 prototypes,
// resolved at link time against libglvnd's libOpenGL (which exports every 4.5
// entry point, DSA included), so no loader such as GLEW is needed.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
