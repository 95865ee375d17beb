// duorender's shading contract, written once and compiled twice: as GLSL 4.50
// (embedded into the rasterizer's shaders) and as C++20 over GLM (through
// common/shading/shading.h, for the ray tracer and the tests). Keep to the
// common subset: float literals with an f suffix, by-value parameters, structs
// built as Type(a, b, c), and functions marked DUO_SHARED.
//
// Model: Lambertian diffuse, normalized Blinn-Phong and glTF 2.0
// metallic-roughness surfaces lit by the
// scene's lights with hard shadows, plus the environment's mean radiance times
// the reflectance as ambient (unoccluded: the AO issues add occlusion); mirrors
// reflect the environment; emitters emit. Linear-light RGB throughout.
// Environment lookups (equirect (u, v), the procedural sky) live here too, so
// the rasterizer's shaders and common/scene/environment.cpp share them.

const float DUO_PI = 3.14159265358979f;

const int DUO_LIGHT_DIRECTIONAL = 0;
const int DUO_LIGHT_SPOT = 1;
const int DUO_LIGHT_POINT = 2;
const int DUO_LIGHT_AREA = 3;  // evaluated at its centre as a cosine lobe: see area_point_sample
const int DUO_MAX_LIGHTS = 8;

const int DUO_MATERIAL_DIFFUSE = 0;
const int DUO_MATERIAL_MIRROR = 1;
const int DUO_MATERIAL_EMISSIVE = 2;
const int DUO_MATERIAL_PHONG = 3;
const int DUO_MATERIAL_METALLIC_ROUGHNESS = 4;

// A light as the shading code sees it.
struct LightParams {
  int type;         // DUO_LIGHT_*
  vec3 position;    // spot, point: world units
  vec3 direction;   // directional, spot: unit, the way light travels; area: unit normal of the emitting side
  vec3 color;       // directional: irradiance W/m²; spot, point: intensity W/sr;
                    // area: radiance × area, W/sr (the intensity along its normal)
  float cos_inner;  // spot: cosine of the full-intensity half-angle
  float cos_outer;  // spot: cosine of the cut-off half-angle
  int two_sided;    // area: 1 emits on both sides, 0 only towards `direction`
};

// What a light delivers to a point p.
struct LightSample {
  vec3 wi;          // unit direction from p towards the light
  float distance;   // from p to the light, world units; 1e30 for directional lights
  vec3 irradiance;  // on a surface facing wi, before visibility: W/m²
  float cone;       // the spot's cone falloff in [0, 1]; area: the emitter's cosine towards p; 1 for other lights
};

// Spot cone falloff: 1 inside the inner cone, 0 outside the outer cone, and
// smoothstep in cos θ between (as Filament and glTF's KHR_lights_punctual do).
DUO_SHARED float spot_falloff(float cos_theta, float cos_inner, float cos_outer) {
  if (cos_outer >= cos_inner) return cos_theta >= cos_outer ? 1.0f : 0.0f;
  return smoothstep(cos_outer, cos_inner, cos_theta);
}

// What one point q of a flat emitter (unit normal nl, `power_per_sr` = radiance
// L × the emitter's area A) delivers to p, as if the whole area sat at q:
//   E = L·A·cos θ_l / d²,  cos θ_l = the emitter's cosine towards p
// (|cos θ_l| when two-sided; 0 behind a one-sided emitter). It is the cosine
// lobe of a flat Lambertian emitter, and also the Monte Carlo estimate of the
// area light's irradiance from one point q drawn uniformly on it (pdf 1/A, the
// area-measure form of the rendering equation: Pharr, Jakob & Humphreys,
// PBR 4th ed., §13.2 — cos θ_l/d² is the Jacobian from area to solid angle).
// The rasterizer evaluates it at the quad's centre; the ray tracer at samples.
// `cone` holds the emitter-side cosine (0: p is behind the emitter).
DUO_SHARED LightSample area_point_sample(vec3 q, vec3 nl, vec3 power_per_sr, int two_sided, vec3 p) {
  vec3 to_light = q - p;
  float d2 = max(dot(to_light, to_light), 1e-12f);
  float d = sqrt(d2);
  vec3 wi = to_light / d;
  float cos_l = dot(-wi, nl);
  if (two_sided != 0) cos_l = abs(cos_l);
  cos_l = max(cos_l, 0.0f);
  return LightSample(wi, d, power_per_sr * (cos_l / d2), cos_l);
}

