// Baked AO, vertex storage: one point per vertex, placed on texel
// (id mod width, id / width) of the sums target, carrying its visibility sum
// over the batch; additive blending accumulates the batches.
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;
layout(location = DUO_ATTRIBUTE_NORMAL) in vec3 a_normal;
uniform ivec2 u_sums_size;  // texels of the sums target
flat out vec2 v_sum;
void main() {
  v_sum = ao_bake_sum(a_position, normalize(a_normal));
  const ivec2 texel = ivec2(gl_VertexID % u_sums_size.x, gl_VertexID / u_sums_size.x);
  gl_Position = vec4((vec2(texel) + 0.5) / vec2(u_sums_size) * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = 1.0;
}
