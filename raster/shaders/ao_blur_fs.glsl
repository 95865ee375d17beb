// Screen-space AO blur: one axis of a separable bilateral filter over the
// noisy estimate (the per-pixel rotations average out), with a Gaussian in
// pixels times two edge stops, so occlusion does not bleed across creases
// or silhouettes: the tap's distance from the centre's tangent plane
// (against a tolerance of a pixel footprint plus 1 % of the radius) and the
// agreement of the normals. Background taps are skipped.
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_POSITION) uniform sampler2D u_position;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_NORMAL) uniform sampler2D u_normal;
layout(binding = DUO_UNIT_AO_SOURCE) uniform sampler2D u_source;

uniform ivec2 u_axis;         // (1, 0) or (0, 1)
uniform int u_blur_radius;    // pixels
uniform float u_radius;       // ao.radius, world units
uniform float u_pixel_angle;  // 2·tan(vfov/2)/height
uniform bool u_clamp;         // the last axis: clamp to [0, 1] (GTAO's raw estimate may exceed 1)

layout(location = 0) out float o_ao;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float centre = texelFetch(u_source, pixel, 0).r;
  vec4 p = texelFetch(u_position, pixel, 0);
  if (p.w == 0.0) { o_ao = 1.0; return; }
  vec3 n = texelFetch(u_normal, pixel, 0).xyz;
  ivec2 last = textureSize(u_source, 0) - 1;
  float sigma = 0.5 * float(u_blur_radius + 1);
  float tolerance = 0.01 * u_radius + p.w * u_pixel_angle;
  float sum = centre, weights = 1.0;
  for (int i = -u_blur_radius; i <= u_blur_radius; ++i) {
    ivec2 at = pixel + i * u_axis;
    if (i == 0 || any(lessThan(at, ivec2(0))) || any(greaterThan(at, last))) continue;
    vec4 q = texelFetch(u_position, at, 0);
    if (q.w == 0.0) continue;
    float plane = dot(n, q.xyz - p.xyz) / tolerance;
    float weight = exp(-0.5 * float(i * i) / (sigma * sigma)) * exp(-plane * plane) *
                   pow(max(dot(n, texelFetch(u_normal, at, 0).xyz), 0.0), 8.0);
    sum += weight * texelFetch(u_source, at, 0).r;
    weights += weight;
  }
  o_ao = u_clamp ? clamp(sum / weights, 0.0, 1.0) : sum / weights;
}