DUO_SHARED LightSample sample_light(LightParams light, vec3 p) {
  if (light.type == DUO_LIGHT_AREA) return area_point_sample(light.position, light.direction, light.color, light.two_sided, p);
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

// Normalized Blinn-Phong BRDF: a Lambertian part plus a specular lobe around
// the half vector h = normalize(wi + wo),
//   f(wi, wo) = albedo/π + specular·(exponent + 8)/(8π)·max(0, n·h)^exponent.
// (exponent + 8)/(8π) is the normalization of Akenine-Möller, Haines & Hoffman,
// Real-Time Rendering, 3rd ed. (2008), §7.6 (after Blinn 1977): it keeps the
// lobe's reflected energy close to `specular` at every exponent. It is an
// approximation: integrated numerically (tests/common/shading_test.cpp) the
// lobe's directional albedo reaches 1.075·specular at normal incidence for
// exponent ≈ 8 and falls well below it at grazing view, so with the loader's
// albedo + specular <= 1 a surface reflects at most ~8 % more than it receives. n, wi (towards the light) and
// wo (towards the viewer) are unit; 0 when either lies below the surface.
DUO_SHARED vec3 phong_brdf(vec3 albedo, vec3 specular, float exponent, vec3 n, vec3 wi, vec3 wo) {
  if (dot(n, wi) <= 0.0f || dot(n, wo) <= 0.0f) return vec3(0.0f);
  vec3 h = normalize(wi + wo);
  float lobe = (exponent + 8.0f) / (8.0f * DUO_PI) * pow(max(dot(n, h), 0.0f), exponent);
  return albedo * (1.0f / DUO_PI) + specular * lobe;
}

// The Blinn-Phong analogue of lambert_direct: f(wi, wo)·E·max(0, n·wi)·v for
// one light sample with visibility v in [0, 1]; wo unit, towards the viewer.
DUO_SHARED vec3 phong_direct(vec3 albedo, vec3 specular, float exponent, vec3 n, vec3 wo, LightSample s,
                             float visibility) {
  return phong_brdf(albedo, specular, exponent, n, s.wi, wo) * s.irradiance * (max(dot(n, s.wi), 0.0f) * visibility);
}

// Ambient of a Blinn-Phong surface under a uniform environment L, unoccluded:
// (albedo + specular)·L, i.e. the lobe's directional albedo taken as
// `specular` (the normalization's aim; the integral falls below it at grazing
// view and for wide lobes, see the shading test). A real-time approximation.
DUO_SHARED vec3 phong_ambient(vec3 albedo, vec3 specular, vec3 environment) {
  return (albedo + specular) * environment;
}

// glTF 2.0 metallic-roughness (The Khronos Group, glTF 2.0 Specification,
// Appendix B, "BRDF Implementation"), for base colour b, metallic m and
// perceptual roughness r, α = r²:
//   f0 = mix(0.04, b, m),  c_diff = b·(1 − m),
//   F = f0 + (1 − f0)·(1 − |wo·h|)⁵                   (Schlick 1994)
//   D = α²/(π((n·h)²(α² − 1) + 1)²)                   (GGX, Trowbridge-Reitz; Walter et al. 2007)
//   V = G₂/(4 n·wi n·wo)                              (height-correlated Smith, Heitz 2014, JCGT 3(2))
//     = 0.5/(n·wi·√((n·wo)²(1 − α²) + α²) + n·wo·√((n·wi)²(1 − α²) + α²)),
//   f(wi, wo) = (1 − F)·c_diff/π + F·D·V,  h = normalize(wi + wo).
// Below α = DUO_SMOOTH_ALPHA the lobe is a mirror, a delta that no light
// sample can meet: the BRDF leaves it out and the integrators trace it
// (the reflected direction, weighted by F(n·wo)).
const float DUO_SMOOTH_ALPHA = 1e-3f;

// Whether GGX α's lobe is that mirror.
DUO_SHARED bool mirror_lobe(float alpha) {
  return alpha < DUO_SMOOTH_ALPHA;
}

DUO_SHARED float ggx_distribution(float alpha, float n_h) {
  if (n_h <= 0.0f) return 0.0f;
  float a2 = alpha * alpha;
  float d = n_h * n_h * (a2 - 1.0f) + 1.0f;
  return a2 / (DUO_PI * d * d);
}

DUO_SHARED float smith_visibility(float alpha, float n_l, float n_v) {
  float a2 = alpha * alpha;
  float by_view = n_l * sqrt(n_v * n_v * (1.0f - a2) + a2);
  float by_light = n_v * sqrt(n_l * n_l * (1.0f - a2) + a2);
  return 0.5f / (by_view + by_light);
}

DUO_SHARED vec3 schlick_fresnel(vec3 f0, float cos_theta) {
  float m = 1.0f - clamp(cos_theta, 0.0f, 1.0f);
  float m2 = m * m;
  return f0 + (vec3(1.0f) - f0) * (m2 * m2 * m);
}

// Schlick's F(μ) as the weights of f0 and 1: F = f0·A + B with
// A = 1 − (1 − μ)⁵, B = (1 − μ)⁵ (a mirror's row of the split-sum table).
DUO_SHARED vec2 schlick_weights(float cos_theta) {
  float m = 1.0f - clamp(cos_theta, 0.0f, 1.0f);
  float m2 = m * m;
  float m5 = m2 * m2 * m;
  return vec2(1.0f - m5, m5);
}

DUO_SHARED vec3 metallic_f0(vec3 base_color, float metallic) {
  return mix(vec3(0.04f), base_color, metallic);
}

DUO_SHARED vec3 metallic_diffuse(vec3 base_color, float metallic) {
  return base_color * (1.0f - metallic);
}

// f(wi, wo) as above, 0 when wi or wo lies below the surface; n, wi (towards
// the light) and wo (towards the viewer) unit.
DUO_SHARED vec3 metallic_roughness_brdf(vec3 base_color, float metallic, float roughness, vec3 n, vec3 wi, vec3 wo) {
  float n_l = dot(n, wi);
  float n_v = dot(n, wo);
  if (n_l <= 0.0f || n_v <= 0.0f) return vec3(0.0f);
  vec3 h = normalize(wi + wo);
  vec3 fresnel = schlick_fresnel(metallic_f0(base_color, metallic), dot(wo, h));
  vec3 diffuse = (vec3(1.0f) - fresnel) * metallic_diffuse(base_color, metallic) * (1.0f / DUO_PI);
  float alpha = roughness * roughness;
  if (mirror_lobe(alpha)) return diffuse;
  return diffuse + fresnel * (ggx_distribution(alpha, dot(n, h)) * smith_visibility(alpha, n_l, n_v));
}

// The analogue of lambert_direct: f(wi, wo)·E·max(0, n·wi)·v for one light
// sample with visibility v in [0, 1].
DUO_SHARED vec3 metallic_roughness_direct(vec3 base_color, float metallic, float roughness, vec3 n, vec3 wo,
                                          LightSample s, float visibility) {
  return metallic_roughness_brdf(base_color, metallic, roughness, n, s.wi, wo) * s.irradiance *
         (max(dot(n, s.wi), 0.0f) * visibility);
}

// Light a metallic-roughness surface reflects from an environment by the
// split-sum approximation (Karis, "Real Shading in Unreal Engine 4", SIGGRAPH
// 2013 course): the environment's integral and the BRDF's are taken apart,
//   L_o ≈ (f0·A + B)·L_spec + c_diff·(1 − f0)·C·L_diff,
// dfg = (A, B, C) the environment-BRDF table at (n·wo, roughness)
// (common/shading/dfg_table.h), L_spec the environment prefiltered along the
// reflected ray for the roughness, L_diff the irradiance over π. Under a
// uniform environment (L_spec = L_diff = L) it is exact for single scattering:
// the table holds the BRDF's integrals.
DUO_SHARED vec3 metallic_roughness_ambient(vec3 base_color, float metallic, vec3 dfg, vec3 specular_radiance,
                                           vec3 diffuse_radiance) {
  vec3 f0 = metallic_f0(base_color, metallic);
  return (f0 * dfg.x + vec3(dfg.y)) * specular_radiance +
         metallic_diffuse(base_color, metallic) * (vec3(1.0f) - f0) * (dfg.z * diffuse_radiance);
}

// The direction the split-sum reads its prefiltered radiance along for a
// surface of GGX α: the lobe's dominant direction leans from the mirror
// direction r towards the normal n as α grows, the off-specular peak that the
// prefilter's n = v = r assumption loses (Lagarde & de Rousiers, "Moving
// Frostbite to Physically Based Rendering 3.0", SIGGRAPH 2014 course notes,
// §4.9.3, fitted to GGX):
//   s = (1 − α)(√(1 − α) + α),  d = normalize(mix(n, r, s)).
DUO_SHARED vec3 specular_dominant_direction(vec3 n, vec3 r, float alpha) {
  float s = (1.0f - alpha) * (sqrt(1.0f - alpha) + alpha);
  return normalize(mix(n, r, s));
}

// Multiple-scattering energy compensation for the split-sum (Fdez-Agüera, "A
// Multiple-Scattering Microfacet Model for Real-Time Image-based Lighting",
// JCGT 8(1), 2019): the single-scattering lobe reflects E_ss = A + B of a
// white environment, so E_ms = 1 − E_ss is what its paths scatter more than
// once; those arrive as uniformly spread light, of the colour
//   F_ms = FssEss·F_avg/(1 − E_ms·F_avg),  FssEss = f0·A + B,  F_avg = f0 + (1 − f0)/21,
// and add F_ms·E_ms·L_diff to metallic_roughness_ambient. It brightens rough
// metals towards what a multiple-scattering reference reflects; this
// project's reference BRDF scatters once, so the path tracer does not.
DUO_SHARED vec3 multiscatter_ambient(vec3 base_color, float metallic, vec3 dfg, vec3 diffuse_radiance) {
  vec3 f0 = metallic_f0(base_color, metallic);
  vec3 fss_ess = f0 * dfg.x + vec3(dfg.y);
  float e_ms = 1.0f - (dfg.x + dfg.y);
  vec3 f_avg = f0 + (vec3(1.0f) - f0) * (1.0f / 21.0f);
  vec3 f_ms = fss_ess * f_avg / (vec3(1.0f) - f_avg * e_ms);
  return f_ms * (e_ms * diffuse_radiance);
}

// Specular occlusion from ambient occlusion (Lagarde & de Rousiers, "Moving
// Frostbite to Physically Based Rendering 3.0", SIGGRAPH 2014 course notes,
// §4.10.2): the fraction of the specular lobe that an occlusion `ao` in
// [0, 1] leaves open at view cosine n·wo for GGX α:
//   SO = clamp((n·wo + ao)^(2^(−16α − 1)) − 1 + ao, 0, 1).
DUO_SHARED float specular_occlusion(float n_dot_v, float ao, float alpha) {
  return clamp(pow(max(n_dot_v + ao, 0.0f), exp2(-16.0f * alpha - 1.0f)) - 1.0f + ao, 0.0f, 1.0f);
}

// Real spherical harmonics of bands 0–2 at a unit direction d, index
// k = l(l + 1) + m (Sloan, "Stupid Spherical Harmonics (SH) Tricks", GDC 2008).
DUO_SHARED float sh9_basis(int k, vec3 d) {
  if (k == 0) return 0.282095f;
  if (k == 1) return 0.488603f * d.y;
  if (k == 2) return 0.488603f * d.z;
  if (k == 3) return 0.488603f * d.x;
  if (k == 4) return 1.092548f * d.x * d.y;
  if (k == 5) return 1.092548f * d.y * d.z;
  if (k == 6) return 0.315392f * (3.0f * d.z * d.z - 1.0f);
  if (k == 7) return 1.092548f * d.x * d.z;
  return 0.546274f * (d.x * d.x - d.y * d.y);
}

// The diffuse radiance E(n)/π from its nine coefficients
// (raster/ibl/prefiltered_environment.h), clamped at 0 (a band-limited
// irradiance can ring below it opposite a bright, small source).
DUO_SHARED vec3 sh9_radiance(const vec3 c[9], vec3 n) {
  vec3 sum = vec3(0.0f);
  for (int k = 0; k < 9; ++k) sum += c[k] * sh9_basis(k, n);
  return max(sum, vec3(0.0f));
}

// Texture maps (glTF 2.0 §3.9), applied to a material's factors at a surface
// point; the texels are the maps' filtered lookups (sRGB decoded for base
// colour), each the same in both backends but for the filter.
//   base colour  = factor · texel.rgb                       (§3.9.2)
//   metallic     = factor · texel.b, roughness = factor · texel.g
//   occlusion    = 1 + strength·(texel.r − 1)               (§3.9.4)
//   normal       = normalize(T·x + B·y + N·z), (x, y, z) = (2·texel − 1)·(scale, scale, 1),
//                  T the tangent made orthogonal to N, B = w·N × T    (§3.9.3)
// N is the interpolated vertex normal on the mesh's own side: both backends
// bend it before they turn it towards the viewer.
DUO_SHARED vec3 normal_from_map(vec3 n, vec4 tangent, vec3 texel, float scale) {
  vec3 t = vec3(tangent) - n * dot(n, vec3(tangent));
  float t_length = length(t);
  if (!(t_length > 0.0f)) return n;  // a tangent along the normal: no frame to bend in
  t = t * (1.0f / t_length);
  vec3 b = cross(n, t) * tangent.w;
  vec3 m = (2.0f * texel - vec3(1.0f)) * vec3(scale, scale, 1.0f);
  vec3 bent = t * m.x + b * m.y + n * m.z;
  float bent_length = length(bent);
  return bent_length > 0.0f ? bent * (1.0f / bent_length) : n;
}

DUO_SHARED float occlusion_from_map(float texel_r, float strength) {
  return 1.0f + strength * (texel_r - 1.0f);
}

// Equirectangular (latitude-longitude) maps, one convention for both backends,
// for a unit world direction d and the map's rotation about +y (radians):
//   d' = d rotated by -rotation about +y (the map turns with +rotation),
//   u = 0.5 + atan2(d'.x, -d'.z)/(2π)   (u = 0.5 looks down -z, u grows towards +x),
//   v = acos(d'.y)/π                   (v = 0 straight up, v = 1 straight down).
// Image row 0 (the top row) is v = 0; texel (i, j) of a W × H map has its
// centre at u = (i + 0.5)/W, v = (j + 0.5)/H.
DUO_SHARED vec2 equirect_direction_to_uv(vec3 d, float rotation) {
  float c = cos(rotation);
  float s = sin(rotation);
  vec3 r = vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
  float u = 0.5f + atan(r.x, -r.z) * (0.5f / DUO_PI);
  float v = acos(clamp(r.y, -1.0f, 1.0f)) * (1.0f / DUO_PI);
  return vec2(u - floor(u), v);
}

DUO_SHARED vec3 equirect_uv_to_direction(vec2 uv, float rotation) {
  float phi = (uv.x - 0.5f) * (2.0f * DUO_PI);
  float theta = uv.y * DUO_PI;
  vec3 r = vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
  float c = cos(rotation);
  float s = sin(rotation);
  return vec3(c * r.x + s * r.z, r.y, -s * r.x + c * r.z);
}

// Procedural sky (the "sky" environment): an analytic model, smooth, finite and
// cheap, not a physical one. For a unit direction d and unit sun direction s:
//   t_up = 1 - (1 - max(d.y, 0))²,  t_down = 1 - (1 - max(-d.y, 0))²,
//   base = horizon + (zenith - horizon)·t_up + (ground - horizon)·t_down,
//   glow = sun·exp(2000·(cos γ - 1)) + halo·exp(16·(cos γ - 1)),  cos γ = d·s,
//   L(d) = base + glow·smoothstep(-0.05, 0.05, d.y)   (no glow below the horizon),
// with zenith (0.10, 0.25, 0.60), horizon (0.55, 0.65, 0.80), ground
// (0.12, 0.11, 0.10), sun (50, 45, 37.5) (a disc of about 1.8° radius) and
// halo (1.0, 0.85, 0.6), W/(m²·sr). The sun is part of the sky's radiance,
// not a light: add a directional light along -s for its hard shadow.
DUO_SHARED vec3 sky_radiance(vec3 sun_direction, vec3 d) {
  vec3 zenith = vec3(0.10f, 0.25f, 0.60f);
  vec3 horizon = vec3(0.55f, 0.65f, 0.80f);
  vec3 ground = vec3(0.12f, 0.11f, 0.10f);
  float up = 1.0f - max(d.y, 0.0f);
  float down = 1.0f - max(-d.y, 0.0f);
  vec3 base = horizon + (zenith - horizon) * (1.0f - up * up) + (ground - horizon) * (1.0f - down * down);
  float cos_gamma = clamp(dot(d, sun_direction), -1.0f, 1.0f);
  vec3 glow = vec3(50.0f, 45.0f, 37.5f) * exp(2000.0f * (cos_gamma - 1.0f)) +
              vec3(1.0f, 0.85f, 0.6f) * exp(16.0f * (cos_gamma - 1.0f));
  return base + glow * smoothstep(-0.05f, 0.05f, d.y);
}
