// Constants the screen-space AO passes' C++ (raster/ao/screen_space_ao_pass.cpp)
// and shaders (ssao_fs, gtao_fs, ao_blur_fs) share, written once: prepended to
// the stages and included into C++ by raster/ao/screen_space_ao_shared.h.
// Keep to plain `const` declarations.

