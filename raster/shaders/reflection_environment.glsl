// The scene's environment in GLSL (common/scene/environment.h's
// environment_radiance), for every pass that looks it up: the lighting pass's
// background, the mirrors' environment lookups and the cube captures' sky.
layout(binding = DUO_UNIT_ENVIRONMENT) uniform sampler2D u_equirect;
uniform int u_environment_type;        // DUO_ENVIRONMENT_*
uniform vec3 u_environment_constant;   // constant: its radiance
uniform float u_environment_rotation;  // equirect: rotation about +y, radians
uniform float u_environment_scale;     // equirect: radiance multiplier
uniform vec3 u_sun_direction;          // sky: unit, towards the sun

// Radiance arriving from direction d (the equirect map filtered by the texture unit).
vec3 environment_radiance(vec3 d) {
  if (u_environment_type == DUO_ENVIRONMENT_EQUIRECT)
    return u_environment_scale * textureLod(u_equirect, equirect_direction_to_uv(d, u_environment_rotation), 0.0).rgb;
  if (u_environment_type == DUO_ENVIRONMENT_SKY) return sky_radiance(u_sun_direction, d);
  return u_environment_constant;
}
