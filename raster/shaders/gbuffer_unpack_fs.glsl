// G-buffer unpack (msaa = 4, raster/supersampling_options.h), one fragment per
// texel of the 2× frame: texel (2x + cx, 2y + cy) takes sample u_cell_sample[cy·2 + cx]
// of pixel (x, y) of the multisampled G-buffer, the sample whose position lies
// in that quadrant of the pixel (cy = 1: the upper half, GL rows running
// bottom-up), so the later passes see the samples where a 2 × 2 stratum grid
// would put them. Depth is copied too, for the passes that depth-test against it.
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_POSITION) uniform sampler2DMS u_position;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_NORMAL) uniform sampler2DMS u_normal;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_ALBEDO) uniform sampler2DMS u_albedo;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_OBJECT_ID) uniform usampler2DMS u_ids;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_COUNT) uniform sampler2DMS u_depth;

uniform int u_cell_sample[4];

// Outputs: gbuffer_outputs.glsl.

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  ivec2 pixel = texel / 2, cell = texel % 2;
  int s = u_cell_sample[cell.y * 2 + cell.x];
  o_position = texelFetch(u_position, pixel, s);
  o_normal = texelFetch(u_normal, pixel, s);
  o_albedo = texelFetch(u_albedo, pixel, s);
  o_ids = texelFetch(u_ids, pixel, s);
  gl_FragDepth = texelFetch(u_depth, pixel, s).r;
}
