// duorender's shading contract, written once and compiled twice: as GLSL 4.50
// (embedded into the rasterizer's shaders) and as C++20 over GLM (through
// common/shading/shading.h, for the ray tracer and the tests). Keep to the
// common subset: float literals with an f suffix, by-value parameters, structs
// built as Type(a, b, c), and functions marked DUO_SHARED.
//
// Model: Lambertian diffuse lit by the scene's lights with hard shadows, plus
// the constant environment radiance times albedo as ambient (unoccluded: the
// AO issues add occlusion); mirrors reflect the constant environment; emitters
// emit. Linear-light RGB throughout.

const float DUO_PI = 3.14159265358979f;

const int DUO_LIGHT_DIRECTIONAL = 0;
const int DUO_LIGHT_SPOT = 1;
const int DUO_LIGHT_POINT = 2;
const int DUO_MAX_LIGHTS = 8;

const int DUO_MATERIAL_DIFFUSE = 0;
const int DUO_MATERIAL_MIRROR = 1;
const int DUO_MATERIAL_EMISSIVE = 2;

// A light as the shading code sees it.
struct LightParams {
  int type;         // DUO_LIGHT_*
  vec3 position;    // spot, point: world units
  vec3 direction;   // directional, spot: unit, the way light travels
  vec3 color;       // directional: irradiance W/m²; spot, point: intensity W/sr
  float cos_inner;  // spot: cosine of the full-intensity half-angle
  float cos_outer;  // spot: cosine of the cut-off half-angle
};

// What a light delivers to a point p.
struct LightSample {
  vec3 wi;          // unit direction from p towards the light
  float distance;   // from p to the light, world units; 1e30 for directional lights
  vec3 irradiance;  // on a surface facing wi, before visibility: W/m²
  float cone;       // the spot's cone falloff in [0, 1]; 1 for other lights
};

// Spot cone falloff: 1 inside the inner cone, 0 outside the outer cone, and
// smoothstep in cos θ between (as Filament and glTF's KHR_lights_punctual do).
DUO_SHARED float spot_falloff(float cos_theta, float cos_inner, float cos_outer) {
  if (cos_outer >= cos_inner) return cos_theta >= cos_outer ? 1.0f : 0.0f;
  return smoothstep(cos_outer, cos_inner, cos_theta);
}

DUO_SHARED LightSample sample_light(LightParams light, vec3 p) {
  if (light.type == DUO_LIGHT_DIRECTIONAL)
    return LightSample(-light.direction, 1e30f, light.color, 1.0f);
  vec3 to_light = light.position - p;
  float d2 = max(dot(to_light, to_light), 1e-12f);
  float d = sqrt(d2);
  vec3 wi = to_light / d;
  float falloff = 1.0f;
  if (light.type == DUO_LIGHT_SPOT)
    falloff = spot_falloff(dot(-wi, light.direction), light.cos_inner, light.cos_outer);
  return LightSample(wi, d, light.color * (falloff / d2), falloff);
}

// Whether light from sample s can arrive at a surface with normal n at all: in
// front of it, and inside the light's cone. Where it cannot, both backends write
// visibility 0 and run no shadow test: the channel is the fraction of the light's
// arrival that is unblocked, a surface facing away is in its own shadow, and a
// shadow map holds nothing outside its light's cone to test against.
DUO_SHARED bool light_reaches(vec3 n, LightSample s) {
  return dot(n, s.wi) > 0.0f && s.cone > 0.0f;
}

// Outgoing radiance of a Lambertian surface (albedo, unit normal n facing the
// viewer) from one light sample with visibility v in [0, 1]: (albedo/π)·E·max(0, n·wi)·v.
DUO_SHARED vec3 lambert_direct(vec3 albedo, vec3 n, LightSample s, float visibility) {
  return albedo * (1.0f / DUO_PI) * s.irradiance * (max(dot(n, s.wi), 0.0f) * visibility);
}

// Ambient term: a Lambertian surface under a uniform environment L, unoccluded,
// reflects albedo·L (the furnace-test identity).
DUO_SHARED vec3 lambert_ambient(vec3 albedo, vec3 environment) {
  return albedo * environment;
}

// A perfect mirror under the constant environment (reflected geometry arrives
// with the Whitted integrator and the reflection issues).
DUO_SHARED vec3 mirror_ambient(vec3 reflectance, vec3 environment) {
  return reflectance * environment;
}
