// Baked AO, applied to the frame: the scene from the camera with the
// G-buffer's view-projection, carrying the vertex's AO (vertex storage: its
// sums, by index) or its lightmap coordinates.
layout(location = DUO_ATTRIBUTE_POSITION) in vec3 a_position;
layout(location = DUO_AO_BAKE_ATTRIBUTE_LIGHTMAP) in vec2 a_lightmap;
layout(binding = DUO_UNIT_AO_BAKE_SUMS) uniform sampler2D u_sums;
uniform mat4 u_view_projection;
uniform bool u_lightmap;
uniform vec2 u_atlas_size;  // texels (lightmap storage)
out float v_ao;
out vec2 v_uv;
void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  v_uv = a_lightmap / u_atlas_size;
  v_ao = 1.0;
  if (!u_lightmap) {
    const int width = textureSize(u_sums, 0).x;
    const vec4 s = texelFetch(u_sums, ivec2(gl_VertexID % width, gl_VertexID / width), 0);
    v_ao = s.g > 0.0 ? s.r / s.g : 1.0;
  }
}
