// Constants the shadow code's C++ (raster/shadow/, raster/passes/) and its
// shaders share, written once: prepended to the lighting and shadow stages,
// and included into C++ by raster/shaders/shadow_shared.h (the trick of
// raster_shared.glsl). Keep to plain `const int` declarations.

// Units of the receiver-side constant bias (BiasLength::Unit).
const int DUO_SHADOW_LENGTH_WORLD = 0;   // world units along the direction to the light
const int DUO_SHADOW_LENGTH_TEXELS = 1;  // texel world sizes at the receiver
const int DUO_SHADOW_LENGTH_DEPTH = 2;   // fractions of the map's depth range

// The normal offset's angle term s(θ) (NormalBiasAngle).
const int DUO_NORMAL_BIAS_SIN = 0;
const int DUO_NORMAL_BIAS_ONE_MINUS_COS = 1;
const int DUO_NORMAL_BIAS_ONE = 2;

// Depth formats of the maps (DepthFormat): the shadow pass's shader-side
// slope bias needs the depth step r of the format.
const int DUO_SHADOW_DEPTH_UNORM16 = 0;
const int DUO_SHADOW_DEPTH_UNORM24 = 1;
const int DUO_SHADOW_DEPTH_FLOAT32 = 2;

// Limits of the filters' settings, checked by ShadowOptions::read.
const int DUO_PCF_MAX_SIZE = 9;          // taps per side
const int DUO_POISSON_MAX_SAMPLES = 64;  // entries of the disk table (shadow_disk.glsl)

// Cascaded shadow maps: the uniform-block binding of the per-light cascade
// parameters (lighting_fs.glsl's CascadeBlock, std140).
const int DUO_BINDING_CASCADES = 0;
