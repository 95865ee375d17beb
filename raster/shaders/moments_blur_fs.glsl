// Moment blur, one axis of a separable Gaussian: each texel becomes the
// weighted mean of its row (or column), edges clamped. Moments are linear in
// the depth distribution, so filtering them is filtering the distribution —
// the step a depth map cannot take (Donnelly & Lauritzen 2006).
//
// The taps are compile-time constants, prepended by the moment pass for each
// width: DUO_BLUR_RADIUS (≤ DUO_MOMENTS_MAX_BLUR_RADIUS) and
// DUO_BLUR_WEIGHTS[0 … radius], normalised over taps −radius … radius. A loop
// of constant length unrolls; llvmpipe runs it 1.5–2× faster than one bounded
// by a uniform (measured here, 5 taps at 1024²: 20–28 against 32–57 ms).
layout(binding = DUO_UNIT_MOMENT_BLUR) uniform sampler2DArray u_source;

uniform int u_layer;       // of u_source
uniform int u_horizontal;  // 1: along x, 0: along y

layout(location = 0) out vec4 o_moments;

void main() {
  ivec2 last = textureSize(u_source, 0).xy - 1;
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 axis = u_horizontal != 0 ? ivec2(1, 0) : ivec2(0, 1);
  vec4 sum = DUO_BLUR_WEIGHTS[0] * texelFetch(u_source, ivec3(p, u_layer), 0);
  for (int i = 1; i <= DUO_BLUR_RADIUS; ++i) {
    vec4 ahead = texelFetch(u_source, ivec3(clamp(p + i * axis, ivec2(0), last), u_layer), 0);
    vec4 behind = texelFetch(u_source, ivec3(clamp(p - i * axis, ivec2(0), last), u_layer), 0);
    sum += DUO_BLUR_WEIGHTS[i] * (ahead + behind);
  }
  o_moments = sum;
}
