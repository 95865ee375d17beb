// Baked AO, lightmap storage: a covered texel's sum over the batch (added by
// blending; b counts batches, so b > 0 marks the texel covered), and, for
// ao.export only (attachments 1, 2, blending off), its world position and normal.
in vec3 v_position;
in vec3 v_normal;
layout(location = 0) out vec4 o_sum;
layout(location = 1) out vec4 o_position;
layout(location = 2) out vec4 o_normal;
void main() {
  const vec3 n = normalize(v_normal);
  o_sum = vec4(ao_bake_sum(v_position, n), 1.0, 0.0);
  o_position = vec4(v_position, 1.0);
  o_normal = vec4(n, 0.0);
}
