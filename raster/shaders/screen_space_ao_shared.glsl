// Constants the screen-space AO passes' C++ (raster/ao/screen_space_ao_pass.cpp)
// and shaders (ssao_fs, gtao_fs, ao_blur_fs) share, written once: prepended to
// the stages and included into C++ by raster/ao/screen_space_ao_shared.h.
// Keep to plain `const` declarations.

// Texture unit of the blur's source (the raw or half-blurred estimate, R32F).
// The G-buffer stays on DUO_UNIT_GBUFFER + attachment; 12 is apart from the
// lighting and resolve passes' units, so a unit has one meaning in every pass.
const int DUO_UNIT_AO_SOURCE = 12;
const int DUO_AO_MAX_UNIT = 12;  // the highest unit these passes bind (checked against the GL limit)

