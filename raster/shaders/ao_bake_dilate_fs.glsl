// Baked AO, lightmap storage: the AO of each covered texel, and for a gutter
// texel the mean of the covered texels on the nearest square ring around it
// (Chebyshev distance ≤ u_radius), so bilinear lookups at a chart's edge
// read the chart's own values; texels farther from any chart read 1.
layout(binding = DUO_UNIT_AO_BAKE_SUMS) uniform sampler2D u_sums;
uniform int u_radius;  // texels: the atlas's gutter
layout(location = 0) out float o_ao;

float ao_of(vec4 s) { return s.g > 0.0 ? s.r / s.g : 1.0; }

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy), size = textureSize(u_sums, 0);
  const vec4 own = texelFetch(u_sums, p, 0);
  if (own.b > 0.0) { o_ao = ao_of(own); return; }
  for (int r = 1; r <= u_radius; ++r) {
    vec2 mean = vec2(0.0);
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const ivec2 q = p + ivec2(dx, dy);
        if (max(abs(dx), abs(dy)) != r || any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
        const vec4 s = texelFetch(u_sums, q, 0);
        if (s.b > 0.0) mean += vec2(ao_of(s), 1.0);
      }
    if (mean.y > 0.0) { o_ao = mean.x / mean.y; return; }
  }
  o_ao = 1.0;
}
