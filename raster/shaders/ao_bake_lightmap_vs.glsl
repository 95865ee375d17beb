// Baked AO, lightmap storage: the triangles laid out in the atlas, carrying
// their world position and normal to every covered texel centre.
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;
layout(location = DUO_ATTRIBUTE_NORMAL) in vec3 a_normal;
layout(location = DUO_AO_BAKE_ATTRIBUTE_LIGHTMAP) in vec2 a_lightmap;
uniform vec2 u_atlas_size;  // texels
out vec3 v_position;
out vec3 v_normal;
void main() {
  v_position = a_position;
  v_normal = a_normal;
  gl_Position = vec4(a_lightmap / u_atlas_size * 2.0 - 1.0, 0.0, 1.0);
}
